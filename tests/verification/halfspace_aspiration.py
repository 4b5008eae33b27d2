#!/usr/bin/python3
"""The half-space problem behind Theret et al. (1988), solved numerically: the wall function Phi
of micropipette aspiration for a pipette of wall parameter eta_w = (b - a)/a. Not a test (no
test_ prefix); tests/verification/test_micropipette_aspiration.py imports it, and

    tests/verification/halfspace_aspiration.py [ETA_W ...]

prints Phi for each ETA_W (default 0.2 0.5 1.0) at 40, 80 and 160 panels.

Problem: an incompressible (nu = 1/2) elastic half-space, its surface frictionless everywhere;
a suction dP (a normal traction pulling the surface out) on r < a; a rigid flat annular punch
on a < r < b, in contact everywhere, carrying the whole suction force dP pi a^2. The aspirated
length is L = w(0) - w_punch, and Phi = 2 pi E L / (3 dP a) (Theret's L = 3 Phi dP a / (2 pi E)).
Method: normal surface displacement by the Boussinesq ring kernel
    w(r) = (1 - nu^2)/(pi E) * int p(s) s G(r, s) ds,  G = int_0^2pi dtheta / |x - x'|
         = 4 K(m) / (r + s),  m = 4 r s / (r + s)^2
(frictionless surface: at nu = 1/2 the normal displacement depends on the normal loads only);
the punch pressure is piecewise constant on `panels` panels clustered at both punch edges,
collocated at the panel midpoints, plus the punch equilibrium: panels + 1 linear equations for
the pressures and the punch displacement. The log singularity of K at s = r is integrated with a
quadratic change of variable on either side of r.
Results (this script): Phi = 2.362 (eta_w = 0.2), 2.140 (0.5), 2.051 (1.0), converged to 1e-4.
"""

import math
import sys

import numpy as np

POISSON_FACTOR = 0.75        # 1 - nu^2 at nu = 1/2
GAUSS_POINTS = 24            # Gauss-Legendre points per sub-interval
SUB_INTERVALS = 4            # sub-intervals on either side of a singular point
DEFAULT_PANELS = 80


def elliptic_k(m):
    """Complete elliptic integral of the first kind K(m), parameter m in [0, 1), by the AGM."""
    a = np.ones_like(m)
    b = np.sqrt(1.0 - m)
    for _ in range(40):
        a, b = 0.5 * (a + b), np.sqrt(a * b)
    return 0.5 * math.pi / a


def ring_kernel(r, s):
    """s G(r, s): displacement weight at radius r [a] of a unit pressure at radius s [a]."""
    s = np.asarray(s, dtype=float)
    if r == 0.0:
        return np.full_like(s, 2.0 * math.pi)
    m = np.minimum(4.0 * r * s / (r + s) ** 2, 1.0 - 1e-16)
    return s * 4.0 * elliptic_k(m) / (r + s)


def _gauss_rule(lo, hi):
    """Points and weights of SUB_INTERVALS composite Gauss-Legendre rules on [lo, hi]."""
    x, w = np.polynomial.legendre.leggauss(GAUSS_POINTS)
    edges = np.linspace(lo, hi, SUB_INTERVALS + 1)
    half = 0.5 * (edges[1:] - edges[:-1])[:, None]
    return ((0.5 * (edges[1:] + edges[:-1]))[:, None] + half * x).ravel(), (half * w).ravel()


def _graded_integral(r, far):
    """int from r to far of s G(r, s) ds, with s = r + (far - r) t^2 for the log singularity."""
    t, w = _gauss_rule(0.0, 1.0)
    s = r + (far - r) * t * t
    return float(np.dot(w, ring_kernel(r, s) * 2.0 * (far - r) * t))


def panel_integrals(r, edges):
    """int over each panel [edges[j], edges[j+1]] of s G(r, s) ds [a], all panels at once."""
    u, w = _gauss_rule(0.0, 1.0)
    lo, width = edges[:-1, None], (edges[1:] - edges[:-1])[:, None]
    weights = np.sum(width * w * ring_kernel(r, lo + width * u), axis=1)
    for j in np.nonzero((edges[:-1] <= r) & (r <= edges[1:]))[0]:
        weights[j] = _graded_integral(r, edges[j + 1]) - _graded_integral(r, edges[j])
    return weights


def wall_function(eta_w, panels=DEFAULT_PANELS):
    """Phi of the half-space model for wall parameter eta_w (> 0) on `panels` punch panels.

    Units: a = 1, E = 1, dP = 1. Returns (Phi, smallest punch pressure / dP)."""
    edges = 1.0 + eta_w * 0.5 * (1.0 - np.cos(np.linspace(0.0, math.pi, panels + 1)))
    mids = 0.5 * (edges[1:] + edges[:-1])
    c = POISSON_FACTOR / math.pi
    matrix = np.zeros((panels + 1, panels + 1))
    rhs = np.zeros(panels + 1)
    for i, r in enumerate(mids):
        matrix[i, :panels] = -c * panel_integrals(r, edges)
        matrix[i, panels] = -1.0                      # minus the punch displacement
        rhs[i] = -c * panel_integrals(r, np.array([0.0, 1.0]))[0]     # the suction's displacement, moved over
    matrix[panels, :panels] = math.pi * (edges[1:] ** 2 - edges[:-1] ** 2)
    rhs[panels] = math.pi                             # the punch carries dP pi a^2
    solution = np.linalg.solve(matrix, rhs)
    pressure, w_punch = solution[:panels], solution[panels]
    w_tip = c * 2.0 * math.pi * (1.0 - float(np.dot(pressure, edges[1:] - edges[:-1])))
    length = w_tip - w_punch
    return 2.0 * math.pi * length / 3.0, float(pressure.min())


def main(argv):
    """Print Phi for the wall parameters on the command line (default 0.2 0.5 1.0)."""
    values = [float(v) for v in argv] or [0.2, 0.5, 1.0]
    for eta_w in values:
        for panels in (40, 80, 160):
            phi, pmin = wall_function(eta_w, panels)
            print("eta_w = %g, %3d panels: Phi = %.5f (punch pressure >= %.3f dP: in contact)"
                  % (eta_w, panels, phi, pmin))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

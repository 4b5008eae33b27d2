#!/usr/bin/python3
# pakfsi-test: timeout=120
"""Lid-driven cavity, Re = 100 (inputs/examples/cavity.dat): no pressure checkerboard with the
default PSPG/SUPG stabilisation, a checkerboard without it, and the Ghia, Ghia & Shin (1982)
centreline velocity minimum.

Smoothness measure S (dimensionless): over the interior mesh nodes farther than
CORNER_EXCLUSION = 0.1 from the two lid corners,
    S = max_i |p_i - mean of p over the nodes sharing a quad edge with i| / (max p - min p),
the range taken over the same nodes. Why this one: a checkerboard (the spurious pressure mode of
unstabilised equal-order elements) alternates between neighbours, so for it S is O(1), while for
a smooth field p_i - mean(neighbours) is O(h |grad p|) on an unstructured mesh, i.e. a few
h / L = 0.02 (quad size ~0.02 for SIZE=0.04). The lid corners are excluded because the exact
pressure is singular there (unbounded), so no discrete smoothness is meaningful near them.
Bound: S <= S_BOUND = 0.1 for the default stabilisation (TAU_SCALE 0.25); with
*STABILIZATION, TAU_SCALE=1e-4 (almost no PSPG) S must exceed FAIL_MARGIN x S_BOUND = 0.3, which
shows the measure can fail.
Also checked (default run), with probes added along the vertical centreline x = 0.5:
  - lid flux from summary.json is 0 within 1e-12 m^2/s (v = (1, 0) on y = 1: exact);
  - net flux across x = 0.5, trapezoid of u over 101 probes, |int u dy| <= 5e-3 int |u| dy
    (mass conservation; the trapezoid error ~ h^2/12 |u'(1) - u'(0)| ~ 1e-4);
  - u_min on x = 0.5 (parabola through the smallest probe and its neighbours) within 5 % of
    Ghia, Ghia & Shin (1982), Re = 100: u_min = -0.21090 at y = 0.4531 (their grid point; the
    true minimum lies near y = 0.458).
Run time: about 3 s.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/cavity.dat"
CORNER_EXCLUSION = 0.1                    # distance from the lid corners left out [m]
LID_CORNERS = np.array([[0.0, 1.0], [1.0, 1.0]])
S_BOUND = 0.1                             # smoothness bound, default stabilisation
FAIL_MARGIN = 3.0                         # low-tau run must exceed FAIL_MARGIN * S_BOUND
LOW_TAU = "*STABILIZATION, TAU_SCALE=1e-4"
N_PROBES = 101                            # probes y = 0, 0.01, ..., 1 on x = 0.5
CENTRE_X = 0.5
GHIA_UMIN, GHIA_Y = -0.21090, 0.4531      # Ghia, Ghia & Shin (1982), Table I, Re = 100
GHIA_RTOL = 0.05
LID_FLUX_ATOL = 1e-12                     # [m^2/s]
CENTRE_FLUX_RTOL = 5e-3                   # relative to int |u| dy


def neighbour_mean_deviation(pressure, conn):
    """|p_i - mean of p over the edge neighbours of node i| for every node (n,)."""
    edges = np.concatenate([conn[:, [0, 1]], conn[:, [1, 2]], conn[:, [2, 3]], conn[:, [3, 0]]])
    edges = np.unique(np.sort(edges, axis=1), axis=0)
    n = pressure.size
    total = np.zeros(n)
    count = np.zeros(n)
    np.add.at(total, edges[:, 0], pressure[edges[:, 1]])
    np.add.at(total, edges[:, 1], pressure[edges[:, 0]])
    np.add.at(count, edges[:, 0], 1.0)
    np.add.at(count, edges[:, 1], 1.0)
    return np.abs(pressure - total / count)


def smoothness(out):
    """Smoothness measure S of the pressure of a run (see the docstring); also its node count."""
    f = pr.read_fields(out)
    dist = np.min(np.linalg.norm(f["xy"][:, None, :] - LID_CORNERS[None, :, :], axis=2), axis=1)
    keep = (f["marker"] == 0) & (dist > CORNER_EXCLUSION)
    dev = neighbour_mean_deviation(f["pressure"], f["conn"])
    p = f["pressure"][keep]
    return float(dev[keep].max() / (p.max() - p.min())), int(keep.sum())


def centreline_probes():
    """*PROBE cards c000..c100 on x = 0.5, y = 0 ... 1."""
    return ["*PROBE, NAME=c%03d, X=%g, Y=%.2f" % (i, CENTRE_X, i / (N_PROBES - 1.0))
            for i in range(N_PROBES)]


def centreline_u(summary):
    """(y, u) of the centreline probes."""
    y = np.arange(N_PROBES) / (N_PROBES - 1.0)
    u = np.array([summary["probes"]["c%03d" % i][0] for i in range(N_PROBES)])
    return y, u


def parabola_minimum(y, u):
    """(y, u) of the vertex of the parabola through the smallest sample and its neighbours."""
    i = int(np.argmin(u))
    a, b, c = np.polyfit(y[i - 1:i + 2], u[i - 1:i + 2], 2)
    ymin = -b / (2.0 * a)
    return ymin, c - b * b / (4.0 * a)


def main():
    default_deck = pr.derive_deck(DECK, "cavity_default.dat", append=centreline_probes())
    low_deck = pr.derive_deck(DECK, "cavity_low_tau.dat", append=[LOW_TAU])
    summary, _ = pr.run_deck(default_deck, "default")
    pr.run_deck(low_deck, "low_tau")
    s_default, n_nodes = smoothness("default")
    s_low, _ = smoothness("low_tau")
    y, u = centreline_u(summary)
    y_min, u_min = parabola_minimum(y, u)
    net = float(np.trapz(u, y))
    gross = float(np.trapz(np.abs(u), y))
    lid_flux = summary["flux"]["lid"]
    print("cavity Re = 100, %d nodes in the smoothness measure (corner exclusion %g)"
          % (n_nodes, CORNER_EXCLUSION))
    print("   S(default TAU_SCALE)   = %.4e   (bound %.3g)" % (s_default, S_BOUND))
    print("   S(TAU_SCALE = 1e-4)    = %.4e   (must exceed %.3g)" % (s_low, FAIL_MARGIN * S_BOUND))
    print("   centreline u_min = %.5f at y = %.4f; Ghia et al. %.5f at y = %.4f; rel. diff %.3e"
          % (u_min, y_min, GHIA_UMIN, GHIA_Y, abs(u_min / GHIA_UMIN - 1.0)))
    print("   u(x=0.5, y=%.4f) interpolated between probes = %.5f"
          % (GHIA_Y, float(np.interp(GHIA_Y, y, u))))
    print("   lid flux %.3e; centreline net flux %.3e of int|u|dy = %.4e"
          % (lid_flux, net, gross))
    checks = pr.Checks()
    checks.check("smooth pressure with default stabilisation: S <= %g" % S_BOUND,
                 s_default <= S_BOUND, "S = %.4e" % s_default)
    checks.check("checkerboard without PSPG: S > %g" % (FAIL_MARGIN * S_BOUND),
                 s_low > FAIL_MARGIN * S_BOUND, "S = %.4e" % s_low)
    checks.check("lid flux |Q| <= %g" % LID_FLUX_ATOL, abs(lid_flux) <= LID_FLUX_ATOL,
                 "Q = %.3e" % lid_flux)
    checks.check("centreline net flux <= %g int|u|dy" % CENTRE_FLUX_RTOL,
                 abs(net) <= CENTRE_FLUX_RTOL * gross, "ratio %.3e" % (abs(net) / gross))
    checks.check("u_min within %g %% of Ghia %.5f" % (100 * GHIA_RTOL, GHIA_UMIN),
                 abs(u_min / GHIA_UMIN - 1.0) <= GHIA_RTOL, "u_min = %.5f" % u_min)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

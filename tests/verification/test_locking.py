#!/usr/bin/python3
# pakfsi-test: timeout=300
"""Volumetric locking: a plane-strain cantilever (L/H = 10, small tip load, linear regime) at
nu = 0.3, 0.49, 0.499 on three meshes, with FORMULATION=MEAN_DILATATION and DISPLACEMENT.

Deck: inputs/examples/cantilever_locking.dat (neo-Hookean, E = 1000 Pa, L = 10 m, H = 1 m,
clamped left edge, dead traction TY = -0.01 Pa on the right edge: P = 0.01 N/m), meshes
40 x 4, 80 x 8, 160 x 16; tip deflection w of the node at the middle of the free end.
Reference (Timoshenko beam in plane strain):
  w_T(nu) = P L^3 / (3 E' I) + P L / (k G A),  E' = E / (1 - nu^2), G = E / (2 (1 + nu)),
  I = H^3 / 12, A = H, k = 5/6.
The fully clamped 2D root (u = v = 0 over the whole edge, no warping) is stiffer than beam
theory by a term of order H/L (measured 0.3 % at nu = 0.3, 1.5 % at nu -> 0.5 on the finest
mesh; 3.2 % at L/H = 5: it scales as H/L), so:
Pass:
  1. mean dilatation converges at every nu: |w(160x16) / w(80x8) - 1| < 1 %;
  2. its finest answers follow the plane-strain trend: |w / w_T - 1| <= 2.5 % at every nu, and
     the stiffening ratio w(nu) / w(0.3) matches w_T(nu) / w_T(0.3) within 2 %;
  3. the displacement formulation locks at nu = 0.499 on the coarse mesh (40 x 4):
     w_disp < 50 % of the mean-dilatation answer (and at nu = 0.3 on the finest mesh the two
     agree within 1 %, so the difference is volumetric, not a broken element; on 40 x 4 at
     nu = 0.3 they differ by 4.6 %: the bilinear quad's parasitic shear, which mean dilatation
     does not remove).
Run time: about 10 s.
"""
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/cantilever_locking.dat"
MATERIAL_CARD = "NU=0.3, FORMULATION=MEAN_DILATATION"
MESH_CARD = "NX=40, NY=4"
E, LENGTH, HEIGHT, LOAD = 1000.0, 10.0, 1.0, 0.01    # Pa, m, m, N/m (as in the deck)
SHEAR_FACTOR = 5.0 / 6.0
NUS = (0.3, 0.49, 0.499)
MESHES = ((40, 4), (80, 8), (160, 16))
FORMULATIONS = ("MEAN_DILATATION", "DISPLACEMENT")
CONVERGENCE_TOL = 0.01        # change between the two finest meshes
BEAM_THEORY_TOL = 0.025       # finest answer vs Timoshenko (root effect O(H/L))
TREND_TOL = 0.02              # w(nu)/w(0.3) vs the beam-theory ratio
LOCKED_FRACTION = 0.5         # locked: displacement answer below this fraction of MD
AGREE_AT_03_TOL = 0.01        # nu = 0.3, finest mesh: the two formulations agree


def timoshenko_deflection(nu):
    """Plane-strain Timoshenko tip deflection [m] of the deck's cantilever."""
    e_plane = E / (1.0 - nu * nu)
    shear = E / (2.0 * (1.0 + nu))
    inertia = HEIGHT ** 3 / 12.0
    return (LOAD * LENGTH ** 3 / (3.0 * e_plane * inertia)
            + LOAD * LENGTH / (SHEAR_FACTOR * shear * HEIGHT))


def tip_deflection(nu, formulation, mesh):
    """Run one case; return the tip deflection -uy [m]."""
    tag = "lock_%g_%s_%dx%d" % (nu, formulation[:4].lower(), mesh[0], mesh[1])
    deck = pr.derive_deck(DECK, tag + ".dat", replace=[
        (MATERIAL_CARD, "NU=%g, FORMULATION=%s" % (nu, formulation)),
        (MESH_CARD, "NX=%d, NY=%d" % mesh)])
    summary, _ = pr.run_deck(deck, tag)
    return -summary["uy_tip"]


def main():
    checks = pr.Checks()
    w = {(nu, f, m): tip_deflection(nu, f, m) for nu in NUS for f in FORMULATIONS for m in MESHES}
    print("tip deflection / Timoshenko plane-strain value w_T (reference above)")
    print("   nu      w_T [m]      formulation       " + "  ".join("%7dx%-3d" % m for m in MESHES))
    for nu in NUS:
        for f in FORMULATIONS:
            print("   %-6g  %.5e  %-16s  " % (nu, timoshenko_deflection(nu), f)
                  + "  ".join("%11.4f" % (w[nu, f, m] / timoshenko_deflection(nu))
                              for m in MESHES))
    md, disp = FORMULATIONS
    fine, finer = MESHES[-2], MESHES[-1]
    coarse = MESHES[0]
    for nu in NUS:
        change = w[nu, md, finer] / w[nu, md, fine] - 1.0
        checks.check("nu = %g mean dilatation converged (%dx%d vs %dx%d) within %.0f %%"
                     % (nu, finer[0], finer[1], fine[0], fine[1], 100 * CONVERGENCE_TOL),
                     abs(change) < CONVERGENCE_TOL, "change %+.3f %%" % (100 * change))
        err = w[nu, md, finer] / timoshenko_deflection(nu) - 1.0
        checks.check("nu = %g mean dilatation within %.1f %% of Timoshenko (plane strain)"
                     % (nu, 100 * BEAM_THEORY_TOL), abs(err) <= BEAM_THEORY_TOL,
                     "w_T = %.5e m, measured %.5e m, error %+.2f %%"
                     % (timoshenko_deflection(nu), w[nu, md, finer], 100 * err))
    for nu in NUS[1:]:
        ratio = w[nu, md, finer] / w[NUS[0], md, finer]
        ratio_ref = timoshenko_deflection(nu) / timoshenko_deflection(NUS[0])
        checks.check("stiffening w(%g)/w(%g) follows beam theory within %.0f %%"
                     % (nu, NUS[0], 100 * TREND_TOL), abs(ratio / ratio_ref - 1.0) <= TREND_TOL,
                     "reference %.4f, measured %.4f (%+.2f %%)"
                     % (ratio_ref, ratio, 100 * (ratio / ratio_ref - 1.0)))
    agree = w[NUS[0], disp, finer] / w[NUS[0], md, finer] - 1.0
    checks.check("nu = %g, %dx%d: displacement and mean dilatation agree within %.0f %%"
                 % (NUS[0], finer[0], finer[1], 100 * AGREE_AT_03_TOL),
                 abs(agree) <= AGREE_AT_03_TOL, "difference %+.2f %%" % (100 * agree))
    locked = w[NUS[-1], disp, coarse] / w[NUS[-1], md, coarse]
    checks.check("nu = %g, %dx%d: displacement formulation locks (< %.0f %% of mean dilatation)"
                 % (NUS[-1], coarse[0], coarse[1], 100 * LOCKED_FRACTION),
                 locked < LOCKED_FRACTION, "ratio %.4f (x%.1f too stiff)" % (locked, 1 / locked))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

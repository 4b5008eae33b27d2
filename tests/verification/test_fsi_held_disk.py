#!/usr/bin/python3
# pakfsi-test: timeout=600
"""Held stiff disk in the DFG 2D-1 channel: the FSI drag equals the rigid-cylinder drag.

FSI deck: inputs/examples/fsi_held_disk.dat (disk R = 0.05 at (0.2, 0.2), 64 contour nodes,
E = 2e3 Pa ~ 1e6 x mu Umean/D, two *ANCHOR nodes, 3 backward-Euler steps of 50 s: steady).
Reference: the fluid-only steady solution of the same channel with a *CIRCLE obstacle of the same
radius (inputs/benchmarks/dfg_2d1.dat with *MESH, SIZE=0.03 as in the FSI deck, *REFINE, PART=cylinder,
SIZE = 2 pi R / 32, DISTANCE=0, GROWTH=0.2: the size field the FSI path uses next to a solid
contour, so both meshes have 64 interface nodes on the circle), drag from the residual.
Pass: |F_fsi / F_fluid - 1| <= 0.5 %; the disk's centroid moves by <= 1e-3 R (held, stiff);
both drags within 1 % of the DFG reference cD = 5.57953523384 (F = cD rho Umean^2 D / 2, this
mesh is coarse: information on the mesh, not the coupling). Prints both drags and DOFs.
Run time: about 12 s.
"""
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

FSI_DECK = "inputs/examples/fsi_held_disk.dat"
FLUID_DECK = "inputs/benchmarks/dfg_2d1.dat"
R, CX, CY, CONTOUR = 0.05, 0.2, 0.2, 64
RHO, U_MEAN = 1.0, 0.2
CD_REF = 5.57953523384
MATCH_RTOL = 5e-3
REF_RTOL = 1e-2
HOLD_TOL = 1e-3            # fraction of R


def main():
    checks = pr.Checks()
    interface_size = 2.0 * math.pi * R / (CONTOUR // 2)
    deck = pr.derive_deck(FLUID_DECK, "fluid.dat", replace=[
        ("*MESH, SIZE=0.024,", "*MESH, SIZE=0.03,"),
        ("*REFINE, PART=cylinder, SIZE=0.0032, DISTANCE=0.005, GROWTH=0.12",
         "*REFINE, PART=cylinder, SIZE=%.10g, DISTANCE=0, GROWTH=0.2" % interface_size)])
    fluid, wall_f = pr.run_deck(deck, "fluid")
    fsi, wall_s = pr.run_deck(pr.repo_path(FSI_DECK), "fsi")
    drag_fluid = fluid["forces"]["cylinder"][0]
    drag_fsi = fsi["solids"]["disk"]["fluid_force"][0]
    drag_ref = CD_REF * RHO * U_MEAN**2 * 2 * R / 2.0
    print("drag per depth [N/m]: fluid-only %.10f (%d unknowns, %.1f s), FSI %.10f (%d unknowns, "
          "%.1f s), DFG reference %.10f" % (drag_fluid, fluid["dofs"], wall_f, drag_fsi,
                                            fsi["dofs"], wall_s, drag_ref))
    rel = drag_fsi / drag_fluid - 1.0
    checks.check("FSI drag = fluid-only drag (rtol %g)" % MATCH_RTOL, abs(rel) <= MATCH_RTOL,
                 "relative difference %.3e" % rel)
    moved = math.hypot(fsi["solids"]["disk"]["centroid"][0] - CX,
                       fsi["solids"]["disk"]["centroid"][1] - CY)
    checks.check("held disk's centroid moves <= %g R" % HOLD_TOL, moved <= HOLD_TOL * R,
                 "%.3e m" % moved)
    for name, drag in (("fluid-only", drag_fluid), ("FSI", drag_fsi)):
        err = drag / drag_ref - 1.0
        checks.check("%s drag within %g %% of the DFG reference" % (name, 100 * REF_RTOL),
                     abs(err) <= REF_RTOL, "relative error %.3e" % err)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

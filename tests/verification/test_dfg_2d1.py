#!/usr/bin/python3
# pakfsi-test: timeout=400
"""Schafer & Turek (1996) DFG 2D-1 (steady flow around a cylinder, Re = 20) on three meshes.

Deck: inputs/benchmarks/dfg_2d1.dat with *MESH, SIZE= and the cylinder's *REFINE, SIZE= varied
together: (0.06, 0.008) ~34 k unknowns, (0.03, 0.004) ~88 k, (0.015, 0.002) ~259 k.
Reference (REFERENCES.md, Schafer & Turek 2D-1, high-accuracy values of John & Matthies / Nabh):
  cD = 5.57953523384, cL = 0.010618948146, dp = p(0.15,0.2) - p(0.25,0.2) = 0.11752016697.
Prints, per level, unknowns, cD, cL, dp, their relative errors and the wall time (information
only: never asserted), and the observed order of each error between successive levels
(h ~ unknowns^(-1/2)).
Pass: on the finest level |cD/cD_ref - 1| <= 0.5 %, |dp/dp_ref - 1| <= 0.5 %,
|cL/cL_ref - 1| <= 5 %, and the cD error on the finest level is below that on the coarsest.
Run time: about 25 s on 2 cores.
"""
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/benchmarks/dfg_2d1.dat"
MESH_CARD = "*MESH, SIZE=0.024,"                      # as written in the benchmark deck
REFINE_CARD = "*REFINE, PART=cylinder, SIZE=0.0032,"
LEVELS = [(0.06, 0.008), (0.03, 0.004), (0.015, 0.002)]   # (mesh size, cylinder size) [m]
REFERENCE = {"cD": 5.57953523384, "cL": 0.010618948146, "dp": 0.11752016697}
FINEST_RTOL = {"cD": 5e-3, "cL": 5e-2, "dp": 5e-3}


def run_level(size, cyl_size):
    """Run one mesh level; return dict(unknowns, cD, cL, dp, err_*, wall)."""
    tag = "dfg_%g_%g" % (size, cyl_size)
    deck = pr.derive_deck(DECK, tag + ".dat", replace=[
        (MESH_CARD, "*MESH, SIZE=%g," % size),
        (REFINE_CARD, "*REFINE, PART=cylinder, SIZE=%g," % cyl_size)])
    summary, wall = pr.run_deck(deck, tag)
    row = dict(unknowns=summary["dofs"], wall=wall, size=size, cyl=cyl_size)
    for key, ref in REFERENCE.items():
        row[key] = summary[key]
        row["err_" + key] = abs(summary[key] / ref - 1.0)
    return row


def print_table(rows):
    """Print the level table and the observed orders between successive levels."""
    print("DFG 2D-1, reference cD = %.11f, cL = %.12f, dp = %.11f (John & Matthies / Nabh)"
          % (REFERENCE["cD"], REFERENCE["cL"], REFERENCE["dp"]))
    print("   size   cyl     unknowns   cD          cL          dp          "
          "err_cD     err_cL     err_dp     wall[s]")
    for r in rows:
        print("   %-6g %-7g %8d   %.8f  %.8f  %.8f  %.3e  %.3e  %.3e  %6.1f"
              % (r["size"], r["cyl"], r["unknowns"], r["cD"], r["cL"], r["dp"],
                 r["err_cD"], r["err_cL"], r["err_dp"], r["wall"]))
    print("   observed order of the errors, h ~ unknowns^(-1/2) (information):")
    for a, b in zip(rows[:-1], rows[1:]):
        h_a, h_b = 1.0 / math.sqrt(a["unknowns"]), 1.0 / math.sqrt(b["unknowns"])
        orders = ["%s %.2f" % (k, pr.observed_order(a["err_" + k], b["err_" + k], h_a, h_b))
                  for k in REFERENCE]
        print("     %d -> %d unknowns: %s" % (a["unknowns"], b["unknowns"], ", ".join(orders)))


def main():
    rows = [run_level(size, cyl) for size, cyl in LEVELS]
    print_table(rows)
    checks = pr.Checks()
    fine, coarse = rows[-1], rows[0]
    for key, rtol in FINEST_RTOL.items():
        checks.check("finest %s within %g %% of %.11g" % (key, 100 * rtol, REFERENCE[key]),
                     fine["err_" + key] <= rtol,
                     "measured %.10g, relative error %.3e" % (fine[key], fine["err_" + key]))
    checks.check("cD error decreases from coarsest to finest level",
                 fine["err_cD"] < coarse["err_cD"],
                 "%.3e -> %.3e" % (coarse["err_cD"], fine["err_cD"]))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

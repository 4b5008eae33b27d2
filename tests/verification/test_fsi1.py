#!/usr/bin/python3
# pakfsi-test: timeout=600
"""Turek & Hron (2006) FSI1: steady flow past the cylinder with the elastic flag (Re = 20),
strongly coupled with remeshing every step (deck inputs/benchmarks/fsi1.dat: 12 backward-Euler
steps of 1 s, which is L-stable, to the steady state; about 126 k unknowns, 90 s on 2 cores).
Reference (REFERENCES.md, FSI1): ux(A) = 0.0227e-3 m, uy(A) = 0.8209e-3 m, drag = 14.295 N/m,
lift = 0.7638 N/m (fluid forces on cylinder and flag together).
Pass (issue tolerances): uy_A and drag within 2 %, ux_A and lift within 5 %; and the run has
settled: |uy_A(last) - uy_A(previous step)| <= 1 % of uy_A.
"""
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

REFERENCE = {"ux_A": 0.0227e-3, "uy_A": 0.8209e-3, "drag": 14.295, "lift": 0.7638}
TOLERANCE = {"ux_A": 0.05, "uy_A": 0.02, "drag": 0.02, "lift": 0.05}


def main():
    summary, wall = pr.run_deck(os.path.join(pr.ROOT, "inputs/benchmarks/fsi1.dat"), "fsi1")
    names, hist = pr.load_history("fsi1")
    uy = hist[:, names.index("uy_A")]
    checks = pr.Checks()
    print("FSI1: %d unknowns, %d steps, wall %.1f s (information)" %
          (summary["dofs"], summary["steps"], wall))
    print("   key     value          reference      error      tolerance")
    for key, ref in REFERENCE.items():
        err = summary[key] / ref - 1.0
        print("   %-6s  %.6e   %.6e   %+.3f %%   %.0f %%" % (key, summary[key], ref, 100 * err,
                                                          100 * TOLERANCE[key]))
        checks.check("%s within %.0f %%" % (key, 100 * TOLERANCE[key]), abs(err) <= TOLERANCE[key],
                     "%+.3f %%" % (100 * err))
    settle = abs(uy[-1] - uy[-2]) / abs(uy[-1])
    checks.check("uy_A settled (last step change <= 1 %)", settle <= 0.01, "%.3f %%" % (100 * settle))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

#!/usr/bin/python3
# pakfsi-test: timeout=600
"""Added-mass stability: monolithic against loosely coupled (partitioned) FSI.
Deck: inputs/examples/fsi_disk_uniform.dat (a disk carried by uniform flow: the exact solution
is rigid translation, so any transverse velocity vy of the disk is a perturbation grown from
round-off), coarser mesh (SIZE 0.4), 16 steps.
Reference: explicit Dirichlet-Neumann coupling amplifies perturbations by a factor growing with
the added-mass ratio rho_f / rho_s and diverges below some density ratio (Causin, Gerbeau &
Nobile 2005); the monolithic system has no such limit.
Checks: (1) monolithic at rho_s/rho_f = 1 stays bounded (max |vy| < 1e-8 U, |vx - U| < 1e-8 U)
for DT = 0.01, 0.05 and 0.2; (2) partitioned at rho_s/rho_f = 1 diverges: a per-step growth
factor of |vy| > 1.5 (fitted over the last 8 steps) and |vy| grown by more than 1e6 over the 16
steps; (3) the growth factor falls as rho_s/rho_f rises (1 > 3 > 10). Growth factors are printed
for 1, 3, 10, 30 (recorded: at 30 |vy| stays at round-off level within 16 steps).
"""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/fsi_disk_uniform.dat"
RATIOS = [1.0, 3.0, 10.0, 30.0]


def run(tag, density, dt, partitioned):
    """Run one variant; return (vx, vy) histories of the disk."""
    append = ["*COUPLING, TYPE=PARTITIONED"] if partitioned else []
    deck = pr.derive_deck(DECK, tag + ".dat", replace=[
        ("*MESH, SIZE=0.25", "*MESH, SIZE=0.4"),
        ("DENSITY=1.0, E=100.0", "DENSITY=%g, E=100.0" % density),
        ("*TRANSIENT, DT=0.05, END=1.0, OUTPUT_EVERY=5",
         "*TRANSIENT, DT=%g, END=%g, OUTPUT_EVERY=16" % (dt, 16 * dt))], append=append)
    pr.run_deck(deck, tag)
    names, hist = pr.load_history(tag)
    return hist[:, names.index("vx_disk")], hist[:, names.index("vy_disk")]


def growth_factor(vy):
    """Per-step amplification of |vy| fitted (log-linear) over the last 8 steps."""
    tail = np.abs(vy[-8:]) + 1e-300
    slope = np.polyfit(np.arange(len(tail)), np.log(tail), 1)[0]
    return math.exp(slope)


def main():
    checks = pr.Checks()
    for dt in (0.01, 0.05, 0.2):
        vx, vy = run("mono_%g" % dt, 1.0, dt, False)
        checks.check("monolithic, rho_s/rho_f = 1, DT = %g: bounded" % dt,
                     np.max(np.abs(vy)) < 1e-8 and np.max(np.abs(vx - 1.0)) < 1e-8,
                     "max|vy| = %.2e, max|vx - U| = %.2e" % (np.max(np.abs(vy)),
                                                           np.max(np.abs(vx - 1.0))))
    factors = {}
    for ratio in RATIOS:
        vx, vy = run("part_%g" % ratio, ratio, 0.05, True)
        factors[ratio] = growth_factor(vy)
        print("   partitioned, rho_s/rho_f = %4g: max|vy| = %.3e, growth factor per step %.3f"
              % (ratio, np.max(np.abs(vy)), factors[ratio]))
        if ratio == 1.0:
            grown = np.max(np.abs(vy[-3:])) / max(np.abs(vy[0]), 1e-300)
            checks.check("partitioned diverges at rho_s/rho_f = 1",
                         factors[ratio] > 1.5 and grown > 1e6,
                         "factor %.2f per step, |vy| grew %.1e x" % (factors[ratio], grown))
    checks.check("growth factor falls with the density ratio (1 > 3 > 10)",
                 factors[1.0] > factors[3.0] > factors[10.0],
                 "%.2f > %.2f > %.2f" % (factors[1.0], factors[3.0], factors[10.0]))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

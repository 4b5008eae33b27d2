#!/usr/bin/python3
# pakfsi-test: timeout=120
"""FSI + SSI: a disk settles onto the floor of a box and rests on its elastic supports.

Deck: inputs/examples/fsi_disk_on_wall.dat (Stokes, mu = 0.1; disk R = 0.5, rho = 1, g = 1, 48
contour nodes; *CONTACT d = 0.1, P_c = 20; *PASSAGE with ARREST_FRACTION = 0.001, ARREST_TIME =
0.5 s, no passage possible).
References: the weight of the discrete disk W_h = rho g A_h, A_h = (n/2) R^2 sin(2 pi/n)
= 0.783157 (the 48-gon); at rest the supports carry it (contact_fy = W_h) and the fluid force
vanishes; Newton's law for the body: contact_fy + fluid_fy - W_h = m a ~ 0.
Pass: the run is reported arrested (outcome 'arrested', passed false) and ends before END = 10 s;
the contact force within 0.5 % of W_h; |contact_fy + fluid_fy - W_h| <= 1e-3 W_h; the gap stays
in (0, d) at rest and positive at every step (it never closes, no mesher failure, no inverted
element); the history has the gap and contact columns.
Run time: about 5-8 s.
"""
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/fsi_disk_on_wall.dat"
R, RHO, G, N_CONTOUR, D = 0.5, 1.0, 1.0, 48, 0.1
END = 10.0
CONTACT_RTOL, BALANCE_RTOL = 0.005, 1e-3


def main():
    checks = pr.Checks()
    area = 0.5 * N_CONTOUR * R * R * math.sin(2.0 * math.pi / N_CONTOUR)
    weight = RHO * G * area
    summary, _ = pr.run_deck(pr.repo_path(DECK), "rest")
    header, rows = pr.load_history("rest")
    disk = summary["solids"]["disk"]
    checks.check("the disk is reported arrested and the run ends early",
                 summary.get("outcome") == "arrested" and summary.get("passed") is False
                 and disk.get("arrested") is True and summary["time"] < END,
                 "outcome %s, passed %s, t = %.4g s (END %g s), arrest_time %s"
                 % (summary.get("outcome"), summary.get("passed"), summary["time"], END,
                    disk.get("arrest_time")))
    cfy = pr.history_column(header, rows, "contact_fy_disk")
    ffy = pr.history_column(header, rows, "fy_disk")
    gap = pr.history_column(header, rows, "gap_min_disk")
    checks.check("contact force at rest within %.1f %% of the weight W_h = %.6f"
                 % (100 * CONTACT_RTOL, weight), abs(cfy[-1] - weight) <= CONTACT_RTOL * weight,
                 "contact_fy %.6f, error %+.2e" % (cfy[-1], (cfy[-1] - weight) / weight))
    balance = cfy[-1] + ffy[-1] - weight
    checks.check("force balance contact + fluid = W_h within %.0e W_h" % BALANCE_RTOL,
                 abs(balance) <= BALANCE_RTOL * weight,
                 "fluid_fy %.3e, residual %.2e W_h" % (ffy[-1], balance / weight))
    checks.check("gap positive at every step and within (0, d) at rest",
                 gap.min() > 0.0 and 0.0 < gap[-1] < D,
                 "min over the run %.5f, final %.5f, d = %g" % (gap.min(), gap[-1], D))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

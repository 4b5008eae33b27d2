#!/usr/bin/python3
# pakfsi-test: timeout=120
"""scripts/sweep on a 2 x 2 grid of tiny real cases, one failing on purpose (docs/sweeps.md).

Deck: tests/scripts/decks/poiseuille_template.dat (Stokes channel [0, L] x [0, 1], inlet
traction 8, mesh size 0.25, under a second per case). Grid L = 4, 2 x XP = 1, 3; the case
L = 2, XP = 3 puts a probe outside the channel: a deck error (exit 2).
Checks, with their references:
1. results.csv has 4 rows in case order: 3 'ok', 1 'failed:2' (the L=2, XP=3 case), and the
   failed case's stderr.txt holds its '*ERROR in read_model' line; the sweep exits 1;
2. the ok cases' values are the Poiseuille values: flux.outlet = Q = (8/L) / 12 and
   rtol 1e-3 (mesh error at size 0.25: 6e-5), and dp = p(0.5) - p(XP) = (8/L) (XP - 0.5), rtol
   1e-2 (the stabilised pressure at a probe half a channel height from the traction inlet on
   this coarse mesh: measured errors 1e-4 to 2.7e-3);
3. a rerun skips the 3 complete cases (progress lines 'skipped (complete)', their summary.json
   files untouched: same mtime) and runs the failed one again ('failed:2' line);
4. --case 0 runs only case 0 (one case folder in a fresh DIR);
5. --slurm FILE writes a script with '#SBATCH --array=0-3' and '--case "$SLURM_ARRAY_TASK_ID"'
   and runs nothing (no case folder created);
6. --timeout: a fake solver sleeping 30 s under --timeout 1 gets status 'timeout' in < 10 s;
7. bad command lines exit 2 with one '*ERROR in sweep' line (undefined --param syntax, --zip
   with unequal lists, a repeated value without --zip, two zipped cases alike);
8. --zip pairs may repeat a value of one list (G=6,6 with S=1,2): two cases, two folders.
Run time: about 5 s.
"""

import csv
import os
import subprocess
import sys
import time

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_checks import ScriptChecks  # noqa: E402

ROOT = os.environ["PAKFSI_ROOT"]
TMP = os.environ["PAKFSI_TMP"]
SWEEP = os.path.join(ROOT, "scripts", "sweep")
PAKFSI = os.path.join(os.environ["PAKFSI_BIN"], "pakfsi")
FAKE = os.path.join(ROOT, "tests", "scripts", "fake_pakfsi.py")
TEMPLATE = os.path.join(ROOT, "tests", "scripts", "decks", "poiseuille_template.dat")
P_IN = 8.0          # inlet traction of the template
H, MU = 1.0, 1.0    # channel height and viscosity of the template
X_UP = 0.5          # upstream probe
RTOL = 1.0e-3       # flow rate
DP_RTOL = 1.0e-2    # pressure drop (see the docstring)
GRID = ["--param", "L=4,2", "--param", "XP=1,3"]

CHECKS = ScriptChecks()
check = CHECKS.check


def sweep(*args):
    """Run scripts/sweep (with the pakfsi of the profile under test unless --pakfsi is given);
    return (exit code, stderr)."""
    args = list(args)
    if "--pakfsi" not in args:
        args += ["--pakfsi", PAKFSI]
    proc = subprocess.run([SWEEP] + args, capture_output=True, text=True, timeout=100)
    return proc.returncode, proc.stderr


def read_rows(out):
    """Rows of OUT/results.csv as dicts."""
    with open(os.path.join(out, "results.csv"), newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def test_grid(out):
    """1-3: the grid, its values, the rerun."""
    print("check 1: sweep of L=4,2 x XP=1,3 -> 4 rows, 3 ok, 1 failed:2 (L=2, XP=3)")
    rc, err = sweep(TEMPLATE, *GRID, "--out", out, "--jobs", "2", "--keys", "flux.outlet,dp")
    print("  measured: exit", rc, "\n" + err.strip())
    rows = read_rows(out)
    statuses = [(r["L"], r["XP"], r["status"]) for r in rows]
    print(f"  measured rows: {statuses}")
    check(rc == 1, "exit 1 (a case failed)")
    check(statuses == [("4", "1", "ok"), ("4", "3", "ok"), ("2", "1", "ok"),
                       ("2", "3", "failed:2")], "4 rows, in case order, 3 ok and 1 failed:2")
    failed_dir = os.path.join(out, rows[3]["folder"])
    with open(os.path.join(failed_dir, "stderr.txt"), encoding="utf-8") as handle:
        stderr_text = handle.read()
    check("*ERROR in read_model" in stderr_text and "not inside the fluid domain" in stderr_text,
          "the failed case's stderr.txt holds its error", stderr_text.strip())
    print(f"check 2: ok cases against Poiseuille: Q = (P/L) H^3/(12 mu) (rtol {RTOL}), "
          f"dp = (P/L)(XP - 0.5) (rtol {DP_RTOL})")
    for row in rows[:3]:
        length, xp = float(row["L"]), float(row["XP"])
        gradient = P_IN / length
        q_ref = gradient * H ** 3 / (12.0 * MU)
        dp_ref = gradient * (xp - X_UP)
        q, dp = float(row["flux.outlet"]), float(row["dp"])
        print(f"  measured L={row['L']} XP={row['XP']}: Q = {q:.8f} (ref {q_ref:.8f}), "
              f"dp = {dp:.8f} (ref {dp_ref:.8f}), wall {row['wall_s']} s")
        check(abs(q - q_ref) <= RTOL * q_ref, f"Q of case {row['case']}")
        check(abs(dp - dp_ref) <= DP_RTOL * dp_ref, f"dp of case {row['case']}")
    mtimes = [os.path.getmtime(os.path.join(out, r["folder"], "summary.json")) for r in rows[:3]]
    print("check 3: a rerun skips the 3 complete cases and retries the failed one")
    time.sleep(0.05)
    rc, err = sweep(TEMPLATE, *GRID, "--out", out, "--jobs", "2", "--keys", "flux.outlet,dp")
    print("  measured: exit", rc, "\n" + err.strip())
    skipped = [line for line in err.splitlines() if "skipped (complete)" in line]
    retried = [line for line in err.splitlines() if "L=2__XP=3 failed:2" in line]
    check(len(skipped) == 3 and len(retried) == 1, "3 skipped, the failed case rerun")
    after = [os.path.getmtime(os.path.join(out, r["folder"], "summary.json")) for r in rows[:3]]
    check(after == mtimes, "the complete cases' summary.json files are untouched")
    rows2 = read_rows(out)
    check([r["status"] for r in rows2] == ["ok", "ok", "ok", "failed:2"] and
          [r["flux.outlet"] for r in rows2] == [r["flux.outlet"] for r in rows],
          "results.csv rewritten with the same rows")


def test_single_case_and_slurm():
    """4-5: --case and --slurm."""
    print("check 4: --case 0 runs case 0 only")
    out = os.path.join(TMP, "one_case")
    rc, err = sweep(TEMPLATE, *GRID, "--out", out, "--case", "0")
    folders = sorted(f for f in os.listdir(out) if os.path.isdir(os.path.join(out, f)))
    print(f"  measured: exit {rc}, folders {folders}")
    check(rc == 0 and folders == ["L=4__XP=1"], "one case folder")
    rows = read_rows(out)
    check([r["status"] for r in rows] == ["ok", "pending", "pending", "pending"],
          "results.csv: case 0 ok, the others pending")
    print("check 5: --slurm writes a job-array script and runs nothing")
    out = os.path.join(TMP, "slurm_sweep")
    script = os.path.join(TMP, "sweep.slurm")
    rc, err = sweep(TEMPLATE, *GRID, "--out", out, "--slurm", script)
    with open(script, encoding="utf-8") as handle:
        text = handle.read()
    print(f"  measured: exit {rc}; script:\n{text}")
    check(rc == 0 and "#SBATCH --array=0-3" in text and
          '--case "$SLURM_ARRAY_TASK_ID"' in text and text.startswith("#!/bin/bash"),
          "array 0-3, one case per task")
    check(os.access(script, os.X_OK), "the script is executable")
    case_dirs = [f for f in os.listdir(out) if os.path.isdir(os.path.join(out, f))]
    check(not case_dirs, "no case ran", str(case_dirs))


def test_timeout_and_errors():
    """6-7: --timeout and bad command lines."""
    print("check 6: a case running past --timeout 1 is recorded as 'timeout'")
    deck = os.path.join(TMP, "fake.dat")
    with open(deck, "w", encoding="utf-8") as handle:
        handle.write("*HEADING\nfake\n")
    out = os.path.join(TMP, "timeout_sweep")
    start = time.monotonic()
    rc, err = sweep(deck, "--param", "P=1,5", "--set", "SLEEP=30", "--out", out,
                    "--pakfsi", FAKE, "--timeout", "1")
    wall = time.monotonic() - start
    rows = read_rows(out)
    print(f"  measured: exit {rc}, statuses {[r['status'] for r in rows]}, {wall:.1f} s")
    check([r["status"] for r in rows] == ["timeout", "timeout"] and wall < 10.0,
          "both cases timed out, promptly")
    print("check 7: bad command lines exit 2 with one *ERROR in sweep line")
    for args, expected in ((["--param", "L"], "expected NAME=v1,v2"),
                           (["--param", "L=1,2", "--param", "XP=1", "--zip"],
                            "--zip needs the same number of values"),
                           (["--param", "L=1", "--case", "5"], "--case 5"),
                           (["--param", "L=1,1"], "a value is repeated"),
                           (["--param", "L=1,1", "--param", "XP=2,2", "--zip"],
                            "share the folder")):
        rc, err = sweep(TEMPLATE, *args, "--out", os.path.join(TMP, "bad"))
        lines = [line for line in err.splitlines() if line.startswith("*ERROR in sweep: ")]
        print(f"  measured: {' '.join(args)} -> exit {rc}: {err.strip()}")
        check(rc == 2 and len(lines) == 1 and expected in lines[0], " ".join(args))


def test_zip_repeats():
    """8: zipped lists may repeat a value."""
    print("check 8: --param P=2,2 --param THRESHOLD=1,3 --zip: two cases")
    deck = os.path.join(TMP, "fake.dat")
    out = os.path.join(TMP, "zip_sweep")
    rc, err = sweep(deck, "--param", "P=2,2", "--param", "THRESHOLD=1,3", "--zip", "--out", out,
                    "--pakfsi", FAKE)
    rows = read_rows(out)
    print(f"  measured: exit {rc}, cases {[(r['folder'], r['passed']) for r in rows]}")
    check(rc == 0 and [(r["folder"], r["passed"]) for r in rows] ==
          [("P=2__THRESHOLD=1", "true"), ("P=2__THRESHOLD=3", "false")],
          "both zipped cases ran, each with its own outcome")


def main():
    """Run every check; exit 0 if all pass."""
    test_grid(os.path.join(TMP, "grid"))
    test_single_case_and_slurm()
    test_timeout_and_errors()
    test_zip_repeats()
    return CHECKS.verdict()


if __name__ == "__main__":
    sys.exit(main())

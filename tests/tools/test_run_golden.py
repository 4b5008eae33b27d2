#!/usr/bin/python3
# pakfsi-test: timeout=60
"""tests/golden/run_golden.py with a stand-in program (PAKFSI_GOLDEN_CMD) instead of pakfsi.

The stand-in reads 'key = value' lines of deck.dat (drag, exit, skip_csv) and writes
summary.json and history.csv into --out, recording the extra command-line arguments.
Checks: --update writes reference/; a rerun passes; a drag change inside the tolerance
(rtol 1e-3 of |5.57|) passes and outside fails with the worst entry printed; a failing run, a
missing output file and a case folder without deck.dat are reported with exit 1, 1 and 2; the
cmd_args of tolerances.json reach the program; a case limited to another build profile
("profiles") is skipped with exit 77 (the test runner's skip), and over several cases the worst
outcome wins (a pass and a skip: 77; a failure and a skip: 1; a bad case and a skip: 2).
"""

import json
import os
import subprocess
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from exit_case import check_exit_case  # noqa: E402

ROOT = os.environ.get("PAKFSI_ROOT", os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
DRIVER = os.path.join(ROOT, "tests", "golden", "run_golden.py")
TMP = os.path.abspath(os.environ.get("PAKFSI_TMP", "."))
failures = []

STAND_IN = r'''#!/usr/bin/python3
"""Stand-in for pakfsi: DECK --out DIR [args...]."""
import json, os, sys
deck, out = sys.argv[1], sys.argv[sys.argv.index("--out") + 1]
extra = [a for i, a in enumerate(sys.argv[2:], start=2)
         if a != "--out" and sys.argv[i - 1] != "--out"]
values = {}
for line in open(deck):
    if "=" in line:
        key, value = line.split("=")
        values[key.strip()] = float(value)
if values.get("exit", 0):
    print("*ERROR in stand_in: asked to fail", file=sys.stderr)
    sys.exit(int(values["exit"]))
with open(os.path.join(out, "summary.json"), "w") as f:
    json.dump({"drag": values["drag"], "args": extra, "timing": {"wall_s": 0.123}}, f)
if not values.get("skip_csv", 0):
    with open(os.path.join(out, "history.csv"), "w") as f:
        f.write("time,drag\n0.5,%r\n1.0,%r\n" % (values["drag"], 2 * values["drag"]))
'''


def write(path, text, executable=False):
    """Write a text file (optionally executable)."""
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(text)
    if executable:
        os.chmod(path, 0o755)


def driver(case_dir, *args):
    """Run run_golden.py on a case with the stand-in program; return (exit code, output)."""
    env = dict(os.environ, PAKFSI_GOLDEN_CMD=os.path.join(TMP, "stand_in.py"),
               PAKFSI_TMP=os.path.join(TMP, "runs"))
    proc = subprocess.run([sys.executable, DRIVER, case_dir, *args], capture_output=True,
                          text=True, env=env, check=False)
    return proc.returncode, proc.stdout + proc.stderr


def case(what, case_dir, args, expected_code, must_contain=()):
    """Run the driver once; check its exit code and the text it must print."""
    code, out = driver(case_dir, *args)
    check_exit_case(what, code, out, expected_code, must_contain, failures)


def main():
    """All cases."""
    write(os.path.join(TMP, "stand_in.py"), STAND_IN, executable=True)
    case_dir = os.path.join(TMP, "case_demo")
    os.makedirs(case_dir)
    deck = os.path.join(case_dir, "deck.dat")
    write(os.path.join(case_dir, "tolerances.json"), json.dumps({
        "summary.json": {"rtol": 1e-3, "atol": 0.0, "ignore": ["timing.*"]},
        "history.csv": {"rtol": 1e-3, "atol": 0.0, "columns": {"time": {"rtol": 0.0}}},
        "cmd_args": ["--np", "2"]}))
    write(deck, "drag = 5.57\n")
    case("--update writes reference/", case_dir, ["--update"], 0, ["updated"])
    ref_summary = os.path.join(case_dir, "reference", "summary.json")
    with open(ref_summary, encoding="utf-8") as handle:
        args = json.load(handle).get("args")
    ok = args == ["--np", "2"]
    print(f"{'ok  ' if ok else 'FAIL'} cmd_args reach the program: expected ['--np', '2'], "
          f"measured {args}")
    if not ok:
        failures.append("cmd_args")
    case("rerun passes", case_dir, [], 0, ["run_golden: PASS"])
    write(deck, "drag = 5.574\n")    # |diff| 0.004 <= 1e-3 * 5.57 (json) and 1e-3 * 11.14 (csv)
    case("change inside tolerance passes", case_dir, [], 0, ["run_golden: PASS"])
    write(deck, "drag = 5.58\n")     # |diff| 0.01 > 0.00557
    case("change outside tolerance fails", case_dir, [], 1,
         ["worst: drag: ref=5.57 out=5.58", "run_golden: FAIL"])
    write(deck, "drag = 5.57\nexit = 3\n")
    case("failing run fails", case_dir, [], 1, ["run exited with 3", "asked to fail"])
    write(deck, "drag = 5.57\nskip_csv = 1\n")
    case("missing output file fails", case_dir, [], 1, ["OUT file missing"])
    skip_case = os.path.join(TMP, "case_other_profile")
    os.makedirs(skip_case)
    write(os.path.join(skip_case, "deck.dat"), "drag = 5.57\n")
    write(os.path.join(skip_case, "tolerances.json"), json.dumps({
        "summary.json": {"rtol": 1e-3, "atol": 0.0}, "profiles": ["no_such_profile"]}))
    case("a case of another build profile skips", skip_case, [], 77,
         ["run_golden: SKIP", "reference made with the no_such_profile build"])
    write(deck, "drag = 5.57\n")
    case("a pass and a skip: the skip wins", case_dir, [skip_case], 77,
         ["run_golden: PASS", "run_golden: SKIP"])
    write(deck, "drag = 5.58\n")
    case("a failure and a skip: the failure wins", case_dir, [skip_case], 1,
         ["run_golden: FAIL", "run_golden: SKIP"])
    empty_case = os.path.join(TMP, "case_empty")
    os.makedirs(empty_case)
    case("case folder without deck.dat", empty_case, [], 2, ["no deck.dat"])
    case("a bad case and a skip: the bad case wins", empty_case, [skip_case], 2,
         ["no deck.dat", "run_golden: SKIP"])
    print(f"{len(failures)} case(s) failed: {failures}" if failures else "all cases passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
# pakfsi-test: timeout=120
# pakfsi-test: may-skip
"""Golden-output regression of every case folder tests/golden/<case>/ (those holding a deck.dat):
runs tests/golden/run_golden.py on all of them, which runs the deck and compares summary.json,
history.csv and results.h5 with reference/ by scripts/numdiff.py.
Reference: the stored outputs, checked by hand against the analytical values named in each
case's README.md. Tolerance: each case's tolerances.json (rtol 1e-8, atol 1e-12; timing block
ignored). Passes when every case passes and at least one case was found; skips (exit 77, the
runner's skip) when none failed but a case was skipped: a case whose tolerances.json limits it
to other build profiles ("profiles": ["release"] under the debug build), a legitimate skip.
Run time: about 3 s.
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DRIVER = os.path.join(HERE, "run_golden.py")
DECK_NAME = "deck.dat"
EXIT_PASS, EXIT_SKIP = 0, 77       # run_golden.py's exit codes for all passed / a case skipped


def case_folders():
    """Every sub-folder of tests/golden holding a deck.dat, sorted."""
    return sorted(os.path.join(HERE, d) for d in os.listdir(HERE)
                  if os.path.isfile(os.path.join(HERE, d, DECK_NAME)))


def main():
    cases = case_folders()
    print("golden cases: %s" % ", ".join(os.path.basename(c) for c in cases), flush=True)
    if not cases:
        print("*ERROR in test_golden: no case folder found under %s" % HERE)
        print("FAIL")
        return 1
    out = os.environ.get("PAKFSI_TMP", os.getcwd())
    proc = subprocess.run([sys.executable, DRIVER] + cases + ["--out", out], check=False)
    verdict = {EXIT_PASS: "PASS", EXIT_SKIP: "SKIP"}.get(proc.returncode, "FAIL")
    print("%s: run_golden.py exited %d on %d case(s)%s"
          % (verdict, proc.returncode, len(cases),
             " (a case skipped: see its 'run_golden: SKIP' line)" if verdict == "SKIP" else ""))
    return proc.returncode if verdict != "FAIL" else 1


if __name__ == "__main__":
    sys.exit(main())

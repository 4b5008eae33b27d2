#!/usr/bin/python3
# pakfsi-test: timeout=120
"""The progress line of an FSI run says when a *PASSAGE rule may end the run before END.

Deck: inputs/ctc_capillary.dat as shipped (the cell passes at about step 56, long before END,
and *PASSAGE STOP=YES ends the run there), then with STOP=NO and --steps 3.
Reference: fsi_report.fsi_progress: the time left is (loop wall time / simulated time advanced)
x (END - t); while a *PASSAGE rule with STOP=YES may stop the run it is an upper bound, printed
'left <= L s (may end earlier: *PASSAGE)'; at the step where the rule stops the run nothing is
left: 'left 0.0 s (ended by *PASSAGE)'; without STOP the line is the plain 'left L s'.
Pass (exact): one progress line per step of history.csv; every line but the last reads
'left <= L s (may end earlier: *PASSAGE)' with L > 0; the last 'left 0.0 s (ended by
*PASSAGE)', its step = summary.json steps, outcome 'passed'; with STOP=NO the 3 lines end
'left L s' with L > 0 and name no *PASSAGE.
Run time: about 10 s.
"""
import os
import re
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/ctc_capillary.dat"
PASSAGE_TAIL = "ARREST_MEASURE=CENTROID\n"
PROGRESS_RE = re.compile(r"^step (\d+)  t = .*  left (.*)$", re.M)
BOUND_RE = re.compile(r"^<= +(\S+) s \(may end earlier: \*PASSAGE\)$")
ENDED = re.compile(r"^ +0\.0 s \(ended by \*PASSAGE\)$")
PLAIN_RE = re.compile(r"^ +(\S+) s$")


def progress_lines(stderr):
    """(step, text after 'left') of every progress line."""
    return [(int(m.group(1)), m.group(2)) for m in PROGRESS_RE.finditer(stderr)]


def main():
    checks = pr.Checks()
    proc, wall = pr.run_pakfsi([pr.repo_path(DECK), "--out", "stop"])
    summary = pr.load_summary("stop")
    _, rows = pr.load_history("stop")
    lines = progress_lines(proc.stderr)
    checks.check("one progress line per step", len(lines) == len(rows) > 1,
                 "%d lines, %d rows (%.1f s)" % (len(lines), len(rows), wall))
    bounds = [BOUND_RE.match(text) for _, text in lines[:-1]]
    checks.check("every line before the last: 'left <= L s (may end earlier: *PASSAGE)', L > 0",
                 all(b is not None and float(b.group(1)) > 0.0 for b in bounds),
                 lines[0][1] if lines else "")
    checks.check("the last line: 'left 0.0 s (ended by *PASSAGE)' at the summary's last step",
                 bool(lines) and ENDED.match(lines[-1][1]) is not None
                 and lines[-1][0] == summary["steps"] and summary.get("outcome") == "passed",
                 lines[-1][1] if lines else "")

    deck = pr.derive_deck(DECK, "nostop.dat",
                          replace=[(PASSAGE_TAIL, PASSAGE_TAIL.rstrip("\n") + ", STOP=NO\n")])
    proc, _ = pr.run_pakfsi([deck, "--out", "nostop", "--steps", "3"])
    plain = [PLAIN_RE.match(text) for _, text in progress_lines(proc.stderr)]
    checks.check("STOP=NO: 3 plain lines 'left L s', L > 0",
                 len(plain) == 3 and all(p is not None and float(p.group(1)) > 0.0
                                         for p in plain))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

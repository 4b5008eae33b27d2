#!/usr/bin/python3
# pakfsi-test: timeout=300
"""A step whose Newton line search fails is retried at half the step, and where no smaller step
is allowed the run stops with exit code 3 and keeps its checkpoint.

Deck: inputs/chip_soft_stiff.dat with DT_MIN = 1.2e-4 s and *NEWTON, LINE_SEARCH=YES, at most
30 steps. In this scene a cell
squeezes a thin film against a post from about t = 16 ms on, and there the full Newton step stops
reducing the residual: on the release build the line search fails at dt = 3.56e-4 s and again at
1.78e-4 s in step 23 (the DT_MIN = 6e-5 variant continues at 8.9e-5 s). Which step it is depends
on the build's round-off, so it is read from the run's own messages, not assumed.
Reference: docs/theory.md 3.2 (a failed line search fails the solve) and docs/deck.md *TRANSIENT
(a failed FSI step is retried with half the step down to DT_MIN, then the run stops with exit
code 3, last checkpoint kept); docs/outputs.md for summary.json.
Pass (all exact): exit code 3; the *ERROR line names step N and says 'line search failed' and
'no smaller step allowed'; before it a *WARNING for the same step N says 'line search failed'
and 'retrying with dt' (the halved step was tried); summary.json: complete false,
failure.step = N, failure.exit_code = 3, last_good_step.step = N - 1; checkpoint.bin exists.
Run time: 1-2 min (23 steps of 23 k unknowns).
"""
import os
import re
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/chip_soft_stiff.dat"
TAIL = "OUTPUT_EVERY=5, MAX_MOVE=0.5\n"
ERROR_RE = re.compile(r"^\*ERROR in run_fsi_model: step (\d+) \(t = +\S+ s\): (.*)$", re.M)


def main():
    checks = pr.Checks()
    deck = pr.derive_deck(DECK, "line_search.dat",
                          replace=[(TAIL, TAIL.rstrip("\n") + ", DT_MIN=1.2e-4\n")],
                          append=["*NEWTON, LINE_SEARCH=YES"])
    proc, wall = pr.run_pakfsi([deck, "--out", "failed", "--quiet", "--steps", "30"],
                               expect_rc=None)
    checks.check("exit code 3 (numerical failure)", proc.returncode == pr.EXIT_NUMERICAL,
                 "%d (%.1f s)" % (proc.returncode, wall))
    match = ERROR_RE.search(proc.stderr)
    if not checks.check("an *ERROR line of run_fsi_model names the failed step", match is not None):
        return checks.finish()
    step, message = int(match.group(1)), match.group(2)
    checks.check("the *ERROR line: line search failed, no smaller step allowed",
                 "line search failed" in message and "no smaller step allowed" in message,
                 message[:160])
    retried = re.search(r"^\*WARNING in run_fsi_model: step %d \(t = .*line search failed.*"
                        r"retrying with dt = " % step, proc.stderr, re.M)
    checks.check("step %d was first retried with half the step after a failed line search" % step,
                 retried is not None)
    summary = pr.load_summary("failed")
    failure = summary.get("failure", {})
    checks.check("summary.json: complete false, failure.step = %d, exit_code 3" % step,
                 summary.get("complete") is False and failure.get("step") == step
                 and failure.get("exit_code") == pr.EXIT_NUMERICAL, str(failure)[:160])
    checks.check("last_good_step.step = %d" % (step - 1),
                 summary.get("last_good_step", {}).get("step") == step - 1)
    checks.check("checkpoint.bin kept", os.path.isfile(os.path.join("failed", "checkpoint.bin")))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

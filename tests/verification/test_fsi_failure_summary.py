#!/usr/bin/python3
# pakfsi-test: timeout=120
"""An FSI run that fails numerically (exit 3) still writes summary.json, for sweeps that read
summaries.

Deck: inputs/ctc_capillary.dat with *NEWTON, MAX_ITER=6 and DT_MIN = DT/4
(pakfsi_run.failing_scene_deck: the default scene needs 5-7 Newton iterations per step from
about step 25 on, so a step fails at every allowed size and the run stops; which step that is
depends on the build's round-off and is read from the run's own *ERROR line, not assumed).
Reference: the rule of docs/deck.md (*TRANSIENT): a failed FSI step is retried with half the
step down to DT_MIN, then the run stops with exit code 3; docs/outputs.md: its summary.json has
complete = false, failure {message, step, time, exit_code} and last_good_step {step, time}.
Pass (all exact: integers, and times written from the same doubles, %.17g): exit code 3; the
*ERROR line names step N; summary.json: complete false, failure.step = N, failure.message = the
*ERROR line's message, failure.exit_code = 3, failure.time = the t of the *ERROR line (its
5 significant digits, rtol 1e-5) and later than the last good step; last_good_step.step = N - 1
= steps = the rows of history.csv; last_good_step.time = time = the last history time; the
*PASSAGE outcome 'undecided' with no 'passed' key. Contrast: the same deck cut by --steps 3
(exit 0) has complete false and no failure keys.
Run time: about 3-5 s.
"""
import os
import re
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/ctc_capillary.dat"
ERROR_RE = re.compile(r"^\*ERROR in run_fsi_model: (step (\d+) \(t = +(\S+) s\): .*)$", re.M)
LABEL_RTOL = 1e-5   # the *ERROR line's time has 5 significant digits (es12.5)


def main():
    checks = pr.Checks()
    deck = pr.failing_scene_deck("failing.dat")
    proc, wall = pr.run_pakfsi([deck, "--out", "failed", "--quiet"], expect_rc=None)
    checks.check("exit code 3 (numerical failure)", proc.returncode == pr.EXIT_NUMERICAL,
                 "%d (%.1f s)" % (proc.returncode, wall))
    match = ERROR_RE.search(proc.stderr)
    if not checks.check("an *ERROR line of run_fsi_model names the failed step", match is not None):
        return checks.finish()
    message, step, t_label = match.group(1), int(match.group(2)), float(match.group(3))
    checks.check("summary.json written", os.path.isfile(os.path.join("failed", "summary.json")))
    summary = pr.load_summary("failed")
    failure = summary.get("failure", {})
    good = summary.get("last_good_step", {})
    header, rows = pr.load_history("failed")
    times = pr.history_column(header, rows, "time")
    checks.check("complete is false", summary.get("complete") is False)
    checks.check("failure.step = the step of the *ERROR line", failure.get("step") == step,
                 "%s vs %d" % (failure.get("step"), step))
    checks.check("failure.message = the *ERROR line's message",
                 failure.get("message") == message, repr(failure.get("message")))
    checks.check("failure.exit_code = 3", failure.get("exit_code") == pr.EXIT_NUMERICAL)
    t_fail = failure.get("time", float("nan"))
    checks.check("failure.time = the *ERROR line's t (rtol %g)" % LABEL_RTOL,
                 abs(t_fail - t_label) <= LABEL_RTOL * abs(t_label), "%r vs %r" % (t_fail, t_label))
    checks.check("last_good_step.step = failure.step - 1 = steps = history rows",
                 good.get("step") == step - 1 == summary.get("steps") == len(rows),
                 "%s, %d, %s, %d" % (good.get("step"), step - 1, summary.get("steps"), len(rows)))
    checks.check("last_good_step.time = time = the last history time < failure.time",
                 len(times) > 0 and good.get("time") == summary.get("time") == times[-1] < t_fail,
                 "%r, %r, %r" % (good.get("time"), summary.get("time"),
                                 times[-1] if len(times) else None))
    checks.check("*PASSAGE outcome 'undecided', no 'passed' key",
                 summary.get("outcome") == "undecided" and "passed" not in summary,
                 str(summary.get("outcome")))

    pr.run_pakfsi([pr.repo_path(DECK), "--out", "cut", "--steps", "3", "--quiet"])
    cut = pr.load_summary("cut")
    checks.check("a run cut by --steps 3: complete false, steps 3, no failure keys",
                 cut.get("complete") is False and cut.get("steps") == 3
                 and "failure" not in cut and "last_good_step" not in cut)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

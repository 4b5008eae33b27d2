#!/usr/bin/python3
# pakfsi-test: timeout=120
"""A fluid mesh that cannot be made in the middle of an FSI run of a valid deck is a numerical
failure: exit 3 with summary.json (complete = false), never exit 2 (bad input).

Deck: the default scene inputs/ctc_capillary.dat (one fluid remesh per step). Stand-in tools in
a folder named by PAKFSI_BIN (the other tool the real one) make the mesh fail at step
GOOD_STEPS + 1, after GOOD_STEPS steps meshed by the real tools:
 1. a meshgen that refuses the graph with exit 2 and an *ERROR line (what the real meshgen
    does when a moved cell's contour crosses itself or a wall);
 2. a tri2quad whose mesh has its first quad numbered clockwise (a mesh that stays inverted
    after the interface midpoints are placed: fsi_interface.repair_after_snapping).
And a meshgen that refuses the first mesh of the run (the deck's own geometry) still gives exit
2 (tests/verification/test_mesh_tool_failure.sh covers the tool's other exit codes).
Reference: docs/deck.md (*TRANSIENT) and docs/outputs.md: a step that cannot be done stops the
run with exit 3 and one line "*ERROR in run_fsi_model: step N (t = ... s): <cause>"; its
summary.json has complete = false, failure {step, message, exit_code = 3} and last_good_step.
Pass (all exact): exit code 3; the *ERROR line names step GOOD_STEPS + 1 and the cause
(meshgen's *ERROR line; 'still inverted'); summary.json: complete false, failure.step =
GOOD_STEPS + 1, failure.message = the *ERROR line's message, failure.exit_code = 3,
last_good_step.step = GOOD_STEPS = the rows of history.csv; no "retrying" warning (the mesh
is made around the solids at the step's start, so a smaller step cannot change it).
Run time: about 5 s.
"""
import os
import re
import shutil
import stat

import pakfsi_run as pr

DECK = "inputs/ctc_capillary.dat"
GOOD_STEPS = 3
ERROR_RE = re.compile(r"^\*ERROR in run_fsi_model: (step (\d+) \(t = +\S+ s\): .*)$", re.M)

# A tool that runs the real one for its first GOOD_STEPS calls (counted in a file beside it)
# and then does BREAK; {real} is the real tool, BREAK a shell fragment.
STAND_IN = """#!/bin/sh
count_file="$(dirname "$0")/calls"
n=$(cat "$count_file" 2>/dev/null || echo 0)
n=$((n + 1))
echo $n > "$count_file"
if [ $n -le {good} ]; then exec "{real}" "$@"; fi
{brk}
"""
REFUSE = 'echo "*ERROR in meshgen: $1: stand-in refusal"\nexit 2\n'
# Run the real tri2quad, then number quad 1 clockwise: "1 a b c d" -> "1 a d c b".
CLOCKWISE = """"{real}" "$@" || exit $?
awk 'q == 1 && $1 == 1 {{ print $1, $2, $5, $4, $3; q = 2; next }}
     $1 == "quads" {{ q = 1 }} {{ print }}' "$2" > "$2.cw" && mv "$2.cw" "$2"
"""


def stand_in(folder, tool, good, brk):
    """Folder with the real tools and `tool` replaced by a stand-in that breaks after `good`
    calls; returns its absolute path."""
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    for name in ("meshgen", "tri2quad"):
        shutil.copy(os.path.join(pr.BIN, name), folder)
    path = os.path.join(folder, tool)
    real = os.path.join(pr.BIN, tool)
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(STAND_IN.format(good=good, real=real, brk=brk.format(real=real)))
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
    return os.path.abspath(folder)


def run_with_tools(tools, out):
    """Run the default scene with the tools of folder `tools`; return the process."""
    os.environ["PAKFSI_BIN"] = tools
    try:
        proc, _ = pr.run_pakfsi([pr.repo_path(DECK), "--out", out, "--quiet"], expect_rc=None)
    finally:
        del os.environ["PAKFSI_BIN"]
    return proc


def check_mid_run_failure(checks, name, proc, out, cause):
    """The checks of a run whose mesh failed at step GOOD_STEPS + 1 with `cause` in its line."""
    checks.check(name + ": exit code 3 (numerical failure)",
                 proc.returncode == pr.EXIT_NUMERICAL, str(proc.returncode))
    match = ERROR_RE.search(proc.stderr)
    if not checks.check(name + ": an *ERROR line of run_fsi_model", match is not None,
                        proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else ""):
        return
    message, step = match.group(1), int(match.group(2))
    checks.check(name + ": it names step %d and the cause" % (GOOD_STEPS + 1),
                 step == GOOD_STEPS + 1 and cause in message, message)
    checks.check(name + ": no retry with a smaller step", "retrying" not in proc.stderr)
    if not checks.check(name + ": summary.json written",
                        os.path.isfile(os.path.join(out, "summary.json"))):
        return
    summary = pr.load_summary(out)
    failure = summary.get("failure", {})
    _, rows = pr.load_history(out)
    checks.check(name + ": complete false, failure {step, message, exit_code 3}",
                 summary.get("complete") is False and failure.get("step") == step and
                 failure.get("message") == message and failure.get("exit_code") == 3,
                 "%s %s %s" % (summary.get("complete"), failure.get("step"),
                               failure.get("exit_code")))
    checks.check(name + ": last_good_step.step = %d = history rows" % GOOD_STEPS,
                 summary.get("last_good_step", {}).get("step") == GOOD_STEPS == len(rows),
                 "%s, %d" % (summary.get("last_good_step"), len(rows)))


def main():
    checks = pr.Checks()
    tools = stand_in("tools_refuse", "meshgen", GOOD_STEPS, REFUSE)
    proc = run_with_tools(tools, "refused")
    check_mid_run_failure(checks, "meshgen refuses", proc, "refused",
                          "meshgen failed (exit 2)")
    checks.check("meshgen refuses: its *ERROR line quoted",
                 "*ERROR in meshgen: " in proc.stderr and "stand-in refusal" in proc.stderr)

    tools = stand_in("tools_clockwise", "tri2quad", GOOD_STEPS, CLOCKWISE)
    proc = run_with_tools(tools, "inverted")
    check_mid_run_failure(checks, "inverted mesh", proc, "inverted", "still inverted")

    tools = stand_in("tools_first", "meshgen", 0, REFUSE)
    proc = run_with_tools(tools, "first")
    checks.check("meshgen refuses the first mesh: exit code 2 (bad input)",
                 proc.returncode == pr.EXIT_BAD_INPUT, str(proc.returncode))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

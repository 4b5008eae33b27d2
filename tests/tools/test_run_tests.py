#!/usr/bin/python3
# pakfsi-test: timeout=120
"""tests/run_tests.py on a temporary tree with dummy tests.

Tree: tests/a/test_pass.sh (checks its environment), tests/a/test_fail.sh (exit 3),
tests/a/test_slow.sh (timeout=1 declared, sleeps 30 s in a child), tests/a/test_serial.sh
(serial), tests/a/test_noexec.sh (no execute bit: not run), tests/golden/c/reference/test_ref.sh
(inside a reference folder: not run), build/release/tests/test_compiled (a "compiled" test),
tests/a/test_skip.sh (prints why, exits 77) and tests/a/test_mayskip.sh (the same, declaring
may-skip).
Expected (the runner's documented behaviour, tests/run_tests.py): last line
"3 passed, 2 failed, 2 skipped" (and it parses as "N passed, N failed" + ", N skipped"), exit 1,
"FAIL a/test_fail.sh (exit 3", the timeout reported, the failing log's tail printed, the slow
test's child killed, a log per test kept, "SKIP tests/a/test_skip.sh (...): <its reason>";
skips alone: exit 0; under CI=true the skip without may-skip is a failure naming may-skip (exit
1, "0 passed, 1 failed, 1 skipped") and the may-skip one stays a skip; -k selects; no matching
test -> exit 1 and "no test ran"; --list marks the serial and the may-skip tests.
"""

import os
import re
import subprocess
import sys
import time

ROOT = os.environ.get("PAKFSI_ROOT", os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
RUNNER = os.path.join(ROOT, "tests", "run_tests.py")
TMP = os.path.abspath(os.environ.get("PAKFSI_TMP", "."))
TREE = os.path.join(TMP, "tree")
CHILD_PID_FILE = os.path.join(TMP, "slow_child.pid")
failures = []

DUMMIES = {
    "tests/a/test_pass.sh": """#!/bin/sh
# checks the environment the runner promises
[ "$PWD" = "$PAKFSI_TMP" ] || { echo "cwd $PWD is not PAKFSI_TMP $PAKFSI_TMP"; exit 1; }
[ -z "$(ls -A .)" ] || { echo "PAKFSI_TMP not empty"; exit 1; }
[ "$PAKFSI_ROOT" = "@TREE@" ] || { echo "PAKFSI_ROOT=$PAKFSI_ROOT"; exit 1; }
[ "$PAKFSI_BIN" = "@TREE@/bin" ] || { echo "PAKFSI_BIN=$PAKFSI_BIN"; exit 1; }
[ "$PAKFSI_BUILD" = "@TREE@/build/release" ] || { echo "PAKFSI_BUILD=$PAKFSI_BUILD"; exit 1; }
[ "$OMPI_ALLOW_RUN_AS_ROOT" = 1 ] && [ "$OMPI_ALLOW_RUN_AS_ROOT_CONFIRM" = 1 ] || exit 1
[ "$OPENBLAS_NUM_THREADS" = 1 ] || exit 1
echo "environment ok"
""",
    "tests/a/test_fail.sh": "#!/bin/sh\necho 'marker line of the failing test'\nexit 3\n",
    "tests/a/test_slow.sh": "#!/bin/sh\n# pakfsi-test: timeout=1\nsleep 30 &\n"
                            "echo $! > @PIDFILE@\nwait\n",
    "tests/a/test_serial.sh": "#!/bin/sh\n# pakfsi-test: serial\necho serial\n",
    "tests/a/test_noexec.sh": "#!/bin/sh\nexit 1\n",
    "tests/golden/c/reference/test_ref.sh": "#!/bin/sh\nexit 1\n",
    "build/release/tests/test_compiled": "#!/bin/sh\necho compiled ok\n",
    "tests/a/test_skip.sh": "#!/bin/sh\necho 'skip: the frobnicator is not installed'\nexit 77\n",
    "tests/a/test_mayskip.sh": "#!/bin/sh\n# pakfsi-test: may-skip\n"
                               "echo 'skip: reference of another profile'\nexit 77\n",
}
SUMMARY_RE = re.compile(r"^(\d+) passed, (\d+) failed, (\d+) skipped$")
NOT_EXECUTABLE = {"tests/a/test_noexec.sh"}


def build_tree():
    """Create the dummy tree under TMP."""
    for rel, text in DUMMIES.items():
        path = os.path.join(TREE, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(text.replace("@TREE@", TREE).replace("@PIDFILE@", CHILD_PID_FILE))
        os.chmod(path, 0o644 if rel in NOT_EXECUTABLE else 0o755)


def runner(*args, ci=False):
    """Run the runner on the tree (CI=true in its environment if ci, else no CI variable);
    return (exit code, output, elapsed s)."""
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    if ci:
        env["CI"] = "true"
    start = time.monotonic()
    proc = subprocess.run([sys.executable, RUNNER, "--root", TREE, *args], capture_output=True,
                          text=True, check=False, env=env)
    return proc.returncode, proc.stdout + proc.stderr, time.monotonic() - start


def check(what, condition, expected, measured):
    """Print one check; record a failure."""
    print(f"{'ok  ' if condition else 'FAIL'} {what}: expected {expected}, measured {measured}")
    if not condition:
        failures.append(what)


def pid_alive(pid, wait_s=3.0):
    """True when a process with this id still runs (not a zombie) after up to wait_s seconds."""
    deadline = time.monotonic() + wait_s
    while True:
        try:
            with open(f"/proc/{pid}/stat", encoding="utf-8") as handle:
                state = handle.read().rsplit(")", 1)[1].split()[0]
        except OSError:
            return False
        if state == "Z":
            return False
        if time.monotonic() > deadline:
            return True
        time.sleep(0.1)


def main():
    """All checks."""
    build_tree()
    code, out, elapsed = runner("--jobs", "2")
    print("     | " + out.strip().replace("\n", "\n     | "))
    lines = out.strip().splitlines()
    check("summary line", lines[-1] == "3 passed, 2 failed, 2 skipped",
          "'3 passed, 2 failed, 2 skipped'", repr(lines[-1]))
    match = SUMMARY_RE.match(lines[-1])
    check("summary parses as 'N passed, N failed' + ', N skipped'",
          match is not None and match.groups() == ("3", "2", "2"), "(3, 2, 2)",
          match.groups() if match else "no match")
    check("skip line with the test's reason",
          "SKIP tests/a/test_skip.sh (" in out
          and "): skip: the frobnicator is not installed" in out,
          "'SKIP tests/a/test_skip.sh (...): skip: the frobnicator is not installed'",
          "present" if "SKIP tests/a/test_skip.sh" in out else "absent")
    check("exit code with failures", code == 1, 1, code)
    check("failing test line", "FAIL tests/a/test_fail.sh (exit 3," in out,
          "'FAIL tests/a/test_fail.sh (exit 3, ...'", "present" if "exit 3," in out else "absent")
    check("log tail of the failure printed", "marker line of the failing test" in out, "present",
          "present" if "marker line of the failing test" in out else "absent")
    check("timeout reported", "FAIL tests/a/test_slow.sh (timeout 1 s" in out,
          "'FAIL tests/a/test_slow.sh (timeout 1 s, ...'",
          "present" if "timeout 1 s" in out else "absent")
    check("run time bounded by the declared timeout", elapsed < 20.0, "< 20 s (30 s sleep "
          "killed after 1 s)", f"{elapsed:.1f} s")
    with open(CHILD_PID_FILE, encoding="utf-8") as handle:
        child = int(handle.read())
    alive = pid_alive(child)
    check("child of the timed-out test killed", not alive, "dead within 3 s",
          f"pid {child} " + ("alive" if alive else "dead"))
    for name in ("PASS tests/a/test_pass.sh", "PASS build/release/tests/test_compiled",
                 "PASS tests/a/test_serial.sh"):
        check(f"'{name}' line", name in out, "present", "present" if name in out else "absent")
    for name in ("test_noexec", "test_ref"):
        check(f"{name} not run", f"PASS tests/a/{name}" not in out and f"FAIL tests/a/{name}"
              not in out and "reference/test_ref" not in out, "absent", "absent")
    log_dir = os.path.join(TREE, "build", "release", "test-logs")
    logs = sorted(os.listdir(log_dir)) if os.path.isdir(log_dir) else []
    check("one log per test kept", len(logs) == 7, 7, logs)

    code, out, _ = runner("-k", "skip")
    last = out.strip().splitlines()[-1]
    check("skips alone pass the run", code == 0 and last == "0 passed, 0 failed, 2 skipped",
          "exit 0, '0 passed, 0 failed, 2 skipped'", f"exit {code}, {last!r}")
    code, out, _ = runner("-k", "skip", ci=True)
    last = out.strip().splitlines()[-1]
    check("CI=true: a skip without may-skip fails, the may-skip one stays a skip",
          code == 1 and last == "0 passed, 1 failed, 1 skipped"
          and "FAIL tests/a/test_skip.sh (skipped under CI=true without '# pakfsi-test: may-skip'"
          in out and "SKIP tests/a/test_mayskip.sh (" in out,
          "exit 1, '0 passed, 1 failed, 1 skipped', FAIL test_skip.sh naming may-skip, "
          "SKIP test_mayskip.sh", f"exit {code}, {last!r}")

    code, out, _ = runner("-k", "test_pass")
    last = out.strip().splitlines()[-1]
    check("-k test_pass", code == 0 and last == "1 passed, 0 failed, 0 skipped",
          "exit 0, '1 passed, 0 failed, 0 skipped'", f"exit {code}, {last!r}")
    code, out, _ = runner("-k", "no_such_test")
    check("-k with no match", code == 1 and "no test ran" in out and
          out.strip().splitlines()[-1] == "0 passed, 0 failed, 0 skipped",
          "exit 1, 'no test ran', '0 passed, 0 failed, 0 skipped'", f"exit {code}, {out.strip()!r}")
    code, out, _ = runner("--list")
    check("--list", code == 0 and "tests/a/test_serial.sh [serial]" in out
          and "tests/a/test_slow.sh [timeout 1 s]" in out and out.count("[timeout") == 7
          and "tests/a/test_mayskip.sh [may-skip]" in out and out.count("[may-skip]") == 1,
          "exit 0, 7 tests, serial, may-skip and timeout marked", f"exit {code}, {out.strip()!r}")
    print(f"{len(failures)} check(s) failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

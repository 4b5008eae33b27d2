#!/usr/bin/python3
"""pakfsi test runner: discovers every test, runs it in a fresh scratch folder, reports.

Discovery
  1. every executable regular file named test_* under <root>/tests/ (recursively), except inside
     tests/golden/<case>/reference/ folders and hidden or __pycache__ folders;
  2. every executable file <root>/build/<profile>/tests/test_* (compiled test programs).

Each test runs with cwd = PAKFSI_TMP (a fresh empty folder) and the environment
  PAKFSI_ROOT, PAKFSI_BIN, PAKFSI_BUILD, PAKFSI_TMP, PAKFSI_PROFILE,
  OMPI_ALLOW_RUN_AS_ROOT=1, OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1, OPENBLAS_NUM_THREADS=1.
A script may declare, in its first 20 lines,
  # pakfsi-test: timeout=N      (seconds; default --timeout, 600)
  # pakfsi-test: serial         (runs alone, after the parallel batch)
  # pakfsi-test: may-skip       (a skip of this test is legitimate, also under CI)
Skips: a test that cannot run here (a missing optional tool, another build profile's reference)
exits with 77 (EXIT_SKIP, as automake's test driver) after printing why. It is reported
"SKIP name (1.2 s): <last line of its log>" and counted apart. Under CI=true, a skip of a test
that does not declare may-skip is a failure ("FAIL name (skipped, ...)"): CI has every tool.
Output: one line per test "PASS name (1.2 s)" / "FAIL name (exit 3, 4.5 s)" / "SKIP ...", the
last 40 lines of the log of every failure, and, alone on the last line,
"N passed, N failed, N skipped".
Logs: <root>/build/<profile>/test-logs/<name>.log. Exit 0 if no test failed (skips allowed), 1 if
any failed or if no test ran at all, 2 on a bad command line.
"""

import argparse
import concurrent.futures
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

DEFAULT_TIMEOUT_S = 600.0     # per-test wall-clock limit [s]
DEFAULT_JOBS = 2              # tests run at the same time
# Time limits are stated for the release build; other profiles (debug: -O0 and run-time checks)
# run several times slower, so their limits are multiplied by this factor.
SLOW_PROFILE_TIMEOUT_FACTOR = 8.0
DIRECTIVE_LINES = 20          # how many leading lines may hold "# pakfsi-test:" directives
LOG_TAIL_LINES = 40           # lines of a failing test's log that are printed
KILL_GRACE_S = 5.0            # wait after SIGTERM before SIGKILL [s]
DIRECTIVE_RE = re.compile(r"#\s*pakfsi-test:\s*(.*)$")
EXIT_SKIP = 77                # exit code of a test that skipped (automake's convention)
PASSED, FAILED, SKIPPED = "passed", "failed", "skipped"   # outcomes of one test run


class TestCase:
    """One discovered test: its executable, display name and run settings."""

    def __init__(self, path, name, directives):
        self.path = path                      # absolute path of the executable
        self.name = name                      # display name (path relative to the root)
        self.timeout = directives.timeout     # wall-clock limit [s]
        self.serial = directives.serial       # True: must run alone
        self.may_skip = directives.may_skip   # True: a skip is legitimate, also under CI


class Directives:
    """The '# pakfsi-test:' settings of one test."""

    def __init__(self, timeout):
        self.timeout = timeout    # wall-clock limit [s]
        self.serial = False       # runs alone
        self.may_skip = False     # a skip is not a failure under CI


def read_directives(path, default_timeout):
    """Return the Directives of the '# pakfsi-test:' lines of a script.

    path: test file; default_timeout: limit [s] when none is declared. Binary files (compiled
    tests) carry no directives and get the defaults."""
    found = Directives(default_timeout)
    try:
        with open(path, "rb") as handle:
            if handle.read(2) != b"#!":
                return found
        with open(path, "r", encoding="utf-8", errors="replace") as handle:
            for _, line in zip(range(DIRECTIVE_LINES), handle):
                match = DIRECTIVE_RE.search(line)
                if not match:
                    continue
                for word in match.group(1).replace(",", " ").split():
                    if word == "serial":
                        found.serial = True
                    elif word == "may-skip":
                        found.may_skip = True
                    elif word.startswith("timeout="):
                        found.timeout = float(word.split("=", 1)[1])
                    else:
                        print(f"*WARNING in read_directives: {path}: unknown directive {word!r}")
    except (OSError, ValueError) as err:
        print(f"*WARNING in read_directives: {path}: {err}")
    return found


def is_reference_folder(rel_parts):
    """True when a folder (path parts relative to tests/) is tests/golden/<case>/reference..."""
    return len(rel_parts) >= 3 and rel_parts[0] == "golden" and rel_parts[2] == "reference"


def is_executable_file(path):
    """True for a regular file with the execute bit for the current user."""
    return os.path.isfile(path) and os.access(path, os.X_OK)


def discover_script_tests(root, default_timeout):
    """Return the executable test_* files under <root>/tests (sorted by name)."""
    tests_dir = os.path.join(root, "tests")
    found = []
    for folder, subfolders, files in os.walk(tests_dir):
        rel = os.path.relpath(folder, tests_dir)
        rel_parts = [] if rel == "." else rel.split(os.sep)
        subfolders[:] = sorted(
            d for d in subfolders
            if not d.startswith(".") and d != "__pycache__"
            and not is_reference_folder(rel_parts + [d]))
        for fname in sorted(files):
            if not fname.startswith("test_"):
                continue
            path = os.path.join(folder, fname)
            if not is_executable_file(path):
                with open(path, "rb") as handle:
                    if handle.read(2) == b"#!":
                        print(f"*WARNING in discover_script_tests: {path} has a shebang but "
                              "no execute bit: not run")
                continue
            found.append(TestCase(path, os.path.relpath(path, root),
                                  read_directives(path, default_timeout)))
    return found


def discover_compiled_tests(root, build_dir, default_timeout):
    """Return the executable test_* programs in <build_dir>/tests (sorted by name)."""
    test_bin = os.path.join(build_dir, "tests")
    if not os.path.isdir(test_bin):
        return []
    found = []
    for fname in sorted(os.listdir(test_bin)):
        path = os.path.join(test_bin, fname)
        if fname.startswith("test_") and is_executable_file(path):
            found.append(TestCase(path, os.path.relpath(path, root),
                                  read_directives(path, default_timeout)))
    return found


def timeout_factor(profile):
    """Multiplier of the stated time limits for a build profile (1 for release)."""
    return 1.0 if profile == "release" else SLOW_PROFILE_TIMEOUT_FACTOR


def safe_name(name):
    """File-system-safe form of a test name (used for its log file and scratch folder)."""
    return re.sub(r"[^A-Za-z0-9_.-]", "__", name)


def test_environment(root, build_dir, profile, tmp_dir):
    """Environment of one test run: the caller's, plus the PAKFSI_* and MPI/BLAS settings."""
    env = dict(os.environ)
    env.update({
        "PAKFSI_ROOT": root,
        # The release programs live in <root>/bin, every other profile's in its build folder.
        "PAKFSI_BIN": os.path.join(root, "bin") if profile == "release"
        else os.path.join(build_dir, "bin"),
        "PAKFSI_BUILD": build_dir,
        "PAKFSI_TMP": tmp_dir,
        "PAKFSI_PROFILE": profile,
        "OMPI_ALLOW_RUN_AS_ROOT": "1",
        "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
        "OPENBLAS_NUM_THREADS": "1",
    })
    core = blas_core_type()
    if core:
        env["OPENBLAS_CORETYPE"] = core
    return env


def blas_core_type(cpuinfo="/proc/cpuinfo"):
    """OpenBLAS kernel set the tests pin: "Haswell" on an x86-64 CPU with AVX2 and FMA, else None
    (OpenBLAS picks). Its kernels for newer CPUs (SkylakeX, AVX-512) sum in another order; the
    roundoff then moves a remeshed fluid mesh of the golden FSI scenes (chip_short: a different
    mesh at step 3, 1e-5 relative in the cell velocities), whose references were made with the
    Haswell kernels."""
    try:
        with open(cpuinfo, encoding="utf-8", errors="replace") as handle:
            for line in handle:
                if line.startswith("flags"):
                    flags = set(line.split(":", 1)[1].split())
                    return "Haswell" if {"avx2", "fma"} <= flags else None
    except OSError:
        pass
    return None


def kill_process_group(proc):
    """Stop a test and every process it started (it runs in its own session)."""
    for sig, wait_s in ((signal.SIGTERM, KILL_GRACE_S), (signal.SIGKILL, None)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(timeout=wait_s)
            return
        except subprocess.TimeoutExpired:
            continue


def run_one(test, root, build_dir, profile, log_dir, tmp_root):
    """Run one test; return (outcome PASSED/FAILED/SKIPPED, status text, elapsed [s], log path)."""
    tag = safe_name(test.name)
    log_path = os.path.join(log_dir, tag + ".log")
    tmp_dir = os.path.join(tmp_root, tag)
    shutil.rmtree(tmp_dir, ignore_errors=True)
    os.makedirs(tmp_dir)
    env = test_environment(root, build_dir, profile, tmp_dir)
    start = time.monotonic()
    with open(log_path, "wb") as log:
        try:
            proc = subprocess.Popen([test.path], cwd=tmp_dir, env=env, stdout=log,
                                    stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                    start_new_session=True)
        except OSError as err:
            log.write(f"*ERROR in run_one: cannot start {test.path}: {err}\n".encode())
            return FAILED, "cannot start", time.monotonic() - start, log_path
        try:
            code = proc.wait(timeout=test.timeout * timeout_factor(profile))
        except subprocess.TimeoutExpired:
            kill_process_group(proc)
            elapsed = time.monotonic() - start
            log.write(f"\n*ERROR in run_one: timeout after "
                      f"{test.timeout * timeout_factor(profile):g} s\n".encode())
            return FAILED, f"timeout {test.timeout:g} s", elapsed, log_path
        # Stray children of a finished test (e.g. a leftover mpirun) are stopped too.
        kill_process_group(proc)
    elapsed = time.monotonic() - start
    if code in (0, EXIT_SKIP):
        shutil.rmtree(tmp_dir, ignore_errors=True)
        return (PASSED, "ok", elapsed, log_path) if code == 0 else \
            (SKIPPED, "skipped", elapsed, log_path)
    if code < 0:
        return FAILED, f"signal {-code}", elapsed, log_path
    return FAILED, f"exit {code}", elapsed, log_path


def skip_reason(log_path):
    """The last non-blank line of a skipped test's log (where it says why it skipped)."""
    lines = [line.strip() for line in log_tail(log_path, LOG_TAIL_LINES).splitlines()]
    lines = [line for line in lines if line]
    return lines[-1] if lines else "(no reason printed)"


def ci_run():
    """True when the environment says this is a CI run (CI=true, as CI services set it)."""
    return os.environ.get("CI", "").strip().lower() == "true"


def log_tail(log_path, nlines):
    """Last nlines lines of a log file, as one string."""
    try:
        with open(log_path, "r", encoding="utf-8", errors="replace") as handle:
            lines = handle.readlines()
    except OSError as err:
        return f"(no log: {err})\n"
    return "".join(lines[-nlines:])


class Reporter:
    """Prints results as they come in (one lock, so parallel reports do not interleave)."""

    def __init__(self, skips_fail):
        self.lock = threading.Lock()
        self.skips_fail = skips_fail   # True (CI): a skip without may-skip is a failure
        self.passed = 0
        self.skipped = 0
        self.failed = []

    def report(self, test, result):
        """Print the PASS/SKIP/FAIL line of one test (and its log tail on failure)."""
        outcome, status, elapsed, log_path = result
        with self.lock:
            if outcome == PASSED:
                self.passed += 1
                print(f"PASS {test.name} ({elapsed:.1f} s)", flush=True)
                return
            if outcome == SKIPPED and (test.may_skip or not self.skips_fail):
                self.skipped += 1
                print(f"SKIP {test.name} ({elapsed:.1f} s): {skip_reason(log_path)}", flush=True)
                return
            if outcome == SKIPPED:
                status = "skipped under CI=true without '# pakfsi-test: may-skip'"
            self.failed.append(test.name)
            print(f"FAIL {test.name} ({status}, {elapsed:.1f} s)", flush=True)
            print(f"---- last {LOG_TAIL_LINES} lines of {log_path}")
            sys.stdout.write(log_tail(log_path, LOG_TAIL_LINES))
            print("----", flush=True)


def run_all(tests, jobs, root, build_dir, profile):
    """Run the parallel tests (up to jobs at a time), then the serial ones alone; return the
    Reporter."""
    log_dir = os.path.join(build_dir, "test-logs")
    os.makedirs(log_dir, exist_ok=True)
    os.makedirs(os.path.join(build_dir, "test-tmp"), exist_ok=True)
    # One scratch root per runner, so two runners at once never share (or delete) a test folder.
    tmp_root = tempfile.mkdtemp(prefix="run-", dir=os.path.join(build_dir, "test-tmp"))
    reporter = Reporter(skips_fail=ci_run())
    parallel = [t for t in tests if not t.serial]
    serial = [t for t in tests if t.serial]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(run_one, t, root, build_dir, profile, log_dir, tmp_root): t
                   for t in parallel}
        for future in concurrent.futures.as_completed(futures):
            reporter.report(futures[future], future.result())
    for test in serial:
        reporter.report(test, run_one(test, root, build_dir, profile, log_dir, tmp_root))
    shutil.rmtree(tmp_root, ignore_errors=True)
    return reporter


def parse_arguments(argv):
    """Command line of the runner."""
    default_root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description="Run the pakfsi test suite.")
    parser.add_argument("--profile", default="release", help="build profile (release, debug)")
    parser.add_argument("--jobs", "-j", type=int, default=DEFAULT_JOBS,
                        help="tests run in parallel (default %(default)s)")
    parser.add_argument("-k", dest="select", action="append", default=[],
                        help="run only tests whose name contains SUBSTRING (repeatable: any)")
    parser.add_argument("--list", action="store_true", help="list the selected tests and exit")
    parser.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT_S,
                        help="default per-test limit [s] (default %(default)s)")
    parser.add_argument("--root", default=default_root, help="repository root (default: ..)")
    return parser.parse_args(argv)


def main(argv):
    """Discover, select, run and summarise; return the exit code."""
    args = parse_arguments(argv)
    root = os.path.abspath(args.root)
    build_dir = os.path.join(root, "build", args.profile)
    tests = (discover_script_tests(root, args.timeout)
             + discover_compiled_tests(root, build_dir, args.timeout))
    if args.select:
        tests = [t for t in tests if any(s in t.name for s in args.select)]
    if args.list:
        for test in tests:
            flags = ((" [serial]" if test.serial else "") + (" [may-skip]" if test.may_skip else "")
                     + f" [timeout {test.timeout:g} s]")
            print(test.name + flags)
        return 0
    if not tests:
        print("*ERROR in run_tests: no test ran (none found"
              + (f" matching {args.select}" if args.select else "") + ")")
        print(summary_line(0, 0, 0))
        return 1
    reporter = run_all(tests, args.jobs, root, build_dir, args.profile)
    if reporter.failed:
        print("failed: " + " ".join(sorted(reporter.failed)))
    print(summary_line(reporter.passed, len(reporter.failed), reporter.skipped), flush=True)
    return 1 if reporter.failed else 0


def summary_line(passed, failed, skipped):
    """The runner's closing line: "N passed, N failed, N skipped"."""
    return f"{passed} passed, {failed} failed, {skipped} skipped"


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

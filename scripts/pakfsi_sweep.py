"""pakfsi_sweep: parameter sweeps and critical-value searches over pakfsi decks.

Shared by scripts/sweep and scripts/critical_pressure (docs/sweeps.md); importable from Python:

    import sys; sys.path.insert(0, "<repo>/scripts"); import pakfsi_sweep as ps
    run = ps.PakfsiRunner(deck, "runs/crit_d12", "P_CMH2O", settings={"D_CELL": "12"})
    result = ps.find_critical(run, lo=2.0, hi=20.0, rtol=0.05)
    result["critical"], result["bracket"]

find_critical only calls run_case(value) -> bool (or a dict with a boolean "passed"), so it also
searches any Python function; PakfsiRunner objects are picklable, so several searches run in
parallel with concurrent.futures (one per core, each with its own folder).
Only the standard library is used.
"""

import concurrent.futures
import csv
import fcntl
import hashlib
import itertools
import json
import math
import os
import re
import signal
import subprocess
import sys
import threading
import time

EXIT_OK, EXIT_INTERNAL, EXIT_USAGE, EXIT_SEARCH_FAILED = 0, 1, 2, 3
STDERR_TAIL_LINES = 40          # lines of a failed run's stderr kept in its stderr.txt
KILL_GRACE_S = 5.0              # wait after SIGTERM before SIGKILL on a timeout [s]
DEFAULT_MAX_WIDEN = 3           # bracket widenings (lo/2 or 2 hi) before giving up
NAME_RE = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")   # a deck parameter name (docs/deck.md)
UNSAFE_FOLDER_CHARS = re.compile(r"[^A-Za-z0-9._+=-]")
REPO_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_PAKFSI = os.path.join(REPO_ROOT, "bin", "pakfsi")


class SweepError(Exception):
    """A user-facing failure: bad command line, missing file, a search that cannot finish.

    exit_code: EXIT_USAGE (2) for bad input, EXIT_SEARCH_FAILED (3) for a search that failed."""

    def __init__(self, message, exit_code=EXIT_USAGE):
        super().__init__(message)
        self.exit_code = exit_code


class UndecidedRun(SweepError):
    """A run whose outcome is unknown: it crashed, or its summary.json has no boolean outcome."""

    def __init__(self, message):
        super().__init__(message, EXIT_SEARCH_FAILED)


def error_line(routine, message):
    """The house error line: '*ERROR in <routine>: <message>'."""
    return f"*ERROR in {routine}: {message}"


# ---------------------------------------------------------------------------------------------
# Parameters and cases
# ---------------------------------------------------------------------------------------------

def parse_param_spec(spec):
    """'NAME=v1,v2,...' -> (NAME, [v1, v2, ...]) with the values as text (passed to --set)."""
    name, sep, values = spec.partition("=")
    name = name.strip()
    if not sep or not NAME_RE.match(name):
        raise SweepError(f"--param {spec!r}: expected NAME=v1,v2,... (NAME: a letter, then "
                         "letters, digits and _)")
    items = [v.strip() for v in values.split(",")]
    if not items or any(not v or " " in v or "{" in v or "}" in v for v in items):
        raise SweepError(f"--param {spec!r}: empty value, blank or brace in a value")
    return name, items


def parse_setting(spec):
    """'NAME=VALUE' -> (NAME, VALUE) for --set."""
    name, sep, value = spec.partition("=")
    name, value = name.strip(), value.strip()
    if not sep or not NAME_RE.match(name) or not value:
        raise SweepError(f"--set {spec!r}: expected NAME=VALUE")
    return name, value


def solver_program(path):
    """--pakfsi PATH -> its absolute path; SweepError unless it is an executable program."""
    program = os.path.abspath(path)
    if not os.access(program, os.X_OK):
        raise SweepError(f"--pakfsi {path}: not an executable program")
    return program


def build_cases(params, zipped=False):
    """The cases of a sweep, in order: a list of dicts {NAME: value text}.

    params: [(NAME, [values])] in command-line order; zipped: pair the i-th values of every
    parameter (all lists must have one length) instead of the Cartesian product (the last
    parameter varies fastest)."""
    if not params:
        raise SweepError("no --param given")
    names = [name for name, _ in params]
    if len({n.upper() for n in names}) != len(names):
        raise SweepError(f"a parameter is swept twice: {', '.join(names)}")
    lists = [values for _, values in params]
    for name, values in params:
        if not zipped and len(set(values)) != len(values):
            raise SweepError(f"--param {name}: a value is repeated")
    if zipped:
        if len({len(v) for v in lists}) != 1:
            raise SweepError("--zip needs the same number of values for every --param, got "
                             + ", ".join(f"{n}: {len(v)}" for n, v in params))
        combos = zip(*lists)
    else:
        combos = itertools.product(*lists)
    return [dict(zip(names, combo)) for combo in combos]


def case_folder_name(case):
    """Folder name of a case from its values, e.g. 'L=4__XP=3' (unsafe characters -> '_')."""
    return "__".join(UNSAFE_FOLDER_CHARS.sub("_", f"{name}={value}")
                     for name, value in case.items())


def check_unique_folders(cases):
    """Fail if two cases map to one folder name."""
    seen = {}
    for index, case in enumerate(cases):
        folder = case_folder_name(case)
        if folder in seen:
            raise SweepError(f"cases {seen[folder]} and {index} share the folder {folder!r}")
        seen[folder] = index


# ---------------------------------------------------------------------------------------------
# Running pakfsi
# ---------------------------------------------------------------------------------------------

def pakfsi_command(pakfsi, deck, out_dir, settings, np_ranks=1):
    """The command line of one run: pakfsi DECK --out DIR --quiet --set N=V ... [--np N]."""
    cmd = [pakfsi, deck, "--out", out_dir, "--quiet"]
    for name, value in settings.items():
        cmd += ["--set", f"{name}={value}"]
    if np_ranks > 1:
        cmd += ["--np", str(np_ranks)]
    return cmd


def run_command(cmd, stderr_path, timeout=None, env=None, append=False):
    """Run cmd in its own process group with stderr into stderr_path (appended to with
    append, else replaced).

    Returns (status, exit code or None, wall time [s]); status is 'ok', 'failed:<code>' or
    'timeout'. On a timeout the whole process group (the run and, under --np, its mpirun and
    ranks) gets SIGTERM, then SIGKILL after KILL_GRACE_S."""
    start = time.monotonic()
    with open(stderr_path, "ab" if append else "wb") as err:
        try:
            proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err,
                                    start_new_session=True, env=env)
        except OSError as exc:
            err.write(f"cannot start {cmd[0]}: {exc}\n".encode())
            return f"failed:{EXIT_INTERNAL}", EXIT_INTERNAL, time.monotonic() - start
        try:
            code = proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            stop_process_group(proc)
            return "timeout", None, time.monotonic() - start
    wall = time.monotonic() - start
    return ("ok" if code == 0 else f"failed:{code}"), code, wall


def stop_process_group(proc):
    """SIGTERM the process group of proc (started with start_new_session), then SIGKILL."""
    for sig, grace in ((signal.SIGTERM, KILL_GRACE_S), (signal.SIGKILL, None)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(timeout=grace)
            return
        except subprocess.TimeoutExpired:
            continue


def keep_stderr_tail(stderr_path, lines=STDERR_TAIL_LINES):
    """Cut the file to its last `lines` lines; return them as text."""
    try:
        with open(stderr_path, "r", encoding="utf-8", errors="replace") as handle:
            tail = handle.readlines()[-lines:]
    except OSError:
        return ""
    with open(stderr_path, "w", encoding="utf-8") as handle:
        handle.writelines(tail)
    return "".join(tail)


def read_json(path):
    """A JSON file holding an object, as a dict; None if missing, unreadable or not an object."""
    try:
        with open(path, "r", encoding="utf-8") as handle:
            data = json.load(handle)
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def read_summary(run_dir):
    """summary.json of a run folder as a dict, or None if missing or unreadable."""
    return read_json(os.path.join(run_dir, "summary.json"))


def write_json(path, data):
    """Write data as indented JSON to path atomically (a temporary file, then a rename)."""
    with open(path + ".tmp", "w", encoding="utf-8") as handle:
        json.dump(data, handle, indent=1)
    os.replace(path + ".tmp", path)


def remove_if_present(path):
    """Delete a file if it exists."""
    try:
        os.remove(path)
    except FileNotFoundError:
        pass


def child_environment(threads_per_run):
    """Environment of the runs: OPENBLAS_NUM_THREADS so that runs x threads <= cores, unless
    the caller set it."""
    env = dict(os.environ)
    env.setdefault("OPENBLAS_NUM_THREADS", str(max(1, threads_per_run)))
    return env


# ---------------------------------------------------------------------------------------------
# summary.json keys
# ---------------------------------------------------------------------------------------------

def lookup_key(summary, path):
    """Value at a dotted key path ('flux.outlet', 'probes.upstream.2'); None if absent."""
    node = summary
    for part in path.split("."):
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return None
    return node


def top_level_scalars(summaries):
    """Keys of the top-level numbers, booleans and strings of the summaries, first seen first."""
    keys = []
    for summary in summaries:
        for key, value in summary.items():
            if isinstance(value, (int, float, str, bool)) and key not in keys:
                keys.append(key)
    return keys


def csv_cell(value):
    """Text of a summary value in results.csv: repr of numbers, true/false, JSON of objects."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (int, str)):
        return str(value)
    return json.dumps(value, separators=(",", ":"))


# ---------------------------------------------------------------------------------------------
# Sweep
# ---------------------------------------------------------------------------------------------

CASE_RECORD = "case.json"       # per case folder: status, exit code, wall time, settings


class Sweep:
    """A sweep: the deck, its cases, where they run and how."""

    def __init__(self, deck, cases, out_dir, pakfsi=DEFAULT_PAKFSI, np_ranks=1, settings=None,
                 keys=None, timeout=None):
        self.deck = os.path.abspath(deck)
        self.cases = cases                      # [ {NAME: value} ]
        self.out_dir = os.path.abspath(out_dir)
        self.pakfsi = pakfsi
        self.np_ranks = np_ranks
        self.settings = dict(settings or {})    # fixed --set values of every case
        self.keys = keys                        # summary keys for results.csv (None: default)
        self.timeout = timeout
        check_unique_folders(cases)

    def case_dir(self, index):
        """Folder of case `index`."""
        return os.path.join(self.out_dir, case_folder_name(self.cases[index]))

    def is_complete(self, index):
        """True if the case's summary.json says "complete": true."""
        summary = read_summary(self.case_dir(index))
        return bool(summary) and summary.get("complete") is True

    def run_case(self, index, threads_per_run=1):
        """Run case `index` (whatever its state); return its record (also in case.json)."""
        folder = self.case_dir(index)
        os.makedirs(folder, exist_ok=True)
        remove_if_present(os.path.join(folder, "summary.json"))
        stderr_path = os.path.join(folder, "stderr.txt")
        settings = dict(self.settings)
        settings.update(self.cases[index])
        cmd = pakfsi_command(self.pakfsi, self.deck, folder, settings, self.np_ranks)
        status, code, wall = run_command(cmd, stderr_path, self.timeout,
                                         child_environment(threads_per_run))
        if status == "ok":
            remove_if_present(stderr_path)
        else:
            keep_stderr_tail(stderr_path)
        record = {"case": index, "status": status, "exit_code": code, "wall_s": wall,
                  "settings": settings}
        write_json(os.path.join(folder, CASE_RECORD), record)
        return record

    def case_record(self, index):
        """The stored record of a case (case.json), or a 'pending' one if it never ran."""
        record = read_json(os.path.join(self.case_dir(index), CASE_RECORD))
        if record is None:
            return {"case": index, "status": "pending", "exit_code": None, "wall_s": None}
        if record.get("status") == "ok" and not self.is_complete(index):
            record["status"] = "incomplete"
        return record

    def write_results(self):
        """Write DIR/results.csv from the case folders (under a lock, atomically); return the
        path. Columns: case, folder, the swept parameters, status, wall_s, the summary keys."""
        path = os.path.join(self.out_dir, "results.csv")
        os.makedirs(self.out_dir, exist_ok=True)
        with open(os.path.join(self.out_dir, ".results.lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            records = [self.case_record(i) for i in range(len(self.cases))]
            summaries = [read_summary(self.case_dir(i)) if r["status"] == "ok" else None
                         for i, r in enumerate(records)]
            keys = self.keys
            if keys is None:
                keys = top_level_scalars([s for s in summaries if s])
            names = list(self.cases[0].keys()) if self.cases else []
            tmp = path + ".tmp"
            with open(tmp, "w", newline="", encoding="utf-8") as handle:
                writer = csv.writer(handle)
                writer.writerow(["case", "folder"] + names + ["status", "wall_s"] + keys)
                for i, (record, summary) in enumerate(zip(records, summaries)):
                    wall = record.get("wall_s")
                    row = [i, case_folder_name(self.cases[i])]
                    row += [self.cases[i][n] for n in names]
                    row += [record["status"], "" if wall is None else f"{wall:.3f}"]
                    row += [csv_cell(lookup_key(summary, k)) if summary else "" for k in keys]
                    writer.writerow(row)
            os.replace(tmp, path)
        return path

    def run(self, jobs, only_case=None, log=sys.stderr):
        """Run every case not yet complete (or only case `only_case`), `jobs` at a time, with a
        progress line per case; then write results.csv. Returns the list of records."""
        import concurrent.futures
        indices = range(len(self.cases)) if only_case is None else [only_case]
        todo, records = [], {}
        done = 0
        for i in indices:
            if self.is_complete(i):
                done += 1
                records[i] = self.case_record(i)
                print(f"[{done}/{len(indices)}] case {i} {case_folder_name(self.cases[i])} "
                      "skipped (complete)", file=log, flush=True)
            else:
                todo.append(i)
        cores = os.cpu_count() or 1
        threads = max(1, cores // max(1, min(jobs, len(todo) or 1) * self.np_ranks))
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
            futures = {pool.submit(self.run_case, i, threads): i for i in todo}
            for future in concurrent.futures.as_completed(futures):
                i = futures[future]
                record = future.result()
                records[i] = record
                done += 1
                print(f"[{done}/{len(indices)}] case {i} {case_folder_name(self.cases[i])} "
                      f"{record['status']} {record['wall_s']:.1f} s", file=log, flush=True)
        self.write_results()
        return [records[i] for i in indices]


def slurm_script(sweep_argv, n_cases, out_dir, np_ranks, job_name, timeout=None):
    """Text of a Slurm job-array script: one array task per case, each running
    'scripts/sweep <same arguments> --case $SLURM_ARRAY_TASK_ID'."""
    def quote(arg):
        return "'" + arg.replace("'", "'\\''") + "'"
    lines = ["#!/bin/bash",
             f"#SBATCH --job-name={job_name}",
             f"#SBATCH --array=0-{n_cases - 1}",
             f"#SBATCH --ntasks={np_ranks}",
             "#SBATCH --cpus-per-task=1",
             f"#SBATCH --output={out_dir}/slurm_%A_%a.out"]
    if timeout:
        minutes = int(math.ceil(timeout / 60.0)) + 1
        lines.append(f"#SBATCH --time={minutes}")
    lines += ["# Written by scripts/sweep --slurm: one array task per case (docs/sweeps.md).",
              "# Each task runs one case and rewrites results.csv from the finished cases.",
              "set -eu",
              "exec " + " ".join(quote(a) for a in sweep_argv)
              + ' --case "$SLURM_ARRAY_TASK_ID"', ""]
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# Critical-value search
# ---------------------------------------------------------------------------------------------

def outcome_of(result):
    """The boolean outcome of a run_case result (a bool, or a dict with 'passed')."""
    value = result.get("passed") if isinstance(result, dict) else result
    if not isinstance(value, bool):
        raise UndecidedRun(f"run_case returned {result!r}, not a boolean outcome")
    return value


def converged(lo, hi, tol, rtol):
    """True when the bracket [lo, hi] is within tol (absolute) or rtol * |hi| (relative)."""
    width = hi - lo
    if tol is not None:
        return width <= tol
    return width <= rtol * abs(hi)


def widened_down(lo, hi):
    """A lower end below lo: lo/2 when lo > 0, else lo - (hi - lo)."""
    return lo / 2.0 if lo > 0 else lo - (hi - lo)


def widened_up(lo, hi):
    """An upper end above hi: 2 hi when hi > 0, else hi + (hi - lo)."""
    return 2.0 * hi if hi > 0 else hi + (hi - lo)


def round_points(lo, hi, tol, rtol, parallel):
    """The values of one round of a search on [lo, hi] with `parallel` runs at a time: m
    equally spaced interior points (m = parallel, or fewer when fewer already bring the bracket
    within the tolerance; m = 1 is plain bisection)."""
    for m in range(1, parallel):
        if converged(hi - (hi - lo) / (m + 1), hi, tol, rtol):
            break
    else:
        m = parallel
    return [((m + 1 - j) * lo + j * hi) / (m + 1) for j in range(1, m + 1)]  # m = 1: (lo + hi)/2


def run_round(run_case, values):
    """run_case at every value, concurrently (threads: run_case waits on subprocesses); returns
    [(value, result or the exception it raised)] in the order of values; a single value runs
    in the calling thread."""
    def attempt(value):
        try:
            return run_case(value)
        except Exception as err:  # noqa: BLE001 (handed back to find_critical, which re-raises)
            return err

    if len(values) == 1:
        return [(values[0], attempt(values[0]))]
    with concurrent.futures.ThreadPoolExecutor(max_workers=len(values)) as pool:
        return list(zip(values, pool.map(attempt, values)))


def find_critical(run_case, lo, hi, tol=None, rtol=0.05, max_runs=20, max_widen=DEFAULT_MAX_WIDEN,
                  log=None, parallel=1):
    """Smallest value at which run_case passes, by bisection.

    run_case(value) -> bool, or a dict with a boolean 'passed' (other entries are kept in the run
    list); it raises UndecidedRun (or returns a non-boolean) when the outcome is unknown, which
    stops the search. The outcome must be monotone: fails below the critical value, passes at
    and above it. lo must fail and hi pass; otherwise the bracket is widened (lo -> lo/2 or
    hi -> 2 hi, at most max_widen times each, told on `log`), then SweepError. Stops when
    hi - lo <= tol (absolute, if given) or <= rtol * |hi|; SweepError if that takes more than
    max_runs runs.
    parallel = k > 1 runs k values at a time (run_case must then be thread-safe, as
    PakfsiRunner is): lo and hi together, then rounds of k equally spaced points, the bracket
    shrinking k + 1 times per round instead of 2 (fewer rounds, more runs: for a 10-fold
    narrowing 2 rounds of 2 runs instead of 4 runs one after the other). Non-monotone outcomes
    within a round: hi is the lowest value seen to pass, lo the highest failing one below it.
    Returns a dict: critical (= hi, the smallest value seen to pass), midpoint, bracket [lo, hi],
    tol, rtol, runs [{value, passed, ...}], widened [text], n_runs, rounds."""
    if not (lo < hi):
        raise SweepError(f"the bracket needs lo < hi, got lo={lo!r}, hi={hi!r}")
    if tol is not None and not tol > 0:
        raise SweepError(f"the tolerance must be > 0, got {tol!r}")
    if tol is None and not (rtol is not None and rtol > 0):
        raise SweepError(f"the relative tolerance must be > 0, got {rtol!r}")
    if parallel < 1:
        raise SweepError(f"parallel runs must be >= 1, got {parallel!r}")
    runs, widened, known = [], [], {}
    rounds = [0]

    def evaluate_all(values):
        values = [v for v in values if v not in known]
        if not values:
            return
        if len(runs) + len(values) > max_runs:
            raise SweepError(f"{max_runs} runs done and the bracket [{lo!r}, {hi!r}] is not "
                             "within the tolerance yet (raise --max-runs)", EXIT_SEARCH_FAILED)
        rounds[0] += 1
        first_error = None
        for value, result in run_round(run_case, values):
            if isinstance(result, Exception):
                first_error = first_error or result
                continue
            try:
                passed = outcome_of(result)
            except UndecidedRun as err:
                first_error = first_error or err
                continue
            entry = {"value": value, "passed": passed}
            if isinstance(result, dict):
                entry.update({k: v for k, v in result.items() if k not in entry})
            runs.append(entry)
            known[value] = passed
        if first_error is not None:
            raise first_error

    def evaluate(value):
        evaluate_all([value])
        return known[value]

    def say(text):
        widened.append(text)
        if log is not None:
            print(text, file=log, flush=True)

    if parallel > 1:
        evaluate_all([lo, hi])
    for attempt in range(max_widen + 1):
        if not evaluate(lo):
            break
        if attempt == max_widen:
            raise SweepError(f"every lower end passes, down to {lo!r} (widened {max_widen} "
                             "times): no bracket", EXIT_SEARCH_FAILED)
        new_lo = widened_down(lo, hi)
        say(f"lower end {lo!r} passes: widening the bracket to [{new_lo!r}, {lo!r}]")
        lo, hi = new_lo, lo
    for attempt in range(max_widen + 1):
        if evaluate(hi):
            break
        if attempt == max_widen:
            raise SweepError(f"no upper end passes, up to {hi!r} (widened {max_widen} times): "
                             "no bracket", EXIT_SEARCH_FAILED)
        new_hi = widened_up(lo, hi)
        say(f"upper end {hi!r} does not pass: widening the bracket to [{hi!r}, {new_hi!r}]")
        lo, hi = hi, new_hi
    while not converged(lo, hi, tol, rtol):
        points = [v for v in round_points(lo, hi, tol, rtol, parallel) if lo < v < hi]
        if not points:
            break                    # the bracket is as narrow as floating point allows
        evaluate_all(points)
        passing = [v for v in points if known[v]]
        hi = min(passing) if passing else hi
        lo = max([lo] + [v for v in points if not known[v] and v < hi])
    return {"critical": hi, "midpoint": 0.5 * (lo + hi), "bracket": [lo, hi], "tol": tol,
            "rtol": None if tol is not None else rtol, "runs": runs, "widened": widened,
            "n_runs": len(runs), "rounds": rounds[0]}


def value_text(value):
    """Shortest text that reads back as the same float (for --set and folder names)."""
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


RUN_RECORD = "run.json"         # per search run folder: value, fingerprint, status, wall time
RUN_STARTED = "started"         # run.json status while pakfsi runs (left so if stopped)


def file_sha256(path):
    """SHA-256 (hex) of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def was_interrupted(status):
    """True for a run stopped from outside (a timeout or a signal: exit code < 0) rather than
    one that ended by itself: such a run can continue from its checkpoint."""
    return status in (RUN_STARTED, "timeout") or status.startswith("failed:-")


class PakfsiRunner:
    """run_case for find_critical: one pakfsi run per value in OUT/run_<k>_<value>.

    Calling it with a value runs 'pakfsi DECK --out OUT/run_<k>_<value> --quiet --set
    PARAM=value --set ...' and returns {"passed", "folder", "wall_s", "reused"}; a non-zero exit
    or a summary.json without a boolean `outcome_key` raises UndecidedRun naming the folder.

    Each run folder keeps a run.json: the value, the settings, the SHA-256 of the deck and of
    the solver program (the fingerprint) and the run's status. A value that an earlier runner
    in OUT ran with the same fingerprint is not run again (a search repeated after it failed or
    was stopped): a finished run gives its outcome again (a crash included: the same program
    on the same input crashes the same way), a run stopped from outside (timeout, signal, the
    search killed while it ran) continues from its checkpoint (pakfsi --restart). Another deck,
    program or setting never matches. Do not repeat a search while an earlier call of it still
    runs: its running folders would be continued twice."""

    def __init__(self, deck, out_dir, param, settings=None, pakfsi=DEFAULT_PAKFSI, np_ranks=1,
                 outcome_key="passed", timeout=None, blas_threads=None):
        if not NAME_RE.match(param):
            raise SweepError(f"--param {param!r} is not a parameter name")
        self.deck = os.path.abspath(deck)
        self.out_dir = os.path.abspath(out_dir)
        self.param = param
        self.settings = dict(settings or {})
        self.pakfsi = pakfsi
        self.np_ranks = np_ranks
        self.outcome_key = outcome_key
        self.timeout = timeout
        # BLAS threads per run: all cores for one search; pass 1 when searches run in parallel.
        self.blas_threads = blas_threads or max(1, (os.cpu_count() or 1) // max(1, np_ranks))
        self.count = 0
        self.lock = threading.Lock()   # one run folder per call when called from threads

    def __getstate__(self):
        """Picklable (a process pool): the lock is not sent, each copy makes its own."""
        state = dict(self.__dict__)
        del state["lock"]
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        self.lock = threading.Lock()

    def fingerprint(self, settings):
        """What must agree for an earlier run to stand for a new one."""
        return {"settings": settings, "deck_sha256": file_sha256(self.deck),
                "pakfsi_sha256": file_sha256(self.pakfsi)}

    def earlier_run(self, fingerprint):
        """(folder, record) of the run in OUT with this fingerprint, or (None, None)."""
        try:
            names = sorted(os.listdir(self.out_dir))
        except OSError:
            return None, None
        for name in names:
            folder = os.path.join(self.out_dir, name)
            record = read_json(os.path.join(folder, RUN_RECORD))
            if record is not None and all(record.get(k) == v for k, v in fingerprint.items()):
                return folder, record
        return None, None

    def new_folder(self, text):
        """OUT/run_<k>_<value> with k one more than any run number in OUT (and than the calls
        so far), so that no earlier folder is overwritten."""
        numbers = [self.count]
        if os.path.isdir(self.out_dir):
            for name in os.listdir(self.out_dir):
                match = re.match(r"run_(\d+)_", name)
                if match:
                    numbers.append(int(match.group(1)) + 1)
        return os.path.join(self.out_dir,
                            f"run_{max(numbers)}_{UNSAFE_FOLDER_CHARS.sub('_', text)}")

    def __call__(self, value):
        text = value_text(value)
        settings = dict(self.settings)
        settings[self.param] = text
        fingerprint = self.fingerprint(settings)
        with self.lock:
            self.count += 1
            folder, record = self.earlier_run(fingerprint)
            if record is not None and not was_interrupted(record.get("status", RUN_STARTED)):
                return self.result(folder, record, reused=True)
            restart = record is not None and os.path.exists(os.path.join(folder,
                                                                         "checkpoint.bin"))
            if not restart:
                folder = folder or self.new_folder(text)
                record = dict(fingerprint, value=text, wall_s=0.0)
            record["status"] = RUN_STARTED
            os.makedirs(folder, exist_ok=True)
            write_json(os.path.join(folder, RUN_RECORD), record)
        if not restart:
            remove_if_present(os.path.join(folder, "summary.json"))
        cmd = pakfsi_command(self.pakfsi, self.deck, folder, settings, self.np_ranks)
        stderr_path = os.path.join(folder, "stderr.txt")
        status, code, wall = run_command(cmd + (["--restart"] if restart else []), stderr_path,
                                         self.timeout, child_environment(self.blas_threads),
                                         append=restart)
        tail = [] if status == "ok" else keep_stderr_tail(stderr_path).strip().splitlines()
        record.update(status=status, exit_code=code, wall_s=record.get("wall_s", 0.0) + wall,
                      restarted=record.get("restarted", 0) + int(restart),
                      last_stderr=tail[-1] if tail else "")
        write_json(os.path.join(folder, RUN_RECORD), record)
        return self.result(folder, record, reused=False)

    def result(self, folder, record, reused):
        """The run_case result of a finished run (its run.json record); UndecidedRun unless it
        exited 0 with a boolean outcome."""
        text = record["value"]
        if record["status"] != "ok":
            last = record.get("last_stderr") or "(no stderr)"
            note = " (an earlier run, reused)" if reused else ""
            if was_interrupted(record["status"]):
                note = " (stopped from outside: the same search again continues it)"
            raise UndecidedRun(f"run {folder} ({self.param}={text}): {record['status']}{note}; "
                               f"its last stderr line: {last}")
        summary = read_summary(folder)
        outcome = lookup_key(summary, self.outcome_key) if summary else None
        if not isinstance(outcome, bool):
            raise UndecidedRun(f"run {folder} ({self.param}={text}): summary.json has no boolean "
                               f"'{self.outcome_key}' (undecided run): not guessing")
        return {"passed": outcome, "folder": folder, "wall_s": record["wall_s"], "reused": reused}

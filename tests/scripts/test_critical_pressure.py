#!/usr/bin/python3
# pakfsi-test: timeout=60
"""scripts/critical_pressure and pakfsi_sweep.find_critical against a fake solver (docs/sweeps.md).

The fake (tests/scripts/fake_pakfsi.py) writes summary.json with passed = P >= 3.7 (the
reference critical value), complete: true. Checks:
1. --lo 1 --hi 10 (default rtol 0.05): exit 0, 3.7 in the final bracket (lo, hi], hi - lo <=
   0.05 hi, critical (= hi) - 3.7 <= 0.05 critical; critical.json holds the bracket, the
   tolerance, every run (value, outcome, folder, wall time) and the total wall time; every run
   folder is DIR/run_<k>_<value>; a one-line result on stdout;
2. --tol 0.01 (absolute): critical - 3.7 in [0, 0.01];
3. widening: --lo 5 (passes) is widened to 2.5 and --hi 2 (fails) to 4, each said on stderr,
   and the result is still within tolerance of 3.7; --lo 100 --hi 200 cannot be bracketed
   (100 -> 50 -> 25 -> 12.5 all pass): exit 3 and '*ERROR in critical_pressure: ... no bracket';
4. an undecided fake run (no 'passed' in summary.json) and a crashed one (exit 3): exit 3 with
   one *ERROR line naming the run folder;
5. --max-runs 4 with --tol 1e-6: exit 3 ('raise --max-runs');
6. find_critical from Python on f(x) = x >= 3.7 (no subprocess): number of runs = 2 +
   ceil(log2((hi - lo) / tol)), result within tol; 4 searches with thresholds 1.5, 2.5, 3.5,
   4.5 in parallel (a process pool, each through the fake solver in its own folder) each find
   their own threshold within rtol;
7. a repeated search reuses its runs (run.json: settings and the SHA-256 of deck and solver):
   a search whose run at P = 5.5 is stopped from outside (the fake kills itself after writing
   a checkpoint) fails; the same command again reuses the finished runs (their calls.txt keeps
   one line), continues the stopped one with --restart in its folder, runs the rest and finds
   3.7 within rtol; a third call runs nothing and gives the same result; a crashed run is
   reused as crashed (no second call, the same error); another setting reuses nothing and
   overwrites no earlier folder.
8. parallel runs (find_critical parallel=2): on f(x) = x >= 3.7 in [1, 10], tol 1e-3, the
   result is within tol, two calls run at the same time (a counter of calls in progress), and
   it takes at most 1 + ceil(log3(9 / 1e-3)) = 10 rounds (against 16 sequential runs);
   critical_pressure --jobs 2 through the fake solver finds 3.7 within rtol, with one folder
   per run (no two runs in one folder) and rounds < runs in critical.json.
Run time: about 6 s.
"""

import concurrent.futures
import json
import math
import os
import subprocess
import sys
import threading
import time

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_checks import ScriptChecks  # noqa: E402

ROOT = os.environ["PAKFSI_ROOT"]
TMP = os.environ["PAKFSI_TMP"]
SCRIPT = os.path.join(ROOT, "scripts", "critical_pressure")
FAKE = os.path.join(ROOT, "tests", "scripts", "fake_pakfsi.py")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import pakfsi_sweep as ps  # noqa: E402

CRITICAL = 3.7          # the fake solver's threshold
DEFAULT_RTOL = 0.05
EXIT_SEARCH_FAILED = 3

CHECKS = ScriptChecks()
check = CHECKS.check


def fake_deck():
    """A deck file for the fake solver (it only checks that the file exists)."""
    path = os.path.join(TMP, "fake.dat")
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("*HEADING\nfake\n")
    return path


def search(out, *args):
    """Run critical_pressure with the fake solver; return (exit code, stdout, stderr, json)."""
    cmd = [SCRIPT, fake_deck(), "--param", "P", "--out", os.path.join(TMP, out),
           "--pakfsi", FAKE] + list(args)
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=50)
    record = None
    path = os.path.join(TMP, out, "critical.json")
    if proc.returncode == 0 and os.path.exists(path):
        with open(path, encoding="utf-8") as handle:
            record = json.load(handle)
    return proc.returncode, proc.stdout, proc.stderr, record


def test_default_search():
    """1. default relative tolerance."""
    print(f"check 1: --lo 1 --hi 10, rtol {DEFAULT_RTOL}: critical within rtol of {CRITICAL}")
    rc, out, err, rec = search("default", "--lo", "1", "--hi", "10")
    print(f"  measured: exit {rc}; {out.strip()}")
    check(rc == 0 and rec is not None, "exit 0 and critical.json written", err)
    if rec is None:
        return
    lo, hi = rec["bracket"]
    check(lo < CRITICAL <= hi and hi - lo <= DEFAULT_RTOL * hi, "3.7 in a bracket within rtol",
          f"({lo}, {hi}]")
    check(0 <= rec["critical"] - CRITICAL <= DEFAULT_RTOL * rec["critical"],
          "critical within tolerance", f"{rec['critical']}")
    runs = rec["runs"]
    check(all(r["passed"] == (r["value"] >= CRITICAL) for r in runs) and
          all(os.path.basename(r["folder"]) == f"run_{k + 1}_{ps.value_text(r['value'])}"
              for k, r in enumerate(runs)) and all(r["wall_s"] >= 0 for r in runs),
          "every run recorded with value, outcome, folder run_<k>_<value>, wall time")
    check(rec["rtol"] == DEFAULT_RTOL and rec["tol"] is None and rec["total_wall_s"] > 0,
          "tolerance and total wall time recorded")
    check(len(out.strip().splitlines()) == 1 and out.startswith("critical P = "),
          "one-line result")


def test_absolute_and_widening():
    """2-3. absolute tolerance, widening, no bracket."""
    print("check 2: --tol 0.01: critical - 3.7 in [0, 0.01]")
    rc, out, err, rec = search("absolute", "--lo", "1", "--hi", "10", "--tol", "0.01")
    print(f"  measured: exit {rc}; {out.strip()}")
    check(rc == 0 and rec and 0 <= rec["critical"] - CRITICAL <= 0.01, "absolute tolerance")
    print("check 3: widening of a lower end that passes (5 -> 2.5) and an upper end that fails "
          "(2 -> 4)")
    for name, lo, hi, said in (("widen_lo", "5", "10", "lower end 5.0 passes"),
                               ("widen_hi", "1", "2", "upper end 2.0 does not pass")):
        rc, out, err, rec = search(name, "--lo", lo, "--hi", hi)
        print(f"  measured: exit {rc}; stderr: {err.strip()}; {out.strip()}")
        check(rc == 0 and said in err and rec and rec["widened"] and
              0 <= rec["critical"] - CRITICAL <= DEFAULT_RTOL * rec["critical"],
              f"bracket [{lo}, {hi}] widened and the result within tolerance")
    rc, out, err, rec = search("no_bracket", "--lo", "100", "--hi", "200")
    print(f"  measured: exit {rc}; stderr: {err.strip()}")
    errors = [e for e in err.splitlines() if e.startswith("*ERROR in critical_pressure: ")]
    check(rc == EXIT_SEARCH_FAILED and len(errors) == 1 and "no bracket" in errors[0] and
          err.count("widening") == 3, "no bracket after 3 widenings: exit 3")


def test_undecided_and_crash():
    """4-5. undecided and crashed runs, run budget."""
    for name, extra, expected in (("undecided", "UNDECIDED=1", "no boolean 'passed'"),
                                  ("crashed", "CRASH=1", "failed:3")):
        print(f"check 4: {name} run -> exit 3, one *ERROR line naming the run folder")
        rc, out, err, rec = search(name, "--lo", "1", "--hi", "10", "--set", extra)
        folder = os.path.join(TMP, name, "run_1_1")
        errors = [e for e in err.splitlines() if e.startswith("*ERROR in critical_pressure: ")]
        print(f"  measured: exit {rc}; {err.strip()}")
        check(rc == EXIT_SEARCH_FAILED and len(errors) == 1 and folder in errors[0] and
              expected in errors[0] and rec is None, f"{name} run reported")
    print("check 5: --max-runs 4 --tol 1e-6 -> exit 3")
    rc, out, err, rec = search("budget", "--lo", "1", "--hi", "10", "--tol", "1e-6",
                               "--max-runs", "4")
    print(f"  measured: exit {rc}; {err.strip()}")
    check(rc == EXIT_SEARCH_FAILED and "raise --max-runs" in err, "run budget enforced")


def threshold_search(threshold):
    """One search through the fake solver with its own threshold and folder (process pool)."""
    runner = ps.PakfsiRunner(fake_deck(), os.path.join(TMP, f"parallel_{threshold}"), "P",
                             settings={"THRESHOLD": str(threshold)}, pakfsi=FAKE,
                             blas_threads=1)
    return threshold, ps.find_critical(runner, 1.0, 8.0, rtol=DEFAULT_RTOL)


def test_python_api():
    """6. find_critical from Python, serial and in parallel."""
    lo, hi, tol = 1.0, 10.0, 1.0e-3
    calls = []

    def passes(x):
        calls.append(x)
        return x >= CRITICAL

    result = ps.find_critical(passes, lo, hi, tol=tol)
    expected_runs = 2 + math.ceil(math.log2((hi - lo) / tol))
    print(f"check 6: find_critical(x >= 3.7, 1, 10, tol 1e-3): measured critical "
          f"{result['critical']!r} in {len(calls)} runs (reference {expected_runs} runs)")
    check(len(calls) == expected_runs and 0 <= result["critical"] - CRITICAL <= tol,
          "bisection count and tolerance")
    thresholds = [1.5, 2.5, 3.5, 4.5]
    with concurrent.futures.ProcessPoolExecutor(max_workers=len(thresholds)) as pool:
        results = list(pool.map(threshold_search, thresholds))
    for threshold, res in results:
        print(f"  measured: threshold {threshold}: critical {res['critical']:.5f}, bracket "
              f"{res['bracket']}, {res['n_runs']} runs")
        check(0 <= res["critical"] - threshold <= DEFAULT_RTOL * res["critical"],
              f"parallel search for {threshold}")


def test_parallel():
    """8. two runs at a time."""
    lo, hi, tol = 1.0, 10.0, 1.0e-3
    lock = threading.Lock()
    state = {"now": 0, "most": 0}

    def passes(x):
        with lock:
            state["now"] += 1
            state["most"] = max(state["most"], state["now"])
        time.sleep(0.02)
        with lock:
            state["now"] -= 1
        return x >= CRITICAL

    result = ps.find_critical(passes, lo, hi, tol=tol, parallel=2)
    bound = 1 + math.ceil(math.log((hi - lo) / tol) / math.log(3.0))
    print(f"check 8: find_critical(x >= 3.7, 1, 10, tol 1e-3, parallel 2): measured critical "
          f"{result['critical']!r}, {result['n_runs']} runs in {result['rounds']} rounds "
          f"(bound {bound}), at most {state['most']} calls at a time")
    check(0 <= result["critical"] - CRITICAL <= tol and result["rounds"] <= bound and
          state["most"] == 2, "parallel rounds, concurrency and tolerance")
    rc, out, err, rec = search("parallel_cli", "--lo", "1", "--hi", "10", "--jobs", "2")
    folders = run_folders("parallel_cli")
    print(f"  measured: --jobs 2: exit {rc}; {out.strip()}; {len(folders)} folders")
    check(rc == 0 and rec is not None and
          0 <= rec["critical"] - CRITICAL <= DEFAULT_RTOL * rec["critical"] and
          len(folders) == rec["n_runs"] and all(len(c) == 1 for c in folders.values()) and
          rec["rounds"] < rec["n_runs"] and rec["jobs"] == 2,
          "critical_pressure --jobs 2: one folder per run, fewer rounds than runs")


def calls_in(folder):
    """Lines of the fake's call log in a run folder ([] if none)."""
    try:
        with open(os.path.join(folder, "calls.txt"), encoding="utf-8") as handle:
            return handle.read().splitlines()
    except OSError:
        return []


def run_folders(out):
    """The run_<k>_<value> folders of a search folder, with their call logs."""
    base = os.path.join(TMP, out)
    return {name: calls_in(os.path.join(base, name)) for name in os.listdir(base)
            if name.startswith("run_")}


def test_resume():
    """7. a repeated search reuses finished runs and continues a stopped one."""
    print("check 7: a search stopped at P = 5.5, repeated: finished runs reused, the stopped "
          "one continued from its checkpoint")
    args = ("--lo", "1", "--hi", "10", "--set", "INTERRUPT=5.5")
    rc, out, err, rec = search("resume", *args)
    print(f"  measured: first call exit {rc}; {err.strip()}")
    check(rc == EXIT_SEARCH_FAILED and "failed:-15" in err, "the stopped run fails the search")
    first = run_folders("resume")
    rc, out, err, rec = search("resume", *args)
    second = run_folders("resume")
    print(f"  measured: second call exit {rc}; {out.strip()}; folders {sorted(second)}")
    check(rc == 0 and rec is not None and
          0 <= rec["critical"] - CRITICAL <= DEFAULT_RTOL * rec["critical"],
          "the repeated search finishes within rtol")
    if rec is None:
        return
    stopped = [n for n in first if n.endswith("_5.5")]
    check(len(stopped) == 1 and second[stopped[0]] == ["P=5.5 restart=0", "P=5.5 restart=1"],
          "the stopped run continued with --restart in its own folder",
          str(second.get(stopped[0] if stopped else "", [])))
    check(all(second[n] == first[n] for n in first if not n.endswith("_5.5")),
          "the finished runs were not run again")
    reused = {r["value"]: r["reused"] for r in rec["runs"]}
    check(reused.get(1.0) is True and reused.get(10.0) is True and reused.get(5.5) is False,
          "critical.json marks the reused runs", str(reused))
    rc, out, err, rec3 = search("resume", *args)
    check(rc == 0 and rec3 and rec3["critical"] == rec["critical"] and
          run_folders("resume") == second and all(r["reused"] for r in rec3["runs"]),
          "a third call runs nothing and gives the same result")
    rc, out, err, rec4 = search("resume", "--lo", "1", "--hi", "10", "--set", "INTERRUPT=0")
    fourth = run_folders("resume")
    check(rc == 0 and all(fourth[n] == second[n] for n in second) and
          len(fourth) == len(second) + rec4["n_runs"],
          "another setting reuses nothing and overwrites no folder",
          f"{len(second)} + {rec4['n_runs'] if rec4 else None} -> {len(fourth)} folders")
    errors = []
    for _ in range(2):
        rc, out, err, _ = search("resume_crash", "--lo", "1", "--hi", "10", "--set", "CRASH=1")
        errors.append(err.strip())
    print(f"  measured: crashed twice: {errors[1]}")
    check(run_folders("resume_crash") == {"run_1_1": ["P=1 restart=0"]} and
          "earlier run, reused" in errors[1] and "crash on purpose" in errors[1],
          "a crashed run is reused as crashed")


def main():
    """Run every check; exit 0 if all pass."""
    test_default_search()
    test_absolute_and_widening()
    test_undecided_and_crash()
    test_python_api()
    test_resume()
    test_parallel()
    return CHECKS.verdict()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
# pakfsi-test: timeout=60
"""scripts/figure16 --scale-from: scaled_records completes the E x D grid from the searches at
E_REF by P_crit(E, D) = P_crit(E_REF, D) E / E_REF, and never replaces a computed search.

Reference: the rule itself (exact arithmetic, relative 1e-15). Records: E = 100 Pa computed at
D = 8 and 10 um, E = 1000 Pa computed at D = 8 um, E = 100 at D = 12 failed.
Checks: E = 10 gets D = 8 and 10 (P and bracket x 0.1), E = 1000 only D = 10 (x 10; its D = 8
stays the computed one), nothing for the failed D = 12; scaled records are marked and have no
runs; the report (CSV) of the merged records lists 6 rows with the status 'scaled from E = 100 Pa';
the failed search gets the bounds of its finished runs (2 arrested, 4 passed; one crashed);
a failed search with held runs only (3 and 5 arrested at D = 14) gets the lower bound (5, None),
one with a passed run only (7 at D = 16) the upper bound (None, 7), one without run folders
(D = 28) the bounds its critical.json records (64, None).
Run time: about 2 s.
"""
import csv
import json
import importlib.machinery
import importlib.util
import os
import sys

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("PAKFSI_ROOT", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.join(ROOT, "tests", "verification"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import pakfsi_run as run  # noqa: E402


def load_figure16():
    """scripts/figure16 as a module (it has no .py suffix)."""
    path = os.path.join(ROOT, "scripts", "figure16")
    loader = importlib.machinery.SourceFileLoader("figure16", path)
    spec = importlib.util.spec_from_loader("figure16", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def close(a, b):
    """Equal to round-off."""
    return abs(a - b) <= 1e-15 * max(abs(a), abs(b))


def main():
    checks = run.Checks()
    f16 = load_figure16()
    computed = [
        {"E": 100.0, "D": 8.0, "critical": 0.3333, "bracket": [0.2857, 0.3333], "n_runs": 6,
         "wall_s": 50.0, "status": "ok"},
        {"E": 100.0, "D": 10.0, "critical": 1.2857, "bracket": [1.1429, 1.2857], "n_runs": 6,
         "wall_s": 80.0, "status": "ok"},
        {"E": 1000.0, "D": 8.0, "critical": 3.3, "bracket": [2.9, 3.3], "n_runs": 6,
         "wall_s": 60.0, "status": "ok"},
        {"E": 100.0, "D": 12.0, "critical": None, "status": "failed: crashed"},
    ]
    scaled = f16.scaled_records(computed, [10.0, 100.0, 1000.0], 100.0)
    got = {(r["E"], r["D"]): r for r in scaled}
    checks.check("scaled pairs: (10, 8), (10, 10), (1000, 10) only",
                 sorted(got) == [(10.0, 8.0), (10.0, 10.0), (1000.0, 10.0)], str(sorted(got)))
    ok = all(close(got[(e, d)]["critical"], ref * e / 100.0) and
             all(close(b, rb * e / 100.0) for b, rb in zip(got[(e, d)]["bracket"], br))
             for (e, d), ref, br in (((10.0, 8.0), 0.3333, [0.2857, 0.3333]),
                                     ((10.0, 10.0), 1.2857, [1.1429, 1.2857]),
                                     ((1000.0, 10.0), 1.2857, [1.1429, 1.2857]))
             if (e, d) in got)
    checks.check("values and brackets scaled by E / 100", ok and len(got) == 3,
                 str({k: v["critical"] for k, v in got.items()}))
    checks.check("scaled records are marked and have no runs",
                 all(r.get("scaled") and r["n_runs"] == 0 for r in scaled), str(scaled))
    os.makedirs("out", exist_ok=True)
    for k, (value, passed, complete) in enumerate(((2.0, False, True), (4.0, True, True),
                                                  (3.0, None, False))):
        run_dir = os.path.join("out", "E100_D12", f"run_{k + 1}_{value:g}")
        os.makedirs(run_dir)
        if complete:
            with open(os.path.join(run_dir, "summary.json"), "w", encoding="utf-8") as handle:
                json.dump({"complete": True, "passed": passed,
                           "parameters": {"P_CMH2O": value}}, handle)
    for k, value in enumerate((3.0, 5.0)):
        run_dir = os.path.join("out", "E100_D14", f"run_{k + 1}_{value:g}")
        os.makedirs(run_dir)
        with open(os.path.join(run_dir, "summary.json"), "w", encoding="utf-8") as handle:
            json.dump({"complete": True, "passed": False, "parameters": {"P_CMH2O": value}},
                      handle)
    run_dir = os.path.join("out", "E100_D16", "run_1_7")
    os.makedirs(run_dir)
    with open(os.path.join(run_dir, "summary.json"), "w", encoding="utf-8") as handle:
        json.dump({"complete": True, "passed": True, "parameters": {"P_CMH2O": 7.0}}, handle)
    held_only = {"E": 100.0, "D": 14.0, "critical": None, "status": "failed: crashed",
                 "n_runs": 2}
    passed_only = {"E": 100.0, "D": 16.0, "critical": None, "status": "failed: stopped",
                   "n_runs": 1}
    recorded = {"E": 100.0, "D": 28.0, "critical": None, "status": "failed: runs elsewhere",
                "n_runs": 2, "recorded_bounds": [64.0, None]}
    f16.write_outputs(computed + scaled + [held_only, passed_only, recorded], "out",
                      os.path.join("out", "f16.png"))
    checks.check("held runs only: lower bound (5, None)",
                 held_only.get("run_bounds") == (5.0, None), str(held_only.get("run_bounds")))
    checks.check("passed runs only: upper bound (None, 7)",
                 passed_only.get("run_bounds") == (None, 7.0), str(passed_only.get("run_bounds")))
    checks.check("no run folders: the recorded bounds (64, None)",
                 recorded.get("run_bounds") == (64.0, None), str(recorded.get("run_bounds")))
    failed = [r for r in computed if r["D"] == 12.0][0]
    checks.check("failed search: bounds (2, 4] from its finished runs (the crashed one ignored)",
                 failed.get("run_bounds") == (2.0, 4.0), str(failed.get("run_bounds")))
    with open(os.path.join("out", "figure16.csv"), encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    n_scaled = sum(1 for r in rows if r["status"] == "scaled from E = 100 Pa")
    checks.check("the CSV has the 7 records and 3 scaled rows", len(rows) == 10 and n_scaled == 3,
                 f"{len(rows)} rows, {n_scaled} scaled")
    checks.check("the PNG is written", os.path.getsize(os.path.join("out", "f16.png")) > 1000,
                 "")
    return checks.finish()


if __name__ == "__main__":
    run.main_guard(main)

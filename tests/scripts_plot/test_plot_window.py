#!/usr/bin/python3
# pakfsi-test: timeout=60
"""scripts/plot_window on made-up run folders (summary.json written by the test, no solver):
a 2 x 2 grid of G and S with the four outcomes, one crashed case (stderr.txt, no summary) and a
folder of runs next to a lone run.

Checks (reference: the outcomes written into the summaries; exact):
  - the Markdown table has one row per case (5) and each case's outcome label: G = 5, S = 1
    'both held'; G = 6, S = 1 'separates'; G = 7, S = 1 'both pass'; G = 6, S = 2 'only the
    stiff cell passes'; G = 7, S = 2 'failed' with the *ERROR line of its stderr.txt;
  - passage / arrest times appear in ms (68.7 ms from 0.0687 s);
  - the PNG exists and opens with PIL;
  - a parameter that no summary has is an error naming it (exit != 0).
Run time: about 2 s.
"""
import json
import os
import subprocess
import sys

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("PAKFSI_ROOT", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.join(ROOT, "tests", "verification"))
import pakfsi_run as run  # noqa: E402

SCRIPT = os.path.join(ROOT, "scripts", "plot_window")
CASES = [  # G, S, passed soft, passed stiff
    (5, 1, False, False), (6, 1, True, False), (7, 1, True, True), (6, 2, False, True)]


def write_case(folder, g, s, soft, stiff):
    """A run folder with a complete summary of the given outcome."""
    os.makedirs(folder)
    solids = {}
    for name, passed, t in (("cell_1", soft, 0.0687), ("cell_2", stiff, 0.12)):
        solids[name] = {"passed": passed, "arrested": not passed,
                        ("passage_time" if passed else "arrest_time"): t}
    summary = {"complete": True, "parameters": {"G": g, "S": s, "E1": 200}, "time": 0.15,
               "steps": 300, "solids": solids, "timing": {"total_s": 900.0}}
    with open(os.path.join(folder, "summary.json"), "w", encoding="utf-8") as handle:
        json.dump(summary, handle)


def main():
    checks = run.Checks()
    for g, s, soft, stiff in CASES[:3]:
        write_case(os.path.join("sweep", f"G={g}__S={s}"), g, s, soft, stiff)
    write_case("lone", *CASES[3])
    crashed = os.path.join("sweep", "G=7__S=2")
    os.makedirs(crashed)
    with open(os.path.join(crashed, "case.json"), "w", encoding="utf-8") as handle:
        json.dump({"status": "failed:3", "settings": {"G": "7", "S": "2"}}, handle)
    with open(os.path.join(crashed, "stderr.txt"), "w", encoding="utf-8") as handle:
        handle.write("step 1\n*ERROR in match_interface: step 9: element 4 inverted\n")
    proc = subprocess.run([sys.executable, SCRIPT, "sweep", "lone", "--x", "G", "--y", "S",
                           "--png", "window.png"], capture_output=True, text=True, timeout=50)
    checks.check("plot_window exits 0", proc.returncode == 0, proc.stderr[-300:])
    rows = [line for line in proc.stdout.splitlines() if line.startswith("| ")][1:]
    checks.check("one table row per case (5)", len(rows) == 5, "\n".join(rows))
    expected = {("5", "1"): "both held", ("6", "1"): "separates", ("7", "1"): "both pass",
                ("6", "2"): "only the stiff cell passes",
                ("7", "2"): "failed: *ERROR in match_interface"}
    for (g, s), label in expected.items():
        row = [r for r in rows if r.startswith(f"| {g} | {s} |")]
        checks.check(f"G = {g}, S = {s}: '{label}'", len(row) == 1 and label in row[0],
                     row[0] if row else "no row")
    checks.check("times in ms", any("passed at 68.7 ms" in r for r in rows), "\n".join(rows))
    try:
        from PIL import Image
        with Image.open("window.png") as image:
            size = image.size
        checks.check("PNG written and readable", size[0] > 100 and size[1] > 100, str(size))
    except OSError as err:
        checks.check("PNG written and readable", False, str(err))
    bad = subprocess.run([sys.executable, SCRIPT, "sweep", "--x", "GAP", "--y", "S"],
                         capture_output=True, text=True, timeout=50)
    checks.check("an unknown parameter is an error naming it", bad.returncode != 0 and
                 "no parameter GAP" in bad.stderr, bad.stderr[-300:])
    return checks.finish()


if __name__ == "__main__":
    run.main_guard(main)

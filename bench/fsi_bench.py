#!/usr/bin/python3
"""FSI remeshing benchmark: one soft disk carried by Poiseuille flow, 3 mesh levels, MUMPS 1 / 2 ranks.

usage: fsi_bench.py [--steps N] [--levels L1,L2,L3] [--outdir DIR] [--scratch DIR]

Case: inputs/examples/fsi_poiseuille_disk.dat (Stokes channel H = 1, disk R = 0.1, E = 1000,
remeshed every step), with *MESH SIZE and the disk's CONTOUR set per level (about 5 k, 20 k and
80 k unknowns) and N steps of DT = 0.05 (default 10). Each level runs with MUMPS on 1 and on 2
MPI ranks (--np 2), OPENBLAS_NUM_THREADS=1 (ranks x threads <= the 2 cores), one run at a time.
Per step it records the time of each phase from summary.json's timing block (pslg, meshgen,
tri2quad, numbering, transfer, assembly, csr, analysis, factorization, solve, output) and its
share of total_s, the Newton iterations, peak memory and the load average before and after the
run; it compares the per-step time with the anchor (FreeFEM remesh + unsteady Stokes P2/P1 loop,
reference BLAS: 0.26 s/step at ~9 k unknowns, 1.67 s at ~33 k; power-law interpolation
t = 0.26 (n/9000)^alpha, alpha = ln(1.67/0.26)/ln(33/9)).
Further studies (--studies, default all of phases,remesh,transfer,scaling,cellremesh):
remesh    remesh every step against on demand (*REMESH, STRATEGY=ON_DEMAND, MOVE_FRACTION in
          REMESH_FRACTIONS) on the base deck, 12 steps of DT: time per step and per phase,
          remeshes, and the accuracy: max |x_c - x_ref| / R and max |vx - vx_ref| / U_c of the
          disk's history against a fine-dt (DT/4) every-step reference and against every-step
          at the same DT; table fsi_remesh.csv and chart fsi_remesh.png.
transfer  transfer error per remesh and its accumulation (build/<profile>/tests/transfer_bench
          chain): the smooth field sin(3x) cos(2y) + xy/2 carried through TRANSFER_REMESHES
          meshes of the channel [0,5]x[0,1] whose hole (R = 0.1) moves by a tenth of its radius
          per remesh, at 3 mesh sizes (observed order), and the actual velocity field of the
          every-step run carried to the next step's mesh and back (transfer_bench roundtrip);
          fsi_transfer.csv.
scaling   transfer time against nodes (~30 k to ~1.9 M), fitted exponent; fsi_scaling.csv.
cellremesh  speed against accuracy of the cell's *SOLID REZONE_MODE=REMESH on the capillary scene
          inputs/ctc_capillary.dat (D = 10 um, 10 cmH2O): fixed cell meshes N_CONTOUR = 64, 128,
          256 against REMESH at N_CONTOUR = 64 (REZONE 1.5, 2) and 128 (REZONE 2); remeshes,
          wall/CPU time and phases, passage time, max deformation and volume error against the
          fixed 256 run (bench/fsi_cell_remesh_study.py); fsi_cell_remesh.csv.
Writes DIR/fsi.csv (+ the study CSVs, chart) and DIR/fsi.md from every CSV present (DIR default:
bench/). Exit 0 when the benchmark ran (a failed run is recorded in its row with its exit code),
2 on a bad command line, 1 when pakfsi or the base deck is missing.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fsi_ale_study as ale_study  # noqa: E402
import fsi_cell_remesh_study as cell_study  # noqa: E402
from bench_run import EXIT_INTERNAL, EXIT_BAD_INPUT, BENCH_DIR, ROOT_DIR, PAKFSI  # noqa: E402
BASE_DECK = os.path.join(ROOT_DIR, "inputs", "examples", "fsi_poiseuille_disk.dat")
MESH_CARD = "*MESH, SIZE=0.1,"
CONTOUR_PARAM = "CONTOUR=48"
TIME_CARD = "*TRANSIENT, DT=0.05, END=0.6, OUTPUT_EVERY=12"
DT = 0.05
# level name -> (*MESH SIZE [m], disk CONTOUR nodes, target unknowns)
LEVELS = {"L1": (0.3, 16, 5000), "L2": (0.12, 32, 20000), "L3": (0.055, 64, 80000)}
RANKS = (1, 2)
PHASES = ("pslg", "meshgen", "tri2quad", "numbering", "transfer", "assembly", "csr", "analysis",
          "factorization", "solve", "output")
ANCHOR = ((9000, 0.26), (33000, 1.67))    # FreeFEM: (unknowns, s per step)
RUN_TIMEOUT_S = 1800.0
STUDIES = ("phases", "remesh", "transfer", "scaling", "cellremesh")
STUDY_FUNCTIONS = (("remesh", ale_study.remesh_study), ("transfer", ale_study.transfer_study),
                   ("scaling", ale_study.scaling_study),
                   ("cellremesh", cell_study.cellremesh_study))


def fail(message, code):
    """Print one error line and exit with code."""
    print("*ERROR in fsi_bench: %s" % message, file=sys.stderr)
    sys.exit(code)


def parse_args(argv):
    """Command line -> namespace (exit 2 on a bad one)."""
    parser = argparse.ArgumentParser(description="pakfsi FSI remeshing benchmark")
    parser.add_argument("--steps", type=int, default=10, help="time steps per run (10)")
    parser.add_argument("--levels", default="L1,L2,L3", help="comma-separated levels (L1,L2,L3)")
    parser.add_argument("--outdir", default=BENCH_DIR, help="folder of fsi.csv and fsi.md")
    parser.add_argument("--scratch", default=None, help="folder for decks and run outputs")
    parser.add_argument("--studies", default=",".join(STUDIES),
                        help="comma-separated studies (%s)" % ",".join(STUDIES))
    try:
        args = parser.parse_args(argv)
    except SystemExit as err:
        sys.exit(EXIT_BAD_INPUT if err.code else 0)
    args.levels = [name.strip() for name in args.levels.split(",") if name.strip()]
    args.studies = [name.strip() for name in args.studies.split(",") if name.strip()]
    if any(name not in STUDIES for name in args.studies):
        fail("bad --studies %s (studies: %s)" % (args.studies, ", ".join(STUDIES)), EXIT_BAD_INPUT)
    bad = [name for name in args.levels if name not in LEVELS]
    if bad or args.steps < 1:
        fail("bad --levels %s or --steps %d (levels: %s)" % (bad, args.steps, ", ".join(LEVELS)),
             EXIT_BAD_INPUT)
    return args


def write_deck(path, size, contour, steps):
    """Write the level's deck: the base deck with MESH SIZE, CONTOUR and the step count set."""
    with open(BASE_DECK, encoding="utf-8") as handle:
        text = handle.read()
    for old in (MESH_CARD, CONTOUR_PARAM, TIME_CARD):
        if text.count(old) != 1:
            fail("%s: '%s' occurs %d times, expected 1" % (BASE_DECK, old, text.count(old)),
                 EXIT_INTERNAL)
    text = text.replace(MESH_CARD, "*MESH, SIZE=%g," % size)
    text = text.replace(CONTOUR_PARAM, "CONTOUR=%d" % contour)
    text = text.replace(TIME_CARD, "*TRANSIENT, DT=%g, END=%.10g, OUTPUT_EVERY=%d"
                        % (DT, steps * DT, steps))
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(text)


def run_case(deck, out, ranks, settings=None):
    """Run pakfsi (settings: dict of deck parameters given as --set NAME=VALUE); return
    (exit code, wall time [s], summary dict or None, load before, load after)."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = [PAKFSI, deck, "--out", out, "--quiet"] + (["--np", str(ranks)] if ranks > 1 else [])
    for name, value in (settings or {}).items():
        cmd += ["--set", "%s=%s" % (name, value)]
    load_before = os.getloadavg()[0]
    start = time.monotonic()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False,
                              timeout=RUN_TIMEOUT_S, stdin=subprocess.DEVNULL)
        code = proc.returncode
        if code != 0:
            print("   " + "\n   ".join(proc.stderr.splitlines()[-5:]), file=sys.stderr)
    except subprocess.TimeoutExpired:
        code = -1
    wall = time.monotonic() - start
    summary = None
    path = os.path.join(out, "summary.json")
    if code == 0 and os.path.exists(path):
        with open(path, encoding="utf-8") as handle:
            summary = json.load(handle)
    return code, wall, summary, load_before, os.getloadavg()[0]


def anchor_time(unknowns):
    """FreeFEM anchor's seconds per step at `unknowns`, power-law through the two points."""
    (n0, t0), (n1, t1) = ANCHOR
    alpha = math.log(t1 / t0) / math.log(n1 / n0)
    return t0 * (unknowns / n0) ** alpha


def result_row(level, ranks, steps, code, wall, summary, loads):
    """One CSV row (dict) of a run."""
    row = dict(level=level, size=LEVELS[level][0], contour=LEVELS[level][1], ranks=ranks,
               steps=steps, exit_code=code, wall_s=round(wall, 3), load_before=loads[0],
               load_after=loads[1])
    if summary is None:
        return row
    timing = summary["timing"]
    total = timing["total_s"]
    row.update(unknowns=summary["dofs"], newton_iterations=summary["newton_iterations"],
               total_per_step_s=total / steps, peak_memory_mb=timing["peak_memory_bytes"] / 2**20)
    for phase in PHASES:
        row[phase + "_per_step_s"] = timing[phase + "_s"] / steps
        row[phase + "_share"] = timing[phase + "_s"] / total
    row["other_share"] = 1.0 - sum(row[p + "_share"] for p in PHASES)
    row["anchor_per_step_s"] = anchor_time(summary["dofs"])
    row["ratio_to_anchor"] = row["total_per_step_s"] / row["anchor_per_step_s"]
    return row


def fmt(row, key, spec):
    """Formatted value of row[key] or '-' if absent."""
    return spec % row[key] if key in row else "-"


def write_markdown(path, rows, steps, load_start, load_end):
    """Write fsi.md: setup, per-step phase times and shares, anchor comparison, notes."""
    lines = ["# FSI remeshing benchmark (one soft disk in a channel)", "",
             "Written by `bench/fsi_bench.py`. Deck: `inputs/examples/fsi_poiseuille_disk.dat` "
             "(Stokes channel, disk R = 0.1 remeshed around every step) with *MESH SIZE and the "
             "disk's CONTOUR per level, %d steps of DT = %g s. MUMPS (METIS ordering), "
             "OPENBLAS_NUM_THREADS=1, one run at a time on 2 cores. Times are per step, from "
             "summary.json (total_s includes start-up); shares are of total_s." % (steps, DT), "",
             "- load average (1 min) at start %.2f, at end %.2f (other jobs shared the machine "
             "when above ~1: the numbers are then upper bounds)" % (load_start, load_end),
             "- anchor: FreeFEM remesh + unsteady Stokes P2/P1, 0.26 s/step at ~9 k unknowns, "
             "1.67 s at ~33 k (reference BLAS); interpolated as a power law to each run's "
             "unknowns. pakfsi solves a nonlinear (large-deformation solid) coupled system: "
             "several Newton iterations per step, where the anchor solves one linear system.",
             "", "## Per-step times [s]", "",
             "| level | ranks | unknowns | Newton/step | " + " | ".join(PHASES) +
             " | total | anchor | total/anchor | peak MB | load | exit |",
             "|" + "---|" * (len(PHASES) + 11)]
    for r in rows:
        cells = [r["level"], str(r["ranks"]), fmt(r, "unknowns", "%d"),
                 "%.1f" % (r["newton_iterations"] / steps) if "newton_iterations" in r else "-"]
        cells += [fmt(r, p + "_per_step_s", "%.4f") for p in PHASES]
        cells += [fmt(r, "total_per_step_s", "%.3f"), fmt(r, "anchor_per_step_s", "%.3f"),
                  fmt(r, "ratio_to_anchor", "%.2f"), fmt(r, "peak_memory_mb", "%.0f"),
                  "%.2f" % r["load_before"], str(r["exit_code"])]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "## Shares of total_s [%]", "",
              "| level | ranks | " + " | ".join(PHASES) + " | other |",
              "|" + "---|" * (len(PHASES) + 3)]
    for r in rows:
        if "unknowns" not in r:
            continue
        cells = [r["level"], str(r["ranks"])]
        cells += ["%.1f" % (100 * r[p + "_share"]) for p in PHASES + ("other",)]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ale_study.markdown_sections(os.path.dirname(path))
    lines += cell_study.markdown_section(os.path.dirname(path))
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("\n".join(lines))


def main(argv):
    args = parse_args(argv)
    for path in (PAKFSI, BASE_DECK):
        if not os.path.exists(path):
            fail("missing %s (build with make)" % path, EXIT_INTERNAL)
    scratch = args.scratch or tempfile.mkdtemp(prefix="pakfsi_fsi_bench_")
    os.makedirs(scratch, exist_ok=True)
    os.makedirs(args.outdir, exist_ok=True)
    load_start = os.getloadavg()[0]
    rows = []
    for study, function in STUDY_FUNCTIONS:
        if study in args.studies:
            function(scratch, args.outdir, run_case)
    if "phases" not in args.studies:
        rows = ale_study.read_csv_rows(os.path.join(args.outdir, "fsi.csv"))
        steps = int(rows[0]["steps"]) if rows else args.steps
        # the load line belongs to the phase runs of fsi.csv, not to this regeneration
        loads = (rows[0]["load_before"], rows[-1]["load_after"]) if rows else \
            (load_start, os.getloadavg()[0])
        write_markdown(os.path.join(args.outdir, "fsi.md"), rows, steps, *loads)
        print("wrote %s/fsi.md (scratch %s)" % (args.outdir, scratch))
        return 0
    for level in args.levels:
        size, contour, target = LEVELS[level]
        deck = os.path.join(scratch, "%s.dat" % level)
        write_deck(deck, size, contour, args.steps)
        for ranks in RANKS:
            out = os.path.join(scratch, "%s_np%d" % (level, ranks))
            code, wall, summary, before, after = run_case(deck, out, ranks)
            row = result_row(level, ranks, args.steps, code, wall, summary, (before, after))
            rows.append(row)
            print("%s np %d: exit %d, unknowns %s (target %d), %s s/step (anchor %s), wall %.1f s, "
                  "load %.2f" % (level, ranks, code, row.get("unknowns", "-"), target,
                                 fmt(row, "total_per_step_s", "%.3f"),
                                 fmt(row, "anchor_per_step_s", "%.3f"), wall, before), flush=True)
    load_end = os.getloadavg()[0]
    ale_study.write_csv(os.path.join(args.outdir, "fsi.csv"), rows)
    write_markdown(os.path.join(args.outdir, "fsi.md"), rows, args.steps, load_start, load_end)
    print("wrote %s/fsi.csv and fsi.md (scratch %s)" % (args.outdir, scratch))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

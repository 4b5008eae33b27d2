"""Study "cellremesh" of bench/fsi_bench.py: speed against accuracy of the solid remeshing.

Scene: inputs/ctc_capillary.dat (a D = 10 um cell driven by P = 10 cmH2O into a 7 um capillary,
passes in about 2.14 ms), default parameters otherwise, one run at a time, MUMPS on 1 rank.
Cases (CASES): fixed cell meshes (REZONE=0, never rezoned) with N_CONTOUR = 64, 128 and 256
contour nodes of the full circle, and *SOLID REZONE_MODE=REMESH (a new mesh of the current shape
when the longest contour segment exceeds REZONE x the mean or the mean exceeds 1.25 x the built
spacing) with N_CONTOUR = 64 at REZONE = 1.5 and 2 and N_CONTOUR = 128 at REZONE = 2.
Reference: the fixed N_CONTOUR = 256 run (REFERENCE_LABEL): |passage time / reference - 1| and
|max deformation - reference|; worst |volume_ratio - 1| over the steps from history.csv.
Per case: remeshes, steps, final unknowns, wall and CPU time (the CPU seconds of the run, and
both relative to the fixed N_CONTOUR = 64 run: ratios that a loaded machine spoils less than the
seconds), time per step, the phase seconds of summary.json's timing block, peak memory, load
average before the run and the exit code (a failed case is a row with its exit code).
Outputs: outdir/fsi_cell_remesh.csv, the table printed; markdown_section(outdir) gives its
fsi.md section. Run through fsi_bench.py --studies cellremesh.
"""

import os
import resource

import bench_run
import fsi_ale_study as ale_study

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
ROOT_DIR = os.path.dirname(BENCH_DIR)
DECK = os.path.join(ROOT_DIR, "inputs", "ctc_capillary.dat")
CSV_NAME = "fsi_cell_remesh.csv"
SCENE = {"D": 10, "P_CMH2O": 10}          # cell diameter [um], pressure difference [cmH2O]
# (label, N_CONTOUR, mode, REZONE); mode FIXED is REZONE = 0 (never rezoned)
CASES = (("fixed 64", 64, "FIXED", 0), ("fixed 128", 128, "FIXED", 0),
         ("fixed 256 (reference)", 256, "FIXED", 0),
         ("remesh 64 r1.5", 64, "REMESH", 1.5), ("remesh 64 r2", 64, "REMESH", 2),
         ("remesh 128 r2", 128, "REMESH", 2))
REFERENCE_LABEL = "fixed 256 (reference)"
BASELINE_LABEL = "fixed 64"               # wall and CPU time ratios are relative to this run
# summary.json timing keys recorded (seconds of the whole run), in solver order
PHASES = ("pslg", "meshgen", "tri2quad", "numbering", "transfer", "assembly", "csr", "ordering",
          "analysis", "factorization", "solve", "output")
# columns of the printed and markdown table: (header, CSV key, format)
COLUMNS = [("case", "case", "%s"), ("N_CONTOUR", "n_contour", "%d"), ("mode", "mode", "%s"),
           ("REZONE", "rezone", "%g"), ("remeshes", "remeshes", "%d"), ("steps", "steps", "%d"),
           ("unknowns", "unknowns", "%d"), ("wall [s]", "wall_s", "%.1f"),
           ("wall / fixed 64", "wall_rel_fixed64", "%.2f"), ("CPU [s]", "cpu_s", "%.1f"),
           ("CPU / fixed 64", "cpu_rel_fixed64", "%.2f"),
           ("total/step [s]", "total_per_step_s", "%.3f"),
           ("meshing [s]", "meshing_s", "%.2f"), ("numbering [s]", "numbering_s", "%.2f"),
           ("transfer [s]", "transfer_s", "%.3f"), ("assembly [s]", "assembly_s", "%.2f"),
           ("factor.+solve [s]", "factor_solve_s", "%.2f"), ("output [s]", "output_s", "%.2f"),
           ("peak MB", "peak_memory_mb", "%.0f"), ("passage [ms]", "passage_ms", "%.4f"),
           ("passage err", "passage_err", "%.2e"), ("max deformation", "max_deformation", "%.4f"),
           ("deformation diff", "deformation_diff", "%.2e"),
           ("max abs(V/V0 - 1)", "volume_err_max", "%.1e"), ("load", "load_before", "%.2f"),
           ("exit", "exit_code", "%d")]


def case_row(label, n_contour, mode, rezone, run_case, scratch, index):
    """Run one case of CASES; its row (dict) without the reference comparisons."""
    out = os.path.join(scratch, "cellremesh_%d" % index)
    settings = dict(SCENE, N_CONTOUR=n_contour, REZONE=rezone)
    if mode != "FIXED":
        settings["REZONE_MODE"] = mode
    cpu_before = resource.getrusage(resource.RUSAGE_CHILDREN)
    code, wall, summary, before, _ = run_case(DECK, out, 1, settings)
    cpu_after = resource.getrusage(resource.RUSAGE_CHILDREN)
    row = dict(case=label, n_contour=n_contour, mode=mode, rezone=rezone, exit_code=code,
               load_before=before, wall_s=wall,
               cpu_s=(cpu_after.ru_utime + cpu_after.ru_stime
                      - cpu_before.ru_utime - cpu_before.ru_stime))
    if summary is None:
        return row
    cell = summary["solids"]["cell"]
    timing = summary["timing"]
    steps = summary["steps"]
    row.update(remeshes=cell["remeshes"], steps=steps, unknowns=summary["dofs"],
               newton_iterations=summary["newton_iterations"], total_s=timing["total_s"],
               total_per_step_s=timing["total_s"] / steps,
               peak_memory_mb=timing["peak_memory_bytes"] / bench_run.BYTES_PER_MB,
               passed=int(bool(cell["passed"])), max_deformation=cell["max_deformation"])
    for phase in PHASES:
        if phase + "_s" in timing:
            row[phase + "_s"] = timing[phase + "_s"]
    row["meshing_s"] = sum(row.get(p + "_s", 0.0) for p in ("pslg", "meshgen", "tri2quad"))
    row["factor_solve_s"] = sum(row.get(p + "_s", 0.0) for p in ("factorization", "solve"))
    if cell.get("passage_time") is not None:
        row["passage_ms"] = 1e3 * cell["passage_time"]
    volume = ale_study.history(out)["volume_ratio_cell"]
    row["volume_err_max"] = float(abs(volume - 1.0).max())
    bench_run.remove_field_files(out)
    return row


def compare(rows):
    """Add the errors against the reference run and the time ratios to the baseline run."""
    by_label = {row["case"]: row for row in rows}
    ref = by_label.get(REFERENCE_LABEL, {})
    base = by_label.get(BASELINE_LABEL, {})
    for row in rows:
        if "passage_ms" in row and "passage_ms" in ref:
            row["passage_err"] = abs(row["passage_ms"] / ref["passage_ms"] - 1.0)
        if "max_deformation" in row and "max_deformation" in ref:
            row["deformation_diff"] = abs(row["max_deformation"] - ref["max_deformation"])
        if base.get("exit_code") == 0 and row["exit_code"] == 0:
            row["wall_rel_fixed64"] = row["wall_s"] / base["wall_s"]
            row["cpu_rel_fixed64"] = row["cpu_s"] / base["cpu_s"]


def cellremesh_study(scratch, outdir, run_case):
    """Fixed cell meshes against REZONE_MODE=REMESH on the capillary scene; fsi_cell_remesh.csv.

    scratch: folder of the run outputs; outdir: folder of the CSV; run_case: fsi_bench.run_case,
    called as run_case(deck, out, ranks, settings) with settings the --set NAME=VALUE pairs.
    """
    rows = []
    for index, (label, n_contour, mode, rezone) in enumerate(CASES):
        row = case_row(label, n_contour, mode, rezone, run_case, scratch, index)
        rows.append(row)
        print("cellremesh study: %s exit %d, %s remeshes, %.1f s" % (label, row["exit_code"],
                                                                    row.get("remeshes", "-"),
                                                                    row["wall_s"]), flush=True)
    compare(rows)
    ale_study.write_csv(os.path.join(outdir, CSV_NAME), rows)
    print("\n".join(ale_study.table(rows, COLUMNS)), flush=True)


def markdown_section(outdir):
    """The fsi.md lines of outdir/fsi_cell_remesh.csv ([] when it is absent)."""
    rows = ale_study.read_csv_rows(os.path.join(outdir, CSV_NAME))
    if not rows:
        return []
    lines = ["## Cell remeshing (REZONE_MODE=REMESH) against fixed cell meshes", "",
             "Scene inputs/ctc_capillary.dat (D = %g um, P = %g cmH2O, passes in about 2.1 ms), "
             "MUMPS 1 rank. Fixed: REZONE = 0, the cell's mesh as built with N_CONTOUR nodes on "
             "the full circle. Remesh: REZONE_MODE = REMESH, a new cell mesh when the longest "
             "contour segment exceeds REZONE x the mean or the mean exceeds 1.25 x the built "
             "spacing. Reference: the fixed N_CONTOUR = 256 run; passage err = |t_pass / t_ref - "
             "1|, deformation diff = |max deformation - reference|, max abs(V/V0 - 1) over the "
             "steps (history.csv). Phase columns are seconds of the whole run from summary.json: "
             "meshing = pslg + meshgen + tri2quad (fluid and cell meshes), factor.+solve = "
             "factorization + solve. Wall and CPU (user + system of the run) also relative to "
             "the fixed N_CONTOUR = 64 run; load = 1-min load average before the run (other "
             "jobs shared the 2 cores when above ~1)." % (SCENE["D"], SCENE["P_CMH2O"]), ""]
    return lines + ale_study.table(rows, COLUMNS) + [""]

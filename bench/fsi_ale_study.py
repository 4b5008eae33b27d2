"""Studies of bench/fsi_bench.py for remeshing on demand and the field transfer.

remesh_study: every step against on demand (time, remeshes, accuracy), fsi_remesh.csv + .png.
transfer_study: transfer error per remesh and accumulated, 3 mesh sizes, + round trip of the
actual velocity field, fsi_transfer.csv. scaling_study: transfer time against n, fsi_scaling.csv.
markdown_sections: the fsi.md sections of every study CSV present. Run through fsi_bench.py.
"""

import csv
import math
import os
import resource
import subprocess
import time

import numpy as np

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
ROOT_DIR = os.path.dirname(BENCH_DIR)
BIN_DIR = os.path.join(ROOT_DIR, "bin")
BASE_DECK = os.path.join(ROOT_DIR, "inputs", "examples", "fsi_poiseuille_disk.dat")
TIME_CARD = "*TRANSIENT, DT=0.05, END=0.6, OUTPUT_EVERY=12"
DT, END, R_DISK, U_CENTRE = 0.05, 0.6, 0.1, 1.0
FINE_FACTOR = 4                          # reference: every step at DT / FINE_FACTOR
REMESH_FRACTIONS = (1.0, 5.0, 15.0, 50.0)
PHASES = ("pslg", "meshgen", "tri2quad", "numbering", "transfer", "assembly", "factorization",
          "solve", "output")
# Transfer studies: channel [0, L] x [0, H] with a hole of radius R at (X0 + k SHIFT, Y0).
CH_L, CH_H, HOLE_R, HOLE_X0, HOLE_Y0 = 5.0, 1.0, 0.1, 1.7, 0.5
HOLE_SHIFT = 0.01                        # per remesh [m] (a tenth of R)
TRANSFER_SIZES = (0.1, 0.05, 0.025)
TRANSFER_REMESHES = 20
SCALING_SIZES = (0.05, 0.025, 0.0125, 0.00625)


def profile_dir():
    """build/<profile> of the installed bin/ (bin/.profile), release by default."""
    path = os.path.join(BIN_DIR, ".profile")
    name = open(path, encoding="utf-8").read().strip() if os.path.exists(path) else "release"
    return os.path.join(ROOT_DIR, "build", name or "release")


def transfer_driver():
    """Path of the transfer_bench program (built by tests/verification/tests.mk)."""
    return os.path.join(profile_dir(), "tests", "transfer_bench")


def read_csv_rows(path):
    """Rows of a CSV file as dicts, numbers converted (int when integral); [] if absent."""
    if not os.path.exists(path):
        return []
    rows = []
    with open(path, newline="", encoding="utf-8") as handle:
        for row in csv.DictReader(handle):
            out = {}
            for key, value in row.items():
                try:
                    number = float(value)
                    out[key] = int(number) if number.is_integer() and "." not in value \
                        and "e" not in value.lower() else number
                except (TypeError, ValueError):
                    out[key] = value
            rows.append(out)
    return rows


def write_csv(path, rows):
    """Write rows (dicts; the union of their keys, in first-seen order, empty where absent)."""
    keys = []
    for row in rows:
        keys += [k for k in row if k not in keys]
    with open(path, "w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=keys, restval="")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in row.items()})


def derived_deck(path, dt, remesh_card=None, output_every=None):
    """The base deck with step DT, fields every output_every steps and an optional *REMESH."""
    text = open(BASE_DECK, encoding="utf-8").read()
    steps = int(round(END / dt))
    text = text.replace(TIME_CARD, "*TRANSIENT, DT=%g, END=%g, OUTPUT_EVERY=%d"
                        % (dt, END, output_every or steps))
    if remesh_card:
        text = text.rstrip("\n") + "\n" + remesh_card + "\n"
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(text)
    return steps


def history(out):
    """history.csv of a run as a dict of numpy columns."""
    with open(os.path.join(out, "history.csv"), newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return {name: data[:, k] for k, name in enumerate(rows[0])}


def history_error(run, ref):
    """max |x - x_ref| / R and max |vx - vx_ref| / U at the run's times (ref interpolated)."""
    ex = np.interp(run["time"], ref["time"], ref["x_disk"])
    ev = np.interp(run["time"], ref["time"], ref["vx_disk"])
    return (float(np.max(np.abs(run["x_disk"] - ex))) / R_DISK,
            float(np.max(np.abs(run["vx_disk"] - ev))) / U_CENTRE)


def remesh_study(scratch, outdir, run_case):
    """Every step against on demand on the single-disk channel; fsi_remesh.csv and .png."""
    cases = [("reference (EVERY_STEP, DT/%d)" % FINE_FACTOR, DT / FINE_FACTOR, None),
             ("EVERY_STEP", DT, None)]
    cases += [("ON_DEMAND f=%g" % f, DT, "*REMESH, STRATEGY=ON_DEMAND, MOVE_FRACTION=%g" % f)
              for f in REMESH_FRACTIONS]
    rows, hist = [], {}
    for k, (label, dt, card) in enumerate(cases):
        deck = os.path.join(scratch, "remesh_%d.dat" % k)
        out = os.path.join(scratch, "remesh_%d" % k)
        steps = derived_deck(deck, dt, card, 1 if label == "EVERY_STEP" else None)
        code, wall, summary, before, _ = run_case(deck, out, 1)
        row = dict(case=label, dt=dt, steps=steps, exit_code=code, load_before=before)
        if summary is not None:
            hist[label] = history(out)
            timing = summary["timing"]
            row.update(unknowns=summary["dofs"], remeshes=summary["remesh_count"],
                       newton_per_step=summary["newton_iterations"] / steps,
                       total_per_step_s=timing["total_s"] / steps,
                       peak_memory_mb=timing["peak_memory_bytes"] / 2**20)
            for phase in PHASES:
                row[phase + "_per_step_s"] = timing[phase + "_s"] / steps
        rows.append(row)
        print("remesh study: %s exit %d, %s remeshes, %.1f s" % (label, code,
                                                                row.get("remeshes", "-"), wall),
              flush=True)
    ref = hist.get(cases[0][0])
    every = hist.get("EVERY_STEP")
    for row in rows[1:]:
        run = hist.get(row["case"])
        if run is None or ref is None:
            continue
        row["x_err_vs_fine_R"], row["vx_err_vs_fine_U"] = history_error(run, ref)
        if every is not None:
            row["x_diff_vs_every_R"], row["vx_diff_vs_every_U"] = history_error(run, every)
    rows[0].update(x_err_vs_fine_R=0.0, vx_err_vs_fine_U=0.0)
    write_csv(os.path.join(outdir, "fsi_remesh.csv"), rows)
    remesh_chart(os.path.join(outdir, "fsi_remesh.png"), rows[1:])


def remesh_chart(path, rows):
    """Speed against accuracy: time per step vs velocity-history error, one point per case."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for row in rows:
        if "vx_err_vs_fine_U" not in row:
            continue
        ax.plot(row["total_per_step_s"], row["vx_err_vs_fine_U"], "o")
        ax.annotate("%s (%d remeshes)" % (row["case"], row["remeshes"]),
                    (row["total_per_step_s"], row["vx_err_vs_fine_U"]), fontsize=8,
                    textcoords="offset points", xytext=(4, 4))
    ax.set_xlabel("wall time per step [s]")
    ax.set_ylabel("max |vx - vx_ref| / U  (ref: every step, DT/%d)" % FINE_FACTOR)
    ax.set_title("Single disk in Poiseuille flow: remesh every step vs on demand")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_channel_pslg(path, h, shift):
    """pakfsi-pslg 1 of the channel with the hole moved by `shift`, spacing h on the walls."""
    nx, ny = int(round(CH_L / h)), int(round(CH_H / h))
    outer = [(CH_L * i / nx, 0.0) for i in range(nx)] + [(CH_L, CH_H * j / ny) for j in range(ny)]
    outer += [(CH_L - CH_L * i / nx, CH_H) for i in range(nx)]
    outer += [(0.0, CH_H - CH_H * j / ny) for j in range(ny)]
    nh = max(16, 2 * int(math.ceil(math.pi * HOLE_R / h)))
    cx = HOLE_X0 + shift
    hole = [(cx + HOLE_R * math.cos(-2 * math.pi * k / nh),
             HOLE_Y0 + HOLE_R * math.sin(-2 * math.pi * k / nh)) for k in range(nh)]
    nodes = outer + hole
    segs = [(i, (i + 1) % len(outer), 1) for i in range(len(outer))]
    segs += [(len(outer) + k, len(outer) + (k + 1) % nh, 2) for k in range(nh)]
    lines = ["pakfsi-pslg 1", "nodes %d" % len(nodes)]
    lines += ["%d %.17g %.17g" % (i + 1, x, y) for i, (x, y) in enumerate(nodes)]
    lines += ["segments %d" % len(segs)]
    lines += ["%d %d %d %d" % (i + 1, a + 1, b + 1, m) for i, (a, b, m) in enumerate(segs)]
    lines += ["holes 1", "1 %.17g %.17g" % (cx, HOLE_Y0), "size %.17g" % h, "min_angle 28",
              "refine 0"]
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("\n".join(lines) + "\n")


def make_mesh(scratch, tag, h, shift):
    """meshgen + tri2quad of the channel PSLG; returns (quad file, seconds)."""
    base = os.path.join(scratch, tag)
    write_channel_pslg(base + ".pslg", h, shift)
    start = time.monotonic()
    subprocess.run([os.path.join(BIN_DIR, "meshgen"), base + ".pslg", base + ".tri", "--quiet"],
                   check=True)
    subprocess.run([os.path.join(BIN_DIR, "tri2quad"), base + ".tri", base + ".quad", "--quiet"],
                   check=True)
    return base + ".quad", time.monotonic() - start


def run_driver(args):
    """Run transfer_bench; returns (its output lines split into words, peak RSS of children MB)."""
    proc = subprocess.run([transfer_driver()] + args, capture_output=True, text=True, check=True)
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
    return [line.split() for line in proc.stdout.splitlines()], peak


def transfer_study(scratch, outdir, run_case):
    """Transfer error per remesh and accumulated at 3 sizes, + velocity round trip."""
    del run_case
    rows = []
    for h in TRANSFER_SIZES:
        meshes = [make_mesh(scratch, "tr_%g_%02d" % (h, k), h, k * HOLE_SHIFT)[0]
                  for k in range(TRANSFER_REMESHES + 1)]
        lines, peak = run_driver(["chain"] + meshes)
        step_err = [float(w[6]) for w in lines]
        chain_err = [float(w[7]) for w in lines]
        rows.append(dict(field="smooth sin(3x)cos(2y)+xy/2", h=h, nodes=int(lines[0][3]),
                         remeshes=len(lines), unresolved_per_remesh=np.mean([int(w[4]) for w in
                                                                             lines]),
                         time_per_transfer_s=float(np.mean([float(w[5]) for w in lines])),
                         err_per_remesh_mean=float(np.mean(step_err)),
                         err_per_remesh_max=float(np.max(step_err)),
                         err_after_1=chain_err[0], err_after_5=chain_err[4],
                         err_after_20=chain_err[-1], peak_memory_mb=peak))
        print("transfer study: h %g, %d nodes, error per remesh %.3e, after %d remeshes %.3e"
              % (h, rows[-1]["nodes"], rows[-1]["err_per_remesh_mean"], len(lines),
                 chain_err[-1]), flush=True)
    for k in range(1, len(rows)):
        ratio = TRANSFER_SIZES[k - 1] / TRANSFER_SIZES[k]
        rows[k]["order_per_remesh"] = math.log(rows[k - 1]["err_per_remesh_mean"] /
                                               rows[k]["err_per_remesh_mean"]) / math.log(ratio)
        rows[k]["order_after_20"] = math.log(rows[k - 1]["err_after_20"] /
                                             rows[k]["err_after_20"]) / math.log(ratio)
    rows += velocity_roundtrip(scratch)
    write_csv(os.path.join(outdir, "fsi_transfer.csv"), rows)


def velocity_roundtrip(scratch):
    """The every-step run's velocity of each step carried to the next step's mesh and back."""
    import h5py
    out = os.path.join(scratch, "remesh_1")
    path = os.path.join(out, "results.h5")
    if not os.path.exists(path):
        return []
    errs, vmax, nodes = [], 0.0, 0
    with h5py.File(path, "r") as f:
        names = sorted(f["steps"])
        files = []
        for name in names:
            grp = f["steps"][name]
            mesh = f["meshes"][_text(grp["fluid"].attrs["mesh"])]
            xy, conn = mesh["coordinates"][:], mesh["connectivity"][:] + 1
            vel = grp["fluid"]["velocity"][:, :2]
            base = os.path.join(scratch, "vel_%s" % name)
            write_quad(base + ".quad", xy, conn)
            with open(base + ".field", "w", encoding="utf-8") as handle:
                handle.write("pakfsi-field 1\nnodes %d 2\n" % len(xy))
                handle.write("\n".join("%.17g %.17g" % tuple(v) for v in vel) + "\n")
            files.append(base)
            nodes = len(xy)
    for a, b in zip(files[:-1], files[1:]):
        lines, peak = run_driver(["roundtrip", a + ".quad", a + ".field", b + ".quad"])
        errs.append(float(lines[0][4]))
        vmax = float(lines[0][5])
    if not errs:
        return []
    return [dict(field="velocity of the every-step run, A->B->A", h=0.1, nodes=nodes,
                 remeshes=len(errs), err_per_remesh_mean=float(np.mean(errs)) / vmax,
                 err_per_remesh_max=float(np.max(errs)) / vmax, peak_memory_mb=peak)]


def _text(value):
    """An HDF5 string attribute as str."""
    return value.decode() if isinstance(value, bytes) else str(value)


def write_quad(path, xy, conn):
    """pakfsi-quadmesh 1 with nodes and quads only (markers 0, no edges)."""
    lines = ["pakfsi-quadmesh 1", "nodes %d" % len(xy)]
    lines += ["%d %.17g %.17g 0" % (i + 1, x, y) for i, (x, y) in enumerate(xy)]
    lines += ["quads %d" % len(conn)]
    lines += ["%d %d %d %d %d" % ((i + 1,) + tuple(c)) for i, c in enumerate(conn)]
    lines += ["edges 0"]
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("\n".join(lines) + "\n")


def scaling_study(scratch, outdir, run_case):
    """Transfer time of one remesh (hole moved by HOLE_SHIFT) against the number of nodes."""
    del run_case
    rows = []
    for h in SCALING_SIZES:
        old, t_old = make_mesh(scratch, "sc_%g_a" % h, h, 0.0)
        new, _ = make_mesh(scratch, "sc_%g_b" % h, h, HOLE_SHIFT)
        lines, peak = run_driver(["chain", old, new])
        n = int(lines[0][3])
        t = float(lines[0][5])
        rows.append(dict(h=h, nodes=n, transfer_s=t, us_per_node=1e6 * t / n,
                         ns_per_n_log2n=1e9 * t / (n * math.log2(n)), mesh_s=t_old,
                         err=float(lines[0][6]), peak_memory_mb=peak))
        print("scaling study: %d nodes, transfer %.3f s" % (n, t), flush=True)
    n = np.log([r["nodes"] for r in rows])
    t = np.log([r["transfer_s"] for r in rows])
    slope = float(np.polyfit(n, t, 1)[0])
    for row in rows:
        row["fitted_exponent"] = slope
    write_csv(os.path.join(outdir, "fsi_scaling.csv"), rows)


def table(rows, columns):
    """Markdown table of rows for (header, key, format) columns."""
    lines = ["| " + " | ".join(c[0] for c in columns) + " |", "|" + "---|" * len(columns)]
    for row in rows:
        cells = []
        for _, key, spec in columns:
            value = row.get(key, "")
            cells.append(spec % value if value != "" and not isinstance(value, str) else
                         str(value) if value != "" else "-")
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def markdown_sections(outdir):
    """The fsi.md sections of the study CSVs present in outdir."""
    lines = []
    rows = read_csv_rows(os.path.join(outdir, "fsi_remesh.csv"))
    if rows:
        lines += ["", "## Remesh every step against on demand (ALE between remeshes)", "",
                  "Base deck (Stokes channel, disk R = 0.1, 12 steps of DT = %g s, ~28 k "
                  "unknowns), MUMPS 1 rank. Errors: max over the steps of |x_c - x_ref| / R and "
                  "|vx - vx_ref| / U (U = 1, the centreline velocity) against the every-step run "
                  "at DT/%d (fine) and against every step at the same DT. ON_DEMAND f: "
                  "MOVE_FRACTION = f, MIN_QUALITY = 0.2. The disk moves ~6 local element sizes "
                  "per step, so f <= 5 still remeshes every step; from f = 15 the quality bound "
                  "decides. Chart: fsi_remesh.png (time per step against the velocity error)."
                  % (DT, FINE_FACTOR), ""]
        lines += table(rows, [("case", "case", "%s"), ("dt", "dt", "%g"),
                              ("unknowns", "unknowns", "%d"), ("remeshes", "remeshes", "%d"),
                              ("Newton/step", "newton_per_step", "%.2f")] +
                       [(p, p + "_per_step_s", "%.4f") for p in PHASES] +
                       [("total/step [s]", "total_per_step_s", "%.3f"),
                        ("peak MB", "peak_memory_mb", "%.0f"),
                        ("x err vs fine [R]", "x_err_vs_fine_R", "%.2e"),
                        ("vx err vs fine [U]", "vx_err_vs_fine_U", "%.2e"),
                        ("x diff vs every [R]", "x_diff_vs_every_R", "%.2e"),
                        ("vx diff vs every [U]", "vx_diff_vs_every_U", "%.2e"),
                        ("load", "load_before", "%.2f"), ("exit", "exit_code", "%d")])
    rows = read_csv_rows(os.path.join(outdir, "fsi_transfer.csv"))
    if rows:
        lines += ["", "## Transfer error per remesh and its accumulation", "",
                  "transfer_bench (api_f95/mesh/field_transfer) on meshgen + tri2quad meshes of the "
                  "channel [0,5] x [0,1] with a hole R = 0.1 moved by 0.01 per remesh, %d "
                  "remeshes. Smooth field: max nodal error of one transfer of the exact field "
                  "(per remesh) and of the field carried through all remeshes (after 1, 5, 20; "
                  "nodes the hole uncovered take the exact value, as the solver gives them the "
                  "solid's velocity). Velocity: the every-step run's field carried to the next "
                  "step's mesh and back, max |v_back - v| / max |v|." % TRANSFER_REMESHES, ""]
        lines += table(rows, [("field", "field", "%s"), ("h", "h", "%g"), ("nodes", "nodes", "%d"),
                              ("remeshes", "remeshes", "%d"),
                              ("unresolved/remesh", "unresolved_per_remesh", "%.1f"),
                              ("time/transfer [s]", "time_per_transfer_s", "%.4f"),
                              ("err/remesh mean", "err_per_remesh_mean", "%.3e"),
                              ("err/remesh max", "err_per_remesh_max", "%.3e"),
                              ("after 1", "err_after_1", "%.3e"), ("after 5", "err_after_5", "%.3e"),
                              ("after 20", "err_after_20", "%.3e"),
                              ("order/remesh", "order_per_remesh", "%.2f"),
                              ("order after 20", "order_after_20", "%.2f"),
                              ("peak MB", "peak_memory_mb", "%.0f")])
    rows = read_csv_rows(os.path.join(outdir, "fsi_scaling.csv"))
    if rows:
        lines += ["", "## Transfer cost against n", "",
                  "One transfer (bucket grid of the old mesh + location and interpolation of "
                  "every new node) between two meshes of the channel (hole moved by 0.01), "
                  "fitted exponent of time against nodes: %.3f (n log n over this range "
                  "would give about 1.05-1.1)." % rows[0]["fitted_exponent"], ""]
        lines += table(rows, [("h", "h", "%g"), ("nodes", "nodes", "%d"),
                              ("transfer [s]", "transfer_s", "%.4f"),
                              ("us/node", "us_per_node", "%.3f"),
                              ("ns/(n log2 n)", "ns_per_n_log2n", "%.3f"),
                              ("meshgen+tri2quad [s]", "mesh_s", "%.2f"),
                              ("max error", "err", "%.2e"), ("peak MB", "peak_memory_mb", "%.0f")])
    return lines + [""]

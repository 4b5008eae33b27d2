#!/usr/bin/python3
# pakfsi-test: timeout=120
"""The three linear-solver paths of pakfsi give the same solution: a coarse DFG 2D-1 deck
(inputs/benchmarks/dfg_2d1.dat with *MESH, SIZE=0.12 and the cylinder *REFINE, SIZE=0.02,
about 10.7 k unknowns) solved with MUMPS on 1 rank, MUMPS with --np 2 (pakfsi relaunches itself
under mpirun) and *SOLVER, TYPE=UMFPACK.
Reference: the MUMPS 1-rank run. Checks: every run exits 0; the meshes are identical (same
coordinates, bit for bit: meshing does not depend on the solver); the velocity and the pressure
fields of results.h5 agree within 1e-10 relative in the 2-norm (Newton stops at RTOL 1e-10, and a
direct solver differs only by round-off, ~1e-15); summary.json: solver.kind mumps / umfpack,
solver.nprocs = 2 for the MPI run (1 otherwise), solver.ordering "metis" for both MUMPS runs.
Run time: about 4 s.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "verification"))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/benchmarks/dfg_2d1.dat"
COARSE = [("*MESH, SIZE=0.024,", "*MESH, SIZE=0.12,"),
          ("*REFINE, PART=cylinder, SIZE=0.0032,", "*REFINE, PART=cylinder, SIZE=0.02,")]
FIELD_RTOL = 1e-10
RUNS = {   # name: (extra deck cards, extra command-line arguments, kind, nprocs, ordering)
    "mumps_np1": ([], [], "mumps", 1, "metis"),
    "mumps_np2": ([], ["--np", "2"], "mumps", 2, "metis"),
    "umfpack": (["*SOLVER, TYPE=UMFPACK"], [], "umfpack", 1, None),
}
REFERENCE_RUN = "mumps_np1"


def main():
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    checks = pr.Checks()
    summaries, fields = {}, {}
    for name, (cards, args, _, _, _) in RUNS.items():
        deck = pr.derive_deck(DECK, name + ".dat", replace=COARSE, append=cards)
        summaries[name], wall = pr.run_deck(deck, name, extra=args)   # exit 0 required
        fields[name] = pr.read_fields(name)
        print("run %-10s exit 0, %d unknowns, %d Newton iterations, solver %s (%.1f s)"
              % (name, summaries[name]["dofs"], summaries[name]["newton_iterations"],
                 summaries[name]["solver"], wall))
    ref = fields[REFERENCE_RUN]
    for name, (_, _, kind, nprocs, ordering) in RUNS.items():
        solver = summaries[name]["solver"]
        checks.check("%s: solver.kind = %s" % (name, kind), solver["kind"] == kind,
                     "measured %s" % solver["kind"])
        checks.check("%s: solver.nprocs = %d" % (name, nprocs), solver["nprocs"] == nprocs,
                     "measured %s" % solver["nprocs"])
        if ordering:
            checks.check("%s: solver.ordering = %s" % (name, ordering),
                         solver["ordering"] == ordering, "measured %s" % solver["ordering"])
        if name == REFERENCE_RUN:
            continue
        f = fields[name]
        same_mesh = f["xy"].shape == ref["xy"].shape and np.array_equal(f["xy"], ref["xy"]) \
            and np.array_equal(f["conn"], ref["conn"])
        checks.check("%s: same mesh as %s" % (name, REFERENCE_RUN), same_mesh)
        if not same_mesh:
            continue
        for field in ("velocity", "pressure"):
            err = pr.relative_l2(f[field], ref[field])
            checks.check("%s: %s within %g relative (2-norm) of %s"
                         % (name, field, FIELD_RTOL, REFERENCE_RUN), err <= FIELD_RTOL,
                         "measured %.3e" % err)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)

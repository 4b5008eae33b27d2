#!/bin/bash
# pakfsi-test: serial
# Purpose: MUMPS on 2 MPI ranks (rank 0 drives, rank 1 serves pk_worker_loop) gives the same
# solution as on 1 rank within 1e-10 relative and reports nprocs = 2; the Fortran bridge test
# also passes on 2 ranks. Reference: the 1-rank solution of the same matrix (test_solver_stokes
# --write-x). Needs PAKFSI_BUILD (build/<profile>) and runs in PAKFSI_TMP. Exit 0 on pass.
set -u
root="${PAKFSI_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}"
build="${PAKFSI_BUILD:-$root/build/release}"
tmp="${PAKFSI_TMP:-$(mktemp -d)}"
stokes="$build/tests/test_solver_stokes"
bridge="$build/tests/test_c_bridge"
for exe in "$stokes" "$bridge"; do
  if [ ! -x "$exe" ]; then
    echo "*ERROR in test_solver_mpi.sh: $exe not built (make -C tests)" >&2
    exit 1
  fi
done
cd "$tmp" || exit 1
# 2 ranks x 1 BLAS thread on 2 cores: no oversubscription of the cores.
export OPENBLAS_NUM_THREADS=1
mpirun_2="mpirun --allow-run-as-root --oversubscribe -np 2"
failed=0
passed=0

echo "== 1 rank (singleton, no mpirun): reference solution -> x_1rank.bin"
if "$stokes" --write-x x_1rank.bin; then passed=$((passed + 1)); else failed=$((failed + 1)); fi

echo "== 2 ranks: same checks, nprocs = 2, x compared with the 1-rank x (tolerance 1e-10)"
if $mpirun_2 "$stokes" --nprocs 2 --compare-x x_1rank.bin; then
  passed=$((passed + 1))
else
  failed=$((failed + 1))
fi

echo "== 2 ranks: Fortran bridge test (MUMPS with a worker rank)"
if $mpirun_2 "$bridge"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi

echo "test_solver_mpi.sh: $passed passed, $failed failed"
[ "$failed" -eq 0 ]

#!/usr/bin/env bash
# pakfsi-test: timeout=300
# Checkpoints and restart of an FSI run (remeshing every step), deck
# inputs/examples/fsi_disk_uniform.dat (20 steps, checkpoint at every output step = 5 steps).
# Reference: the same run uninterrupted. Checks, each with numdiff (rtol 1e-10, atol 1e-13 on
# every number of history.csv and results.h5):
#  1. a run killed with SIGKILL during step > 5, then continued with --restart, ends with the
#     history and fields of the uninterrupted run;
#  2. the shell-driven loop scripts/run_steps.sh (3 steps per pakfsi call) gives the same history;
#  3. --restart on a folder without a checkpoint exits 2 with a message naming the file;
#  4. the progress lines of the restarted run of 1 give the deck's END and estimate the time left from
#     the simulated time since the restart: > 0 on every step before END, 0 on the last.
set -u
root=${PAKFSI_ROOT:-$(pwd)}; bin=${PAKFSI_BIN:-$root/bin}
deck=$root/inputs/examples/fsi_disk_uniform.dat
numdiff="/usr/bin/python3 $root/scripts/numdiff.py --rtol 1e-10 --atol 1e-13"
fail=0
check() { if "$@"; then echo "ok   $*"; else echo "FAIL $*"; fail=1; fi; }

rm -rf full killed loop empty
"$bin/pakfsi" "$deck" --out full --quiet || { echo "FAIL reference run"; exit 1; }

# 1. kill -9 once the step-5 checkpoint exists and the run is beyond it
"$bin/pakfsi" "$deck" --out killed --quiet &
pid=$!
for _ in $(seq 1 600); do
  rows=$(($(wc -l < killed/history.csv 2>/dev/null || echo 1) - 1))
  [ -f killed/checkpoint.bin ] && [ "$rows" -ge 7 ] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
rows=$(($(wc -l < killed/history.csv) - 1))
echo "killed after $rows history rows (checkpoint at step 5 or later)"
check test "$rows" -lt 20
"$bin/pakfsi" "$deck" --out killed --restart 2> restart.txt
check $numdiff full/history.csv killed/history.csv
check $numdiff full/results.h5 killed/results.h5

# 2. the shell-driven step loop
PAKFSI_BIN=$bin "$root/scripts/run_steps.sh" "$deck" loop 3
check $numdiff full/history.csv loop/history.csv

# 3. no checkpoint
mkdir -p empty
"$bin/pakfsi" "$deck" --out empty --restart --quiet 2> err.txt; rc=$?
check test "$rc" -eq 2
check grep -q "checkpoint.bin" err.txt

# 4. progress lines of the restart in 1 (one per step after its checkpoint)
restart_step=$(sed -n 's/^pakfsi: restarting after step \([0-9]*\)$/\1/p' restart.txt)
grep '^step [0-9]*  t = ' restart.txt > progress_lines.txt
check test -n "$restart_step"
check test "$(wc -l < progress_lines.txt)" -eq "$((20 - ${restart_step:-20}))"
check awk '$6 != "of" || $7 + 0 != 1.0 { exit 1 }' progress_lines.txt
check awk '{ left = $(NF - 1) + 0; last = ($2 == 20) }
           (last && left != 0) || (!last && left <= 0) { exit 1 }' progress_lines.txt

[ $fail -eq 0 ] && echo PASS || echo FAIL
exit $fail

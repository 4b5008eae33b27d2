#!/usr/bin/env bash
# Purpose: drive an FSI run from the shell, K steps at a time: each call of pakfsi continues
# from the last checkpoint (--restart), runs K steps (remeshing with meshgen and tri2quad as
# subprocesses at each of them) and writes a checkpoint; the loop ends when summary.json says
# "complete": true. The history is the same as one uninterrupted run
# (tests/verification/test_fsi_restart.sh).
# Usage: scripts/run_steps.sh DECK DIR [K] [extra pakfsi options...]
set -euo pipefail
if [ $# -lt 2 ] || [ "$1" = "--help" ]; then
  echo "usage: $0 DECK DIR [K (default 1)] [pakfsi options, e.g. --np 2]" >&2
  exit 2
fi
deck=$1; dir=$2; k=${3:-1}; shift $(( $# < 3 ? $# : 3 ))
bin=${PAKFSI_BIN:-$(cd "$(dirname "$0")/../bin" && pwd)}
"$bin/pakfsi" "$deck" --out "$dir" --steps "$k" --quiet "$@"
chunks=1
until grep -q '"complete": true' "$dir/summary.json"; do
  "$bin/pakfsi" "$deck" --out "$dir" --steps "$k" --restart --quiet "$@"
  chunks=$((chunks + 1))
done
echo "run_steps: $deck done in $chunks chunks of $k steps" >&2

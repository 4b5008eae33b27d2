#!/usr/bin/env bash
# Purpose: print make rules "OBJDIR/a.o: OBJDIR/b.o" for Fortran sources that USE modules
# defined in other sources of the same set (explicit module dependencies for the Makefile).
# Usage: fortran_deps.sh OBJDIR file1.f90 file2.f90 ...
set -eu
objdir=$1; shift
declare -A owner
for f in "$@"; do
  for mod in $(sed -n 's/^[[:space:]]*module[[:space:]]\+\([A-Za-z0-9_]\+\)[[:space:]]*$/\1/Ip' "$f" | tr 'A-Z' 'a-z'); do
    owner[$mod]=$f
  done
done
for f in "$@"; do
  obj="$objdir/$(basename "${f%.*}").o"
  for mod in $(sed -n 's/^[[:space:]]*use[[:space:]]*\(,[[:space:]]*[a-z_]*[[:space:]]*::\)\?[[:space:]]*\([A-Za-z0-9_]\+\).*/\2/Ip' "$f" | tr 'A-Z' 'a-z' | sort -u); do
    dep=${owner[$mod]:-}
    if [ -n "$dep" ] && [ "$dep" != "$f" ]; then
      echo "$obj: $objdir/$(basename "${dep%.*}").o"
    fi
  done
done

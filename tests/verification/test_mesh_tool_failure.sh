#!/usr/bin/env bash
# pakfsi-test: timeout=120
# A failing mesh tool stops a fluid or FSI run (mesh_pipeline, then fluid_mesh_builder's fatal
# path): with stand-in tools in a folder named by PAKFSI_BIN (a meshgen or tri2quad that prints
# an *ERROR line and exits with a given code, the other tool the real one), pakfsi
#  - exits 2 when the tool exited 2 (bad input), 1 when it exited 1 (docs/mesh_formats.md, exit
#    codes), for the fluid deck inputs/benchmarks/dfg_2d1.dat and the FSI deck
#    inputs/ctc_capillary.dat;
#  - prints one line "*ERROR in run_tool: <step>: <tool> failed (exit N), see <log>: <the tool's
#    *ERROR line>".
# Reference: exact codes and text. Run time: about 2 s.
set -u
root=${PAKFSI_ROOT:-$(pwd)}; bin=${PAKFSI_BIN:-$root/bin}
fail=0
check() { if "$@"; then echo "ok   $*"; else echo "FAIL $*"; fail=1; fi; }

# stand_in DIR TOOL CODE: DIR holds the real tools, with TOOL replaced by one that fails.
stand_in() {
  rm -rf "$1" && mkdir -p "$1"
  cp "$bin/meshgen" "$bin/tri2quad" "$1/"
  printf '#!/bin/sh\necho "*ERROR in %s: stand-in failure %s"\nexit %s\n' "$2" "$3" "$3" > "$1/$2"
  chmod +x "$1/$2"
}

for deck in inputs/benchmarks/dfg_2d1.dat inputs/ctc_capillary.dat; do
  for tool in meshgen tri2quad; do
    for code in 2 1; do
      stand_in tools_$tool$code $tool $code
      out=run_$(basename "$deck" .dat)_$tool$code
      rm -rf "$out"
      PAKFSI_BIN=$PWD/tools_$tool$code "$bin/pakfsi" "$root/$deck" --out "$out" --quiet 2> err.txt
      rc=$?
      check test "$rc" -eq "$code"
      check grep -q "^\*ERROR in run_tool: .*: $tool failed (exit $code), see .*mesh.log: \*ERROR in $tool: stand-in failure $code\$" err.txt
    done
  done
done
[ $fail -eq 0 ] && echo PASS || echo FAIL
exit $fail

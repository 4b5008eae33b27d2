#!/usr/bin/env bash
# --help of meshgen and tri2quad: prints a usage text (first line "usage: <tool> IN OUT ...") on
# stdout, nothing on stderr, exit code 0; and no arguments at all is a bad-input error (exit 2).
set -u
BIN="${PAKFSI_BIN:-$(cd "$(dirname "$0")/../.." && pwd)/bin}"
failed=0
check() {  # check <what> <reference> <measured>
  if [ "$2" = "$3" ]; then echo "PASS  $1 | reference: $2 | tolerance: exact | measured: $3"
  else echo "FAIL  $1 | reference: $2 | tolerance: exact | measured: $3"; failed=$((failed + 1)); fi
}
for tool in meshgen tri2quad; do
  out=$("$BIN/$tool" --help 2>err.txt); code=$?
  check "$tool --help exit code" 0 "$code"
  check "$tool --help first line" "usage: $tool" "$(printf '%s\n' "$out" | head -1 | cut -d' ' -f1-2)"
  check "$tool --help mentions the exit codes" 1 "$(printf '%s\n' "$out" | grep -c 'exit codes')"
  check "$tool --help stderr" "" "$(cat err.txt)"
  "$BIN/$tool" >/dev/null 2>err.txt; code=$?
  check "$tool without arguments exit code" 2 "$code"
  check "$tool without arguments message" 1 "$(grep -c "^\*ERROR in $tool: expected" err.txt)"
done
echo "$failed failed"
[ "$failed" -eq 0 ]

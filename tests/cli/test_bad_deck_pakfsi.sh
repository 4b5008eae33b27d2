#!/bin/bash
# pakfsi-test: timeout=120
# Command line and bad decks of the whole program bin/pakfsi (README.md, docs/deck.md).
# Reference: the documented contract. A bad deck (unknown keyword, missing parameter, open
# boundary, undefined part, non-numeric value, missing deck file) exits with code 2 and prints
# exactly one line "*ERROR in read_model: <file>:<line>: ..." on stderr naming the deck file and
# the line (a missing file has no line: the file is named), and the output folder holding an
# earlier run's results is left byte for byte unchanged (sha256 of every file and the list of
# files, before and after; tolerance: none). The same for one bad deck with --np 2 (MPI relaunch).
# Command-line errors (no deck, no --out, unknown option, --np 0, --np abc, two decks) exit 2
# with one "*ERROR in pakfsi:" line; --help and --version exit 0 and print the usage / version.
# Run time: about 3 s.
set -u
PAKFSI="${PAKFSI_BIN:?PAKFSI_BIN not set}/pakfsi"
BAD="${PAKFSI_ROOT:?PAKFSI_ROOT not set}/tests/deck/decks/bad"
GOOD="$PAKFSI_ROOT/inputs/examples/poiseuille_planar.dat"
TMP="${PAKFSI_TMP:?PAKFSI_TMP not set}"
EXIT_BAD_INPUT=2
FAILURES=0
CASES=0
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# checksum_tree DIR: one "sha256  path" line per file under DIR, sorted (the folder's fingerprint).
checksum_tree() {
    (cd "$1" && find . -type f -print0 | sort -z | xargs -0 sha256sum)
}

# record CONDITION_OK LABEL DETAIL: count and print one check.
record() {
    CASES=$((CASES + 1))
    if [ "$1" -eq 0 ]; then
        echo "  ok   $2"
    else
        echo "  FAIL $2: $3"
        FAILURES=$((FAILURES + 1))
    fi
}

# expect_bad_deck DECK EXPECTED [EXTRA_ARGS...]: pakfsi DECK --out results must exit 2 with one
# *ERROR in read_model line containing EXPECTED, and leave the folder results unchanged.
expect_bad_deck() {
    local deck="$1" expected="$2" rc nerr err
    shift 2
    echo "check: pakfsi $(basename "$deck") $* -> exit 2, one *ERROR line containing '$expected', results/ unchanged"
    "$PAKFSI" "$deck" --out "$TMP/results" "$@" >"$TMP/stdout.txt" 2>"$TMP/stderr.txt"
    rc=$?
    nerr=$(grep -c '^\*ERROR' "$TMP/stderr.txt")
    err=$(grep '^\*ERROR' "$TMP/stderr.txt" | head -1)
    echo "  measured: exit $rc, $nerr *ERROR line(s): $err"
    [ "$rc" -eq "$EXIT_BAD_INPUT" ]; record $? "exit code 2" "exit $rc"
    [ "$nerr" -eq 1 ] && [[ "$err" == "*ERROR in read_model: "*"$expected"* ]]
    record $? "one *ERROR in read_model line naming file and line" "$(cat "$TMP/stderr.txt")"
    checksum_tree "$TMP/results" >"$TMP/after.sha"
    cmp -s "$TMP/before.sha" "$TMP/after.sha"; record $? "earlier results unchanged" \
        "$(diff "$TMP/before.sha" "$TMP/after.sha")"
}

# expect_cli RC PATTERN ARGS...: pakfsi ARGS must exit RC; its stdout+stderr must match the
# extended regular expression PATTERN; for RC 2 exactly one *ERROR in pakfsi line.
expect_cli() {
    local want="$1" pattern="$2" rc nerr
    shift 2
    echo "check: pakfsi $* -> exit $want, output matching /$pattern/"
    "$PAKFSI" "$@" >"$TMP/stdout.txt" 2>"$TMP/stderr.txt"
    rc=$?
    nerr=$(grep -c '^\*ERROR in pakfsi: ' "$TMP/stderr.txt")
    echo "  measured: exit $rc, output: $(cat "$TMP/stdout.txt" "$TMP/stderr.txt" | head -c 160 | tr '\n' ' ')"
    [ "$rc" -eq "$want" ]; record $? "exit code $want" "exit $rc"
    cat "$TMP/stdout.txt" "$TMP/stderr.txt" | grep -Eq -- "$pattern"
    record $? "output matches" "$(cat "$TMP/stdout.txt" "$TMP/stderr.txt")"
    if [ "$want" -eq "$EXIT_BAD_INPUT" ]; then
        [ "$nerr" -eq 1 ]; record $? "one *ERROR in pakfsi line" "$nerr lines"
    fi
}

cd "$TMP" || exit 1
echo "setup: a good run into results/ (the earlier results that bad runs must not touch)"
"$PAKFSI" "$GOOD" --out "$TMP/results" --quiet || { echo "FAIL: the good deck did not run"; exit 1; }
checksum_tree "$TMP/results" >"$TMP/before.sha"
[ -s "$TMP/results/summary.json" ] && [ -s "$TMP/results/results.h5" ]
record $? "earlier run wrote summary.json and results.h5" "$(ls "$TMP/results")"

expect_bad_deck "$BAD/unknown_keyword.dat" "unknown_keyword.dat:2: unknown keyword *FLIUD"
expect_bad_deck "$BAD/missing_parameter.dat" "missing_parameter.dat:2: *FLUID: parameter VISCOSITY is required"
expect_bad_deck "$BAD/open_boundary.dat" "open_boundary.dat:12: *POLYLINE: the piece starts at"
expect_bad_deck "$BAD/undefined_part.dat" "undefined_part.dat:16: *VELOCITY: PART=inlte is not a part"
expect_bad_deck "$BAD/not_a_number.dat" "not_a_number.dat:15: *MESH: SIZE=abc is not a number"
expect_bad_deck "$TMP/no_such_deck.dat" "no_such_deck.dat: cannot open the deck file"
expect_bad_deck "$BAD/undefined_part.dat" "undefined_part.dat:16: *VELOCITY: PART=inlte is not a part" --np 2

expect_cli 2 'no deck given'
expect_cli 2 'no output folder given' "$GOOD"
expect_cli 2 'unknown option --bogus' "$GOOD" --out "$TMP/x" --bogus
expect_cli 2 '--np needs a positive integer, got 0' "$GOOD" --out "$TMP/x" --np 0
expect_cli 2 '--np needs a positive integer, got abc' "$GOOD" --out "$TMP/x" --np abc
expect_cli 2 'more than one deck given' "$GOOD" "$GOOD" --out "$TMP/x"
expect_cli 0 '^usage: pakfsi DECK --out DIR' --help
expect_cli 0 '^pakfsi [0-9]+\.[0-9]+' --version
[ ! -e "$TMP/x" ]; record $? "no output folder created by rejected command lines" "$TMP/x exists"

echo "$((CASES - FAILURES)) of $CASES checks passed"
if [ "$FAILURES" -eq 0 ]; then echo PASS; exit 0; fi
echo FAIL
exit 1

# Shared by the tests/deck/test_deck_bad_*.sh scripts (sourced, not a test itself).
# expect_deck_error DECK EXPECTED: run deck_dump on DECK and check that it exits with code 2 (bad
# input), prints exactly one "*ERROR in read_model: " line on stderr, and that this line contains
# EXPECTED (which names the file, the line and the card). Counts failures in DECK_FAILURES.
DECK_DUMP="${PAKFSI_BUILD:?PAKFSI_BUILD not set}/tests/deck_dump"
BAD="${PAKFSI_ROOT:?PAKFSI_ROOT not set}/tests/deck/decks/bad"
DECK_FAILURES=0
DECK_CASES=0
[ -x "$DECK_DUMP" ] || { echo "FAIL: $DECK_DUMP is not built"; exit 1; }

expect_deck_error() {
    local deck="$1" expected="$2" out err rc nerr
    DECK_CASES=$((DECK_CASES + 1))
    out=$("$DECK_DUMP" "$deck" 2>"$PAKFSI_TMP/stderr.txt")
    rc=$?
    err=$(cat "$PAKFSI_TMP/stderr.txt")
    nerr=$(grep -c '^\*ERROR in read_model: ' "$PAKFSI_TMP/stderr.txt")
    echo "check: $(basename "$deck"): exit code 2 (reference), one *ERROR line containing: $expected"
    echo "  measured: exit $rc, stderr: $err"
    if [ "$rc" -ne 2 ] || [ "$nerr" -ne 1 ] || [[ "$err" != *"$expected"* ]] || [ -n "$out" ]; then
        echo "  FAIL"
        DECK_FAILURES=$((DECK_FAILURES + 1))
    else
        echo "  ok"
    fi
}

finish_deck_checks() {
    echo "$((DECK_CASES - DECK_FAILURES)) of $DECK_CASES bad-deck checks passed"
    [ "$DECK_FAILURES" -eq 0 ]
}

#!/bin/bash
# pakfsi-test: timeout=60
# Bad decks, syntax and values: missing file, unknown keyword, unknown / missing / non-numeric
# parameter, bad data lines, bad units, bad names, repeated or conflicting cards. Each must stop
# read_model with exit code 2 and one error line naming the file, the line and the card.
. "$PAKFSI_ROOT/tests/deck/bad_deck_lib.sh"
cd "$BAD" || exit 1
expect_deck_error no_such_deck.dat "no_such_deck.dat: cannot open the deck file"
expect_deck_error unknown_keyword.dat "unknown_keyword.dat:2: unknown keyword *FLIUD (known: *HEADING"
expect_deck_error unknown_parameter.dat "unknown_parameter.dat:15: *MESH: unknown parameter SIZ (known: SIZE, MIN_ANGLE, SNAP, SOLID_GROWTH)"
expect_deck_error missing_parameter.dat "missing_parameter.dat:2: *FLUID: parameter VISCOSITY is required"
expect_deck_error not_a_number.dat "not_a_number.dat:15: *MESH: SIZE=abc is not a number"
expect_deck_error bad_data_count.dat "bad_data_count.dat:5: *POLYLINE: data line: expected 2 values"
expect_deck_error bad_data_number.dat "bad_data_number.dat:11: *POLYLINE: data line: '1x' is not a number"
expect_deck_error data_before_card.dat "data_before_card.dat:2: data line before the first keyword card"
expect_deck_error bad_units.dat "bad_units.dat:2: *UNITS: LENGTH=FT is not one of M, MM, UM"
expect_deck_error two_units.dat "two_units.dat:21: *UNITS: the card may appear only once (first at line 2)"
expect_deck_error bad_name.dat "bad_name.dat:9: *POLYLINE: PART=top-wall is not a valid name"
expect_deck_error steady_and_transient.dat "steady_and_transient.dat:21: *TRANSIENT: *STEADY is given too (line 20)"
expect_deck_error missing_mesh.dat "missing_mesh.dat: card *MESH is required"
expect_deck_error zero_radius.dat "zero_radius.dat:20: *CIRCLE: R must be > 0"
expect_deck_error arc_zero_sweep.dat "arc_zero_sweep.dat:6: *ARC: START and END must differ"
finish_deck_checks

#!/bin/bash
# pakfsi-test: timeout=60
# Bad decks, parts and boundary conditions: undefined part, part without BC, two BCs on one part,
# SYMMETRY on a slanted line and on an arc, axisymmetric axis part that is not SYMMETRY. Each must
# stop read_model with exit code 2 and one error line naming the file, the line(s) and the card.
. "$PAKFSI_ROOT/tests/deck/bad_deck_lib.sh"
cd "$BAD" || exit 1
expect_deck_error undefined_part.dat "undefined_part.dat:16: *VELOCITY: PART=inlte is not a part (parts: bottom, outlet, top, inlet)"
expect_deck_error part_without_bc.dat "part_without_bc.dat: part 'outlet' (line 6) has no boundary condition"
expect_deck_error two_bcs.dat "two_bcs.dat:20: *OUTFLOW: part 'top' already has a boundary condition (*NOSLIP, line 18)"
expect_deck_error symmetry_slanted.dat "symmetry_slanted.dat:18: *SYMMETRY: part 'top' is not a straight line parallel to the x or the y axis"
expect_deck_error symmetry_arc.dat "symmetry_arc.dat:15: *SYMMETRY: part 'outlet' is not a straight line"
expect_deck_error axis_not_symmetry.dat "axis_not_symmetry.dat:19: *NOSLIP: part 'bottom' lies on the axis y = 0 of an axisymmetric model"
finish_deck_checks

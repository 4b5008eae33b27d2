#!/bin/bash
# pakfsi-test: timeout=60
# Good solid decks read by read_model must dump the deck's values in SI:
#  decks/solid_beam_um.dat (solid only, LENGTH=UM, PRESSURE=CMH2O): lengths x 1e-6 m, E, TY and
#    P x 98.0665 Pa (1 cmH2O), DENSITY and GY unconverted, SVK defaults to DISPLACEMENT,
#    LOAD_STEPS=10, names case-insensitive;
#  decks/solid_cell_axi.dat (axisymmetric solid only, cards in reverse order): INCOMPRESSIBLE sets
#    NU = 0.5, NEOHOOKE defaults to MEAN_DILATATION, SCHEME=TRAPEZOIDAL, a track on the contour;
#  decks/solid_fsi.dat (fluid + solid): the fluid model is read as before, the disk takes the
#    defaults CONTOUR=32, LAYERS=4;
#  decks/solid_mooney_ellipse.dat (LENGTH=UM, PRESSURE=CMH2O): MOONEY_RIVLIN with C01 x 98.0665
#    Pa, defaults to MEAN_DILATATION, an elliptic *DISK with RY x 1e-6 m, a track inside it.
# Relative tolerance 1e-12 (the only error is the rounding of the unit conversion).
DUMP="${PAKFSI_BUILD:?}/tests/deck_dump"
DECKS="${PAKFSI_ROOT:?}/tests/deck/decks"
for deck in solid_beam_um solid_cell_axi solid_fsi solid_mooney_ellipse; do
    "$DUMP" "$DECKS/$deck.dat" > "$deck.txt" || { echo "FAIL: $deck.dat exit $?"; exit 1; }
done
exec /usr/bin/python3 - <<'PYEOF'
import os, sys
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.environ["PAKFSI_ROOT"], "tests", "deck"))
from dump_checks import DumpChecks
RTOL = 1e-12
CMH2O = 98.0665      # Pa per cmH2O (conventional)
UM = 1e-6            # m per micrometre
checks = DumpChecks(RTOL)
check, check_number = checks.check, checks.check_number
dumps = {name: open(name + ".txt").read().splitlines()
         for name in ("solid_beam_um", "solid_cell_axi", "solid_fsi", "solid_mooney_ellipse")}

def line(deck, start):
    """The first line of a dump that starts with `start`."""
    for text in dumps[deck]:
        if text.startswith(start):
            return text
    raise SystemExit(f"FAIL: no line '{start}' in the dump of {deck}")

def number(deck, start, field, index=0):
    """The index-th number after 'field=' on the line starting with start."""
    return float(line(deck, start).split(field + "=", 1)[1].split()[index])

def word(deck, start, field):
    return line(deck, start).split(field + "=", 1)[1].split()[0]

b = "solid_beam_um"
check("beam: solids / tracks", (line(b, "solids "), line(b, "tracks ")), ("solids 1", "tracks 1"))
check("beam: name lower case, SVK, default DISPLACEMENT",
      (line(b, "solid 1 ").split()[2], word(b, "solid 1 beam", "material"),
       word(b, "solid 1 beam", "formulation")), ("beam", "svk", "displacement"))
check_number("beam: DENSITY [kg/m^3] (not converted)", number(b, "solid 1 beam", "density"), 1000.0)
check_number("beam: E [Pa] = 2000 cmH2O", number(b, "solid 1 beam", "E"), 2000 * CMH2O)
check_number("beam: NU", number(b, "solid 1 beam", "nu"), 0.3)
check_number("beam: GY [m/s^2] (not converted)", number(b, "solid 1 beam", "gravity", 1), -9.81)
check_number("beam: Y0 [m] = -5 um", number(b, "solid 1 shape=rectangle", "corner0", 1), -5 * UM)
check_number("beam: X1 [m] = 100 um", number(b, "solid 1 shape=rectangle", "corner1"), 100 * UM)
check("beam: NX, NY", (word(b, "solid 1 shape", "nx"), word(b, "solid 1 shape", "ny")), ("20", "2"))
check("beam: clamped edges", line(b, "solid 1 clamped"), "solid 1 clamped left")
check("beam: load edges", (word(b, "solid 1 load 1", "edge"), word(b, "solid 1 load 2", "edge")),
      ("right", "top"))
check_number("beam: TY [Pa] = -0.5 cmH2O", number(b, "solid 1 load 1", "traction", 1), -0.5 * CMH2O)
check_number("beam: RAMP [s] (not converted)", number(b, "solid 1 load 1", "ramp"), 0.1)
check_number("beam: P [Pa] = 1.5 cmH2O", number(b, "solid 1 load 2", "pressure"), 1.5 * CMH2O)
check_number("beam: track tip x [m] = 100 um", float(line(b, "track 1 tip").split()[4]), 100 * UM)
check("beam: LOAD_STEPS, default scheme EULER (1)", line(b, "solid_time"),
      "solid_time load_steps=10 scheme=1")
check("beam: no fluid pieces, no parts", (line(b, "pieces"), line(b, "parts")), ("pieces 0", "parts 0"))

c = "solid_cell_axi"
check("cell: axisymmetric geometry (1)", "geometry=1" in line(c, "flow"), True)
check("cell: viscoelastic, incompressible", (word(c, "solid 1 cell", "material"),
      word(c, "solid 1 cell", "formulation")), ("viscoelastic", "incompressible"))
check_number("cell: NU set by INCOMPRESSIBLE", number(c, "solid 1 cell", "nu"), 0.5)
check_number("cell: ETA [Pa s]", number(c, "solid 1 cell", "eta"), 0.1)
check_number("cell: R [m] = 8 um", number(c, "solid 1 shape=disk", "radius"), 8 * UM)
check_number("cell: CX [m] = 10 um", number(c, "solid 1 shape=disk", "center"), 10 * UM)
check("cell: CY exactly 0", number(c, "solid 1 shape=disk", "center", 1), 0.0)
check("cell: CONTOUR, LAYERS", (word(c, "solid 1 shape", "contour"), word(c, "solid 1 shape", "layers")),
      ("64", "6"))
check_number("cell: P [Pa] (PRESSURE=PA)", number(c, "solid 1 load 1", "pressure"), 50.0)
check("cell: pad defaults to MEAN_DILATATION", word(c, "solid 2 pad", "formulation"), "mean_dilatation")
check("cell: pad clamped top", line(c, "solid 2 clamped"), "solid 2 clamped top")
check_number("cell: pad Y0 [m] = 12 um", number(c, "solid 2 shape=rectangle", "corner0", 1), 12 * UM)
check("cell: tracks on the cell", [l.split()[2] + " " + l.split()[3] for l in dumps[c] if l.startswith("track ")],
      ["centre solid=cell", "pole solid=cell"])
check_number("cell: track pole y [m] = 8 um", float(line(c, "track 2 pole").split()[5]), 8 * UM)
check("cell: SCHEME=TRAPEZOIDAL (2)", line(c, "solid_time"), "solid_time load_steps=1 scheme=2")
check("cell: transient", line(c, "time steady"), "time steady=F dt=1.000000000E-003 end=1.000000000E-001 output_every=1")

f = "solid_fsi"
check("fsi: parts and pieces read", (line(f, "parts"), line(f, "pieces"), line(f, "obstacles")),
      ("parts 4", "pieces 4", "obstacles 1"))
check("fsi: default NEOHOOKE, MEAN_DILATATION", (word(f, "solid 1 disk", "material"),
      word(f, "solid 1 disk", "formulation")), ("neohooke", "mean_dilatation"))
check("fsi: default CONTOUR=32, LAYERS=4", (word(f, "solid 1 shape", "contour"),
      word(f, "solid 1 shape", "layers")), ("32", "4"))
check_number("fsi: fluid viscosity [Pa s]", number(f, "fluid", "viscosity"), 1e-3)
check_number("fsi: disk R [m]", number(f, "solid 1 shape=disk", "radius"), 0.2)
e = "solid_mooney_ellipse"
check("ellipse: Mooney-Rivlin, default MEAN_DILATATION", (word(e, "solid 1 cell", "material"),
      word(e, "solid 1 cell", "formulation")), ("mooney_rivlin", "mean_dilatation"))
check_number("ellipse: E [Pa] = 10 cmH2O", number(e, "solid 1 cell", "E"), 10 * CMH2O)
check_number("ellipse: C01 [Pa] = 1 cmH2O", number(e, "solid 1 law_constants", "law_constants"), 1 * CMH2O)
check_number("ellipse: R [m] = 8 um", number(e, "solid 1 shape=disk", "radius"), 8 * UM)
check_number("ellipse: RY [m] = 5 um", number(e, "solid 1 radius_y", "radius_y"), 5 * UM)
check_number("ellipse: track inside the ellipse, y [m] = 4.9 um",
             float(line(e, "track 1 top").split()[5]), 4.9 * UM)
checks.finish()
PYEOF

#!/usr/bin/env bash
# The CLI tests' shared inputs (CTest fixture "cli"), made once into $INPUTS
# with the commands the docs give: a contact table, a profile pair,
# irregularities, a track, a single wheelset's run and Vehicle 1's 20 s
# through the R 1200 m curve.
set -eu
rm -rf "$INPUTS"
mkdir -p "$INPUTS"
cd "$INPUTS"
"$FLANGE" profile standard s1002 -o s1002.prf >/dev/null
"$FLANGE" contact-table --wheel s1002 --rail 60e1 --inclination 1:40 -o table.h5 >/dev/null
"$FLANGE" pair --wheel s1002 --rail 60e1 --inclination 1:40 --gauge 1435 --back-to-back 1360 -o pair.h5 --csv pair.csv >/dev/null
"$FLANGE" irregularities --spectrum erri-high --length 1100 --step 0.25 --lmin 3 --seed 1 -o erri_high.h5 >/dev/null
"$FLANGE" track "$SRCDIR/tracks/data/samples/curve_600.toml" -o layout.h5 >/dev/null
"$FLANGE" irregularities --spectrum erri-high --length 2000 --seed 7 -o irr.h5 >/dev/null
"$FLANGE" run -q "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --set contact.table=table.h5 --set run.duration=0.3 -o res.h5 >/dev/null
"$FLANGE" run -q "$SRCDIR/runtime/scenarios/vehicle1_curve_r1200.toml" --set contact.table=table.h5 \
  --set irregularities.file=erri_high.h5 -o vehicle1_curve_r1200.h5 >/dev/null
echo "cli inputs ready in $INPUTS"

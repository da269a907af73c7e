#!/usr/bin/env bash
# flange modes, flange critical-speed and their figures: one speed, a root
# locus to HDF5, both nonlinear methods to HDF5 and CSV, refusals.
source "$(dirname "$0")/cli_lib.sh"
bogie="$SRCDIR/runtime/scenarios/bogie_stability.toml"
t="--set contact.table=$tmp/table.h5"

check modes-one 0 "$FLANGE" modes "$bogie" $t --speed 30
grep -q "modes at 30.00 m/s" "$tmp/out" && grep -q "bogie" "$tmp/out" || { echo "FAIL modes table"; cat "$tmp/out"; fails=$((fails+1)); }
check modes-json 0 "$FLANGE" modes "$bogie" $t --speed-kmh 108 --hold none --all --json
grep -q '"hold": "none"' "$tmp/out" && grep -q '"rigid": true' "$tmp/out" || { echo "FAIL modes json"; fails=$((fails+1)); }
check modes-locus 0 "$FLANGE" modes "$bogie" $t --set contact.creep_model=kalker --speeds 80:120:10 -o "$tmp/modes.h5"
grep -q "linear critical speed: 98.0" "$tmp/out" || { echo "FAIL modes locus critical speed"; cat "$tmp/out"; fails=$((fails+1)); }
check plot-modes 0 "$FLANGE" plot modes "$tmp/modes.h5" -o "$tmp/modes.png"
[ -s "$tmp/modes.png" ] || { echo "FAIL plot modes wrote nothing"; fails=$((fails+1)); }
check critical-multivariant 0 "$FLANGE" critical-speed "$bogie" $t --speeds 54,60 --duration 4 --last 1 --jobs 2 \
  -o "$tmp/mv.h5" --csv "$tmp/mv.csv"
head -1 "$tmp/mv.csv" | grep -q '^speed_m_s,amplitude_m,rms_m,stable$' || { echo "FAIL multivariant csv"; fails=$((fails+1)); }
grep -q "between 54.00 and 60.00 m/s" "$tmp/out" || { echo "FAIL multivariant bracket"; cat "$tmp/out"; fails=$((fails+1)); }
check plot-multivariant 0 "$FLANGE" plot critical-speed "$tmp/mv.h5" -o "$tmp/mv.svg"
check critical-slow 0 "$FLANGE" critical-speed "$bogie" $t --method slow-decrease --from 60 --to 50 --deceleration 1 \
  --json -o "$tmp/sd.h5"
grep -q '"found": true' "$tmp/out" || { echo "FAIL slow decrease json"; cat "$tmp/out"; fails=$((fails+1)); }
check plot-slow 0 "$FLANGE" plot critical-speed "$tmp/sd.h5" -o "$tmp/sd.png"
check modes-one-file 0 "$FLANGE" modes "$bogie" $t --speed 40 -o "$tmp/m40.h5"
check render-mode 0 "$FLANGE" render mode "$tmp/m40.h5" --mode 1 --frames 2 --width 160 --height 90 -o "$tmp/frames"
[ -s "$tmp/frames/frame_00001.png" ] || { echo "FAIL render mode frames"; fails=$((fails+1)); }
check render-mode-out-of-range 2 "$FLANGE" render mode "$tmp/m40.h5" --mode 999 -o "$tmp/noframes"
one_line_error "--mode 999: expected 1 .." render-mode-out-of-range
[ ! -e "$tmp/noframes" ] || { echo "FAIL render mode left a folder"; fails=$((fails+1)); }
check modes-help 0 "$FLANGE" modes --help
check critical-help 0 "$FLANGE" critical-speed --help

# refusals: one line, exit 2, nothing written
check modes-empty-speeds 2 "$FLANGE" modes "$bogie" $t --speeds "" -o "$tmp/no.h5"
one_line_error "--speeds" modes-empty-speeds
check modes-negative-speeds 2 "$FLANGE" modes "$bogie" $t --speeds -5:10:1 -o "$tmp/no.h5"
one_line_error "0 < FROM <= TO" modes-negative-speeds
check modes-decreasing 2 "$FLANGE" modes "$bogie" $t --speeds 10,5
one_line_error "the speeds must increase" modes-decreasing
check modes-hold 2 "$FLANGE" modes "$bogie" $t --hold lateral
one_line_error "--hold" modes-hold
check modes-two-speeds 2 "$FLANGE" modes "$bogie" $t --speed 5 --speeds 5:10:1
one_line_error "give one of" modes-two-speeds
# a coasting vehicle in a curve decelerates: with its longitudinal motion free there is no equilibrium
check modes-no-equilibrium 2 "$FLANGE" modes "$SRCDIR/runtime/scenarios/vehicle1_stability.toml" $t --speed 30 \
  --hold none --settle 0 --set track.radius=600 --set track.curve_length=500 --set track.lead_in=0 \
  --set track.transition=50 --set track.start=150 -o "$tmp/no.h5"
one_line_error "no equilibrium" modes-no-equilibrium
check critical-from-below-to 2 "$FLANGE" critical-speed "$bogie" $t --method slow-decrease --from 40 --to 60
one_line_error "expected --from above --to" critical-from-below-to
check critical-no-speeds 2 "$FLANGE" critical-speed "$bogie" $t -o "$tmp/no.h5"
one_line_error "needs one of --speeds" critical-no-speeds
check critical-derails-at-start 2 "$FLANGE" critical-speed "$bogie" $t --method slow-decrease --from 60 --to 50 \
  --kick-mm 60 -o "$tmp/no.h5"
one_line_error "derailed" critical-derails-at-start
check critical-clobber 2 "$FLANGE" critical-speed "$bogie" $t --speeds 50 -o "$bogie"
check plot-wrong-kind 2 "$FLANGE" plot modes "$tmp/mv.h5" -o "$tmp/no.png"
one_line_error "modes" plot-wrong-kind
[ ! -e "$tmp/no.h5" ] && [ ! -e "$tmp/no.png" ] || { echo "FAIL an output was left behind"; fails=$((fails+1)); }
finish

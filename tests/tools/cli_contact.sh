#!/usr/bin/env bash
# flange pair, conicity, contact-table, track and irregularities: outputs,
# published cases (EN 15302), refusals.
source "$(dirname "$0")/cli_lib.sh"

check profile-s1002 0 "$FLANGE" profile standard s1002 -o "$tmp/s1002.prf"
# contact geometry: pair, conicity (from the pair's CSV and the EN 15302 curves), tables
check pair 0 "$FLANGE" pair --wheel s1002 --rail 60e1 --inclination 1:40 --gauge 1435 --back-to-back 1360 -o "$tmp/pair.h5" --csv "$tmp/pair.csv"
head -1 "$tmp/pair.csv" | grep -q '^y_mm,dr_mm,' || { echo "FAIL pair csv header"; fails=$((fails+1)); }
check pair-json 0 "$FLANGE" pair --wheel "$tmp/s1002.prf" --rail 60e1 --json
grep -q '"contact_type": "two-point"' "$tmp/out" || { echo "FAIL pair json contact type"; fails=$((fails+1)); }
check conicity-rrd 0 "$FLANGE" conicity --rrd "$tmp/pair.csv" --csv "$tmp/con.csv"
head -1 "$tmp/con.csv" | grep -q '^amplitude_mm,tan_gamma_e' || { echo "FAIL conicity csv header"; fails=$((fails+1)); }
for k in 1 2 3 4 5 6 7 8 9; do
  check "en15302-E$k" 0 "$FLANGE" conicity --rrd "$REFDIR/en15302-rrd/case_E$k.csv" --csv "$tmp/E$k.csv"
done
for m in harmonic gauss; do check "conicity-$m" 0 "$FLANGE" conicity --wheel s1002 --rail 60e1 --method $m; done
check conicity-method 2 "$FLANGE" conicity --rrd "$tmp/pair.csv" --method klingel
one_line_error "unknown conicity method" conicity-method
printf 'y_mm,dr_mm\n0,0\n1,0.1\n1,0.2\n' >"$tmp/bad_rrd.csv"
check conicity-bad-rrd 2 "$FLANGE" conicity --rrd "$tmp/bad_rrd.csv"
one_line_error "bad_rrd.csv: columns y_mm,dr_mm: y must increase strictly" conicity-bad-rrd
printf 'y,dr\n0,0\n' >"$tmp/cols.csv"
check conicity-columns 2 "$FLANGE" conicity --rrd "$tmp/cols.csv"
one_line_error "missing column 'y_mm'" conicity-columns
mkdir "$tmp/wheels" && cp "$REFDIR"/contact-repo/*.whl "$tmp/wheels/"
check conicity-fleet 0 "$FLANGE" conicity --rail 60e1 --csv "$tmp/fleet.csv" "$tmp/wheels"
[ "$(wc -l <"$tmp/fleet.csv")" -eq 4 ] || { echo "FAIL fleet csv rows"; fails=$((fails+1)); }
check table 0 "$FLANGE" contact-table --wheel s1002 --rail 60e1 --inclination 1:40 -o "$tmp/table.h5"
check table-grid 2 "$FLANGE" contact-table --wheel s1002 --dy-min -25 -o "$tmp/table2.h5"
one_line_error "the wheel is derailed there" table-grid
[ -e "$tmp/table2.h5" ] && { echo "FAIL failed table left an output"; fails=$((fails+1)); }
check table-kind 2 "$FLANGE" contact-table --wheel 60e1 -o "$tmp/table3.h5"
one_line_error "'60e1' is a rail profile, expected a wheel" table-kind
check pair-help 0 "$FLANGE" pair --help
# rail profiles along the track: a table per profile and the rail-tables
# file, which a run reads (the left rail changes to 54E1 over 10 m)
check rail-tables 0 "$FLANGE" contact-table --wheel s1002 --inclination 1:40 --rail-at 0:60e1 --left-rail-at 0:60e1 \
  --left-rail-at 10:54e1 --dalpha-count 11 --dalpha-max 0.01 -q -o "$tmp/rails.toml"
[ -e "$tmp/rails_1.h5" ] && [ -e "$tmp/rails_2.h5" ] || { echo "FAIL rail tables missing"; fails=$((fails+1)); }
grep -q 'table = "rails_2.h5"' "$tmp/rails.toml" || { echo "FAIL rail-tables file"; fails=$((fails+1)); }
check rail-tables-run 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/rails_1.h5" \
  --set track.rail_tables="$tmp/rails.toml" --set run.duration=0.5 -o "$tmp/rails_run.h5"
check rail-tables-order 2 "$FLANGE" contact-table --wheel s1002 --rail-at 10:60e1 --rail-at 0:54e1 -o "$tmp/bad_rails.toml"
one_line_error "the stations must follow each other along the track" rail-tables-order
[ -e "$tmp/bad_rails.toml" ] && { echo "FAIL refused rail tables left an output"; fails=$((fails+1)); }
check rail-tables-out 2 "$FLANGE" contact-table --wheel s1002 --rail-at 0:60e1 -o "$tmp/rails.h5"
one_line_error "the output is the rail-tables file" rail-tables-out

# track macrogeometry
check track-s 0 "$FLANGE" track --s-curve l0=10,p11=70,s1=150,r1=300,h1=0.09,p12=60,l=10,p21=50,s2=140,r2=330,h2=0.1,p22=70 -o "$tmp/s.h5"
grep -q "balance speed V' 47.9 km/h" "$tmp/out" || { echo "FAIL track balance speed"; cat "$tmp/out"; fails=$((fails+1)); }
check track-switch 0 "$FLANGE" track --switch preset=r65-1/11,facing,left --json -o "$tmp/sw.h5"
grep -q "theoretical length 28.048 m" "$tmp/out" || { echo "FAIL switch lengths"; fails=$((fails+1)); }
check track-layout 0 "$FLANGE" track "$SRCDIR/tracks/data/samples/curve_600.toml" -o "$tmp/layout.h5"
check track-radius 2 "$FLANGE" track --curve r=-300,p1=10,s=10 -o "$tmp/neg.h5"
one_line_error "radius must be positive" track-radius
[ -e "$tmp/neg.h5" ] && { echo "FAIL failed track left an output"; fails=$((fails+1)); }
check track-cubic 2 "$FLANGE" track --curve r=300,p1=200,s=10,transition=cubic -o "$tmp/cubic.h5"
one_line_error "at most R/2" track-cubic
printf 'Track description\nN0\tX\tY\tZ\tMark\tTW\tDZ\tSide\n1\t0\t0\t1\ta\t1520\t0\tLeft\n2\t10\t0\t1\tb\t1520\t0\tLeft\n3\t5\t0.1\t1\tc\t1520\t0\tLeft\n' >"$tmp/meas.txt"
check track-measured 2 "$FLANGE" track --measured "$tmp/meas.txt" --gauge 1.52 -o "$tmp/meas.h5"
one_line_error "meas.txt:line 5: points are not monotonic" track-measured

# irregularities
check irr-erri 0 "$FLANGE" irregularities --spectrum erri-high --length 2000 --seed 7 -o "$tmp/irr.h5"
check irr-same 0 "$FLANGE" irregularities --spectrum erri-high --length 2000 --seed 7 -o "$tmp/irr2.h5"
cmp -s "$tmp/irr.h5" "$tmp/irr2.h5" || { echo "FAIL same seed, different files"; fails=$((fails+1)); }
check irr-check 0 "$FLANGE" irregularities check "$tmp/irr.h5"
check irr-fft 0 "$FLANGE" irregularities --spectrum fra-5 --method fft --length 3000 --lmin 2 --lmax 120 -o "$tmp/fra.h5"
check irr-fft-check 0 "$FLANGE" irregularities check "$tmp/fra.h5"
check irr-det 0 "$FLANGE" irregularities --deterministic hump:L=20,H=0.015,x0=50,dx=5,n=2 --deterministic lateral:L=20,H=0.01,x0=150 --length 300 -o "$tmp/det.h5"
check irr-export 0 "$FLANGE" irregularities export "$tmp/irr.h5" --way "$tmp/irrway" --text "$tmp/irrtxt"
[ "$(stat -c %s "$tmp/irrway_Z_Left.way")" -eq $((20001 * 4)) ] || { echo "FAIL .way size"; fails=$((fails+1)); }
check irr-import 0 "$FLANGE" irregularities import --way "$tmp"/irrway_Z_Left.way "$tmp"/irrway_Z_Right.way "$tmp"/irrway_Y_Left.way "$tmp"/irrway_Y_Right.way -o "$tmp/back.h5"
check irr-import-text 0 "$FLANGE" irregularities import --text "$tmp"/irrtxt_Z_Left.txt "$tmp"/irrtxt_Z_Right.txt "$tmp"/irrtxt_Y_Left.txt "$tmp"/irrtxt_Y_Right.txt -o "$tmp/back2.h5"
printf '12345' >"$tmp/bad.way"
check irr-bad-way 2 "$FLANGE" irregularities import --way "$tmp/bad.way" "$tmp/bad.way" "$tmp/bad.way" "$tmp/bad.way" -o "$tmp/bad.h5"
one_line_error "bad.way: size 5 bytes is not a multiple of 4" irr-bad-way
# the four channels of a track, sampled alike: .way files of different lengths are refused
head -c 400 "$tmp/irrway_Y_Right.way" >"$tmp/short.way"
check irr-way-lengths 2 "$FLANGE" irregularities import --way "$tmp"/irrway_Z_Left.way "$tmp"/irrway_Z_Right.way "$tmp"/irrway_Y_Left.way "$tmp/short.way" -o "$tmp/bad.h5"
one_line_error "short.way: 100 values, but" irr-way-lengths
check irr-spectrum 2 "$FLANGE" irregularities --spectrum fra-9 -o "$tmp/x.h5"
one_line_error "unknown spectrum 'fra-9'" irr-spectrum
check irr-band 2 "$FLANGE" irregularities --spectrum erri-low --lmin 50 --lmax 20 -o "$tmp/x.h5"
one_line_error "Lmin must be smaller than Lmax" irr-band
check irr-help 0 "$FLANGE" irregularities --help

finish

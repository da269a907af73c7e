#!/usr/bin/env bash
# Tests for tools/: `flange` front door behaviour — help and version, exit
# codes, one-line errors naming the file and line, atomic outputs, --json.
# Env: FLANGE (binary), REFDIR (reference data), SRCDIR (project).
set -u
fails=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() {  # check NAME EXPECTED_RC CMD...
  local name=$1 want=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then
    echo "FAIL $name: exit $rc, expected $want"; cat "$tmp/err"; fails=$((fails+1))
  fi
}
one_line_error() {  # the last command wrote exactly one line to stderr containing $1
  local n; n=$(wc -l <"$tmp/err")
  if [ "$n" -ne 1 ] || ! grep -qF -- "$1" "$tmp/err"; then
    echo "FAIL $2: stderr should be one line containing '$1':"; cat "$tmp/err"; fails=$((fails+1))
  fi
}

check version 0 "$FLANGE" --version
grep -q '^flange [0-9]' "$tmp/out" || { echo "FAIL version text"; fails=$((fails+1)); }
check help 0 "$FLANGE" --help
for c in list standard generate-rail build import info; do
  check "help-$c" 0 "$FLANGE" profile "$c" --help
  grep -qi 'usage' "$tmp/out" || { echo "FAIL help-$c has no usage"; fails=$((fails+1)); }
done
check no-command 2 "$FLANGE"

# standard profiles, JSON summary
check standard 0 "$FLANGE" profile standard s1002 -o "$tmp/s1002.prf" --json
grep -q '"sd_mm": 32.5' "$tmp/out" || grep -q '"sd_mm": 32.49' "$tmp/out" || { echo "FAIL standard json Sd"; cat "$tmp/out"; fails=$((fails+1)); }
check unknown-standard 2 "$FLANGE" profile standard r99
one_line_error "unknown standard profile 'r99'" unknown-standard

# bad input: truncated, text in a number column, unknown variant, NaN, descending y
head -n 200 "$REFDIR/contact-repo/MBench_UIC60_v3.ban" >"$tmp/cut.ban"
check truncated 2 "$FLANGE" profile import "$tmp/cut.ban" -o "$tmp/cut.prf"
one_line_error "truncated: XYPoints=495" truncated
head -c 3000 "$REFDIR/contact-repo/MBench_UIC60_v3.ban" >"$tmp/cut2.ban"
check truncated-mid-row 2 "$FLANGE" profile import "$tmp/cut2.ban"
one_line_error "cut2.ban:line 116: missing column 2" truncated-mid-row
[ -e "$tmp/cut.prf" ] && { echo "FAIL truncated left an output"; fails=$((fails+1)); }
sed '10s/15.59/1x.59/' "$REFDIR/contact-repo/avg_wheel.whl" >"$tmp/text.whl"
check text-column 2 "$FLANGE" profile import "$tmp/text.whl"
one_line_error "text.whl:line 10: '1x.59' in column 2" text-column
printf 'WHEELTRACE 1\nx\n\n1 2\n' >"$tmp/variant.whl"
check variant 2 "$FLANGE" profile import "$tmp/variant.whl"
one_line_error "unknown MiniProf wheel variant" variant
printf '# kind: rail\n0 0\n1 nan\n2 0\n3 0\n' >"$tmp/nan.prf"
check nan 2 "$FLANGE" profile info "$tmp/nan.prf"
one_line_error "nan.prf:line 3: non-finite" nan
printf '# kind: rail\n0 0\n2 0\n1 0\n3 0\n' >"$tmp/desc.prf"
check descending 2 "$FLANGE" profile info "$tmp/desc.prf"
one_line_error "desc.prf:line 4: y = 1 does not increase" descending
check missing-file 2 "$FLANGE" profile info "$tmp/none.prf"
# two swapped rows drop one point, named, not the rest of the profile
awk 'NR==60{a=$0; next} NR==61{print; print a; next} {print}' "$REFDIR/contact-repo/avg_wheel.whl" >"$tmp/swap.whl"
check swapped-rows 0 "$FLANGE" profile import "$tmp/swap.whl" -o "$tmp/swap.prf"
grep -q "y: -69.700 .. 68.450 mm" "$tmp/out" || { echo "FAIL swapped-rows lost part of the profile"; cat "$tmp/out"; fails=$((fails+1)); }
grep -q "^# dropped_out_of_order_points: 1 (lines 60)" "$tmp/swap.prf" || { echo "FAIL swapped-rows not recorded"; fails=$((fails+1)); }
# an output that is an input is refused before work, the input untouched
cp "$tmp/swap.prf" "$tmp/swap_before.prf"
check import-clobber 2 "$FLANGE" profile import "$tmp/swap.prf" -o "$tmp/swap.prf"
one_line_error "is an input of this command too" import-clobber
cmp -s "$tmp/swap.prf" "$tmp/swap_before.prf" || { echo "FAIL import-clobber changed its input"; fails=$((fails+1)); }

# an existing output is not replaced by a failed run
cp "$tmp/s1002.prf" "$tmp/keep.prf"
check keep-output 2 "$FLANGE" profile import "$tmp/cut.ban" -o "$tmp/keep.prf"
cmp -s "$tmp/s1002.prf" "$tmp/keep.prf" || { echo "FAIL failed import changed its output"; fails=$((fails+1)); }

# a fleet: several files into a folder, every .mpt profile
mkdir "$tmp/fleet"
check fleet 0 "$FLANGE" profile import --index all "$REFDIR"/contact-repo/*.whl "$REFDIR/contact-repo/SNX00500.mpt" --out-dir "$tmp/fleet" --json
[ "$(ls "$tmp/fleet" | wc -l)" -eq 5 ] || { echo "FAIL fleet wrote $(ls "$tmp/fleet" | wc -l) files, expected 5"; fails=$((fails+1)); }
check fleet-o 2 "$FLANGE" profile import "$REFDIR"/contact-repo/*.whl -o "$tmp/one.prf"
one_line_error "use --out-dir" fleet-o

# generator and builder
check generate 0 "$FLANGE" profile generate-rail --flank-angle 1:20 -o "$tmp/g.prf"
check generate-bad 2 "$FLANGE" profile generate-rail --head-height 5
check build 0 "$FLANGE" profile build "$SRCDIR/profiles/data/samples/flange_wheel.toml" -o "$tmp/b.prf"
printf 'kind = "wheel"\npoints = [[0, 0], [1]]\n' >"$tmp/bad.toml"
check build-bad 2 "$FLANGE" profile build "$tmp/bad.toml"
one_line_error "points[1]" build-bad

# written files read back
check info-all 0 "$FLANGE" profile info "$tmp/s1002.prf" "$tmp/g.prf" "$tmp/b.prf" "$tmp"/fleet/*.prf --json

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
check irr-spectrum 2 "$FLANGE" irregularities --spectrum fra-9 -o "$tmp/x.h5"
one_line_error "unknown spectrum 'fra-9'" irr-spectrum
check irr-band 2 "$FLANGE" irregularities --spectrum erri-low --lmin 50 --lmax 20 -o "$tmp/x.h5"
one_line_error "Lmin must be smaller than Lmax" irr-band
check irr-help 0 "$FLANGE" irregularities --help

# runtime: a short run on the table made above, and its errors
check run 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --set contact.table="$tmp/table.h5" --set run.duration=0.3 -o "$tmp/res.h5"
grep -q "completed after 0.300 s" "$tmp/out" || { echo "FAIL run summary"; cat "$tmp/out"; fails=$((fails+1)); }
check simplified-table 0 "$FLANGE" simplified-table --lambda 0.05 --y-star 6.5 -o "$tmp/simplified.h5"
check run-simplified 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --set contact.table="$tmp/simplified.h5" --set run.duration=0.5 -o "$tmp/simplified_run.h5"
check simplified-bad 2 "$FLANGE" simplified-table --lambda 0 -o "$tmp/x_simplified.h5"
one_line_error "lambda (equivalent conicity) must lie in (0, 1)" simplified-bad
[ ! -e "$tmp/x_simplified.h5" ] || { echo "FAIL simplified-table: a refused table left a file"; fails=$((fails+1)); }
check run-bogie 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/bogie_tangent.toml" --set contact.table="$tmp/table.h5" --set run.duration=1 -o "$tmp/bogie.h5"
check run-bogie-check 0 "$FLANGE" run --check "$tmp/bogie.h5"
check run-key 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --set contact.table="$tmp/table.h5" --set run.sped=3 -o "$tmp/res2.h5"
one_line_error "unknown key run.sped" run-key
check run-table 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --set contact.table="$tmp/none.h5" -o "$tmp/res3.h5"
one_line_error "no such file" run-table
[ -e "$tmp/res2.h5" ] && { echo "FAIL failed run left an output"; fails=$((fails+1)); }
check run-vehicle 0 "$FLANGE" run -q "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/table.h5" --set run.duration=0.2 -o "$tmp/veh.h5"
for m in mueller minov polach; do
  check "run-$m" 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/table.h5" --set contact.creep_model=$m --set run.duration=0.2 -o "$tmp/veh_$m.h5"
done
check run-vehicle-key 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/table.h5" --set vehicle.mass=3 -o "$tmp/veh2.h5"
one_line_error "no parameter 'mass' to override" run-vehicle-key
# Vehicle 1 says S1002 on 60E1: the simplified table's wheel is refused before the run, unless the scenario says so
check run-vehicle-profile 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/simplified.h5" --set run.duration=0.2 -o "$tmp/veh3.h5"
one_line_error "wheel profile is 'simplified wheel" run-vehicle-profile
[ ! -e "$tmp/veh3.h5" ] || { echo "FAIL run-vehicle-profile: a refused run left a file"; fails=$((fails+1)); }

# outputs never clobber inputs; a missing output folder is refused before the run
cp "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" "$tmp/ws.toml"
cp "$tmp/ws.toml" "$tmp/ws_before.toml"
check run-clobber-scenario 2 "$FLANGE" run "$tmp/ws.toml" --set contact.table="$tmp/table.h5" -o "$tmp/ws.toml"
one_line_error "is an input of this command too" run-clobber-scenario
cmp -s "$tmp/ws.toml" "$tmp/ws_before.toml" || { echo "FAIL run-clobber-scenario: the scenario was overwritten"; fails=$((fails+1)); }
check run-clobber-table 2 "$FLANGE" run "$tmp/ws.toml" --set contact.table="$tmp/table.h5" -o "$tmp/./table.h5"
one_line_error "is an input of this command too" run-clobber-table
check run-no-folder 2 "$FLANGE" run "$tmp/ws.toml" --set contact.table="$tmp/table.h5" -o "$tmp/none/res.h5"
one_line_error "output folder $tmp/none does not exist" run-no-folder
# the duration asked is the duration run, also when the output step does not divide it
check run-odd-duration 0 "$FLANGE" run -q "$tmp/ws.toml" --set contact.table="$tmp/table.h5" --set run.duration=0.6 --set run.output_step=0.25 -o "$tmp/odd.h5"
grep -q "completed after 0.600 s" "$tmp/out" || { echo "FAIL run-odd-duration"; cat "$tmp/out"; fails=$((fails+1)); }
# booleans are read strictly: a quoted "true" is an error, not false
sed 's/^wheelset = true/wheelset = "true"/' "$SRCDIR/runtime/vehicles/free_wheelset.toml" >"$tmp/quoted.toml"
printf '[vehicle]\ntype = "file"\nfile = "quoted.toml"\n[contact]\ntable = "table.h5"\n' >"$tmp/quoted_run.toml"
check run-quoted-bool 2 "$FLANGE" run "$tmp/quoted_run.toml" -o "$tmp/quoted.h5"
one_line_error "body.wheelset must be true or false (unquoted)" run-quoted-bool
# SIGINT and SIGTERM end a run cleanly: one line, the results so far marked
# incomplete, no part files left
for sig in INT TERM; do
  "$FLANGE" run -q "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/table.h5" --set run.duration=60 \
    -o "$tmp/sig_$sig.h5" >"$tmp/out" 2>"$tmp/err" &
  pid=$!
  sleep 1.5
  kill -$sig $pid
  wait $pid
  rc=$?
  want=$([ $sig = INT ] && echo 130 || echo 143)
  [ "$rc" -eq "$want" ] || { echo "FAIL run-sig$sig: exit $rc, expected $want"; cat "$tmp/err"; fails=$((fails+1)); }
  one_line_error "interrupted at t = " "run-sig$sig"
  grep -qF "(SIG$sig)" "$tmp/err" || { echo "FAIL run-sig$sig names the signal"; fails=$((fails+1)); }
  check "run-sig$sig-results" 0 "$FLANGE" run --check "$tmp/sig_$sig.h5"
  grep -q "incomplete: the run was interrupted" "$tmp/out" || { echo "FAIL run-sig$sig: results not marked incomplete"; cat "$tmp/out"; fails=$((fails+1)); }
  ls "$tmp"/*.part-* >/dev/null 2>&1 && { echo "FAIL run-sig$sig left part files"; fails=$((fails+1)); }
done

# the issue's Vehicle 1 cases: 20 s at 50 m/s with ERRI high irregularities,
# on tangent track and through the R 1200 m curve with 150 mm cant; each
# results file passes the schema check (units, descriptions, finite values)
check erri-1100 0 "$FLANGE" irregularities --spectrum erri-high --length 1100 --step 0.25 --lmin 3 --seed 1 -o "$tmp/erri_high.h5"
for sc in vehicle1_erri_high vehicle1_curve_r1200; do
  check "$sc" 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/$sc.toml" --set contact.table="$tmp/table.h5" --set irregularities.file="$tmp/erri_high.h5" -o "$tmp/$sc.h5"
  grep -q "completed after 20.000 s" "$tmp/out" || { echo "FAIL $sc did not complete"; cat "$tmp/out"; fails=$((fails+1)); }
  check "$sc-schema" 0 "$FLANGE" run --check "$tmp/$sc.h5"
  grep -q ": ok, " "$tmp/out" || { echo "FAIL $sc schema"; fails=$((fails+1)); }
done
# report figures (issue 6's first slice): PNG, SVG, PDF; twice the same bytes
check plot-results 0 "$FLANGE" plot results "$tmp/vehicle1_curve_r1200.h5" --var wheelset1/left/Q,wheelset1/right/Q,bodies/wheelset_1/y --vs distance -o "$tmp/q.png"
check plot-results-again 0 "$FLANGE" plot results "$tmp/vehicle1_curve_r1200.h5" --var wheelset1/left/Q,wheelset1/right/Q,bodies/wheelset_1/y --vs distance -o "$tmp/q2.png"
cmp -s "$tmp/q.png" "$tmp/q2.png" || { echo "FAIL plot: the same input gave different images"; fails=$((fails+1)); }
check plot-track 0 "$FLANGE" plot track "$tmp/layout.h5" -o "$tmp/track.svg"
check plot-derailment 0 "$FLANGE" plot derailment "$tmp/vehicle1_curve_r1200.h5" --wheelset 2 --vs distance -o "$tmp/derail.png"
check plot-contact 0 "$FLANGE" plot contact "$tmp/vehicle1_curve_r1200.h5" --time 5 --wheel 1R --table "$tmp/table.h5" -o "$tmp/contact.png"
check plot-contact-time 2 "$FLANGE" plot contact "$tmp/vehicle1_curve_r1200.h5" --time 50 --wheel 1R --table "$tmp/table.h5" -o "$tmp/x.png"
one_line_error "is outside the run" plot-contact-time
check plot-contact-wheel 2 "$FLANGE" plot contact "$tmp/vehicle1_curve_r1200.h5" --time 5 --wheel 1X --table "$tmp/table.h5" -o "$tmp/x.png"
one_line_error "expected a wheelset number and L or R" plot-contact-wheel
check plot-patch 0 "$FLANGE" plot patch "$tmp/vehicle1_curve_r1200.h5" --time 5 --wheel 2L --contact tread -o "$tmp/patch.png"
grep -q "tread contact at t = 5.000 s.*adhesion [0-9]* % of the elements" "$tmp/out" || { echo "FAIL plot patch: no FASTSIM summary"; cat "$tmp/out"; fails=$((fails+1)); }
[ -s "$tmp/patch.png" ] || { echo "FAIL plot patch: no figure"; fails=$((fails+1)); }
check plot-patch-time 2 "$FLANGE" plot patch "$tmp/vehicle1_curve_r1200.h5" --time 50 -o "$tmp/x.png"
one_line_error "is outside the run" plot-patch-time
check plot-pair 0 "$FLANGE" plot pair "$tmp/pair.h5" -o "$tmp/pair.svg"
grep -q "E(y) and conicity" "$tmp/out" || { echo "FAIL plot pair: no E(y) panel"; fails=$((fails+1)); }
grep -qa "wheel_profile" "$tmp/pair.h5" || { echo "FAIL pair: the profiles are not in the pair file"; fails=$((fails+1)); }
check plot-profile 0 "$FLANGE" plot profile s1002 60e1 -o "$tmp/profiles.png"
grep -q "1 wheel and 1 rail profiles" "$tmp/out" || { echo "FAIL plot profile: summary"; fails=$((fails+1)); }
check plot-profile-bad 2 "$FLANGE" plot profile s1003 -o "$tmp/x.png"
[ ! -e "$tmp/x.png" ] || { echo "FAIL plot profile: a refused figure left a file"; fails=$((fails+1)); }
check plot-gangway 0 "$FLANGE" plot gangway "$tmp/vehicle1_curve_r1200.h5" --wheelset 1 --vs distance -o "$tmp/gangway.png"
check plot-pair-kind 2 "$FLANGE" plot pair "$tmp/vehicle1_curve_r1200.h5" -o "$tmp/x.png"
one_line_error "(expected 'pair-analysis')" plot-pair-kind
check report 0 "$FLANGE" report "$tmp/vehicle1_curve_r1200.h5" --table "$tmp/table.h5" -o "$tmp/report"
for f in index.md index.html wheel_forces_1.png derailment_4.png gangway_2.png car_body_accelerations.png contact_max_y_over_q.png patch_max_y_over_q.png; do
  [ -s "$tmp/report/$f" ] || { echo "FAIL report: no $f"; fails=$((fails+1)); }
done
grep -q "| Y/Q |" "$tmp/report/index.md" || { echo "FAIL report: no key numbers"; fails=$((fails+1)); }
grep -q "<td>Y/Q</td>" "$tmp/report/index.html" && grep -q '<img src="patch_max_y_over_q.png"' "$tmp/report/index.html" ||
  { echo "FAIL report: the HTML index lacks the key numbers or a figure"; fails=$((fails+1)); }
check report-kind 2 "$FLANGE" report "$tmp/pair.h5" -o "$tmp/report2"
one_line_error "(expected 'results')" report-kind
# a report is built beside its folder and renamed into place: a refused one
# leaves nothing, a second one replaces the first, a folder of other files
# is never replaced
check report-kind-left 2 "$FLANGE" report "$tmp/erri_high.h5" -o "$tmp/report3"
[ ! -e "$tmp/report3" ] && ! ls -d "$tmp"/report3.part-* >/dev/null 2>&1 || { echo "FAIL report-kind-left left a folder"; fails=$((fails+1)); }
check report-again 0 "$FLANGE" report "$tmp/vehicle1_curve_r1200.h5" --table "$tmp/table.h5" -o "$tmp/report"
mkdir -p "$tmp/mine" && echo keep >"$tmp/mine/notes.txt"
check report-not-a-report 2 "$FLANGE" report "$tmp/vehicle1_curve_r1200.h5" --table "$tmp/table.h5" -o "$tmp/mine"
one_line_error "exists and is not a report folder" report-not-a-report
[ -s "$tmp/mine/notes.txt" ] || { echo "FAIL report-not-a-report touched the folder"; fails=$((fails+1)); }
check plot-clobber 2 "$FLANGE" plot results "$tmp/vehicle1_curve_r1200.h5" --var speed -o "$tmp/vehicle1_curve_r1200.h5"
one_line_error "is an input of this command too" plot-clobber
# 3D snapshots (OSMesa, headless)
check render-snapshot 0 "$FLANGE" render snapshot "$tmp/vehicle1_curve_r1200.h5" --time 5 --camera bird --table "$tmp/table.h5" --width 640 --height 360 -o "$tmp/shot.png"
check render-again 0 "$FLANGE" render snapshot "$tmp/vehicle1_curve_r1200.h5" --time 5 --camera bird --table "$tmp/table.h5" --width 640 --height 360 -o "$tmp/shot2.png"
cmp -s "$tmp/shot.png" "$tmp/shot2.png" || { echo "FAIL render: the same input gave different images"; fails=$((fails+1)); }
check render-sequence 0 "$FLANGE" render sequence "$tmp/vehicle1_curve_r1200.h5" --from 1 --to 1.2 --step 0.1 --table "$tmp/table.h5" --width 320 --height 180 -o "$tmp/frames"
[ -s "$tmp/frames/frame_00002.png" ] || { echo "FAIL render: no third frame"; fails=$((fails+1)); }
check render-forces 0 "$FLANGE" render snapshot "$tmp/vehicle1_curve_r1200.h5" --time 5 --camera front --forces --exaggerate 50 --antialias 2 --table "$tmp/table.h5" --width 320 --height 180 -o "$tmp/shot_forces.png"
check render-eye 0 "$FLANGE" render snapshot "$tmp/vehicle1_curve_r1200.h5" --time 5 --body "wheelset 1" --eye -3,-2.5,1.2 --target 0,0.5,0.3 --table "$tmp/table.h5" --width 320 --height 180 -o "$tmp/shot_eye.png"
[ -s "$tmp/shot_forces.png" ] && [ -s "$tmp/shot_eye.png" ] || { echo "FAIL render: no forces or explicit-camera image"; fails=$((fails+1)); }
check render-body 2 "$FLANGE" render snapshot "$tmp/vehicle1_curve_r1200.h5" --time 5 --body tender --table "$tmp/table.h5" -o "$tmp/x.png"
one_line_error "no body 'tender'" render-body
check render-target 2 "$FLANGE" render snapshot "$tmp/vehicle1_curve_r1200.h5" --time 5 --target 0,0,1 --table "$tmp/table.h5" -o "$tmp/x.png"
one_line_error "--target needs --eye" render-target
[ ! -e "$tmp/x.png" ] || { echo "FAIL render: a refused snapshot left a file"; fails=$((fails+1)); }
check render-time 2 "$FLANGE" render snapshot "$tmp/vehicle1_curve_r1200.h5" --time 99 --table "$tmp/table.h5" -o "$tmp/x.png"
one_line_error "is outside the run" render-time
check render-kind 2 "$FLANGE" render snapshot "$tmp/pair.h5" --time 1 -o "$tmp/x.png"
one_line_error "(expected 'results')" render-kind
# a single wheelset is a one-body vehicle: it renders like any other
check render-wheelset 0 "$FLANGE" render snapshot "$tmp/res.h5" --time 0.1 --table "$tmp/table.h5" --width 160 --height 90 -o "$tmp/wheelset.png"
check plot-derailment-ws 2 "$FLANGE" plot derailment "$tmp/vehicle1_curve_r1200.h5" --wheelset 9 -o "$tmp/x.png"
one_line_error "no such wheelset" plot-derailment-ws
check plot-irr 0 "$FLANGE" plot irregularities "$tmp/erri_high.h5" -o "$tmp/irr.pdf"
check plot-irr-psd 0 "$FLANGE" plot irregularities "$tmp/irr.h5" -o "$tmp/irr_psd.png"
grep -q "and their PSD against the target" "$tmp/out" || { echo "FAIL plot: no PSD panel for a 2 km realisation"; fails=$((fails+1)); }
for f in q.png track.svg irr.pdf; do [ -s "$tmp/$f" ] || { echo "FAIL plot: no $f"; fails=$((fails+1)); }; done
check plot-missing 2 "$FLANGE" plot results "$tmp/vehicle1_curve_r1200.h5" --var wheelset9/left/Q -o "$tmp/x.png"
one_line_error "/wheelset9/left/Q: no such variable" plot-missing
check plot-kind 2 "$FLANGE" plot results "$tmp/erri_high.h5" --var s -o "$tmp/x.png"
one_line_error "(expected 'results')" plot-kind
check plot-ext 2 "$FLANGE" plot track "$tmp/layout.h5" -o "$tmp/x.bmp"
one_line_error "expected a .png, .svg or .pdf file name" plot-ext
[ -e "$tmp/x.png" ] || [ -e "$tmp/x.bmp" ] && { echo "FAIL refused plot left an output"; fails=$((fails+1)); }
check run-check-kind 2 "$FLANGE" run --check "$tmp/erri_high.h5"
one_line_error "results" run-check-kind
check run-track-key 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_curve_r1200.toml" --set contact.table="$tmp/table.h5" --set irregularities.file="$tmp/erri_high.h5" --set track.radus=600 -o "$tmp/x.h5"
one_line_error "unknown key track.radus" run-track-key
check run-irr-missing 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_erri_high.toml" --set contact.table="$tmp/table.h5" --set irregularities.file="$tmp/none.h5" -o "$tmp/x.h5"
one_line_error "no such file" run-irr-missing
check run-irr-short 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_erri_high.toml" --set contact.table="$tmp/table.h5" --set irregularities.file="$tmp/erri_high.h5" --set run.duration=40 -o "$tmp/x.h5"
one_line_error "the irregularity file covers s = 0 .. 1100 m but the run needs" run-irr-short
[ -e "$tmp/x.h5" ] && { echo "FAIL refused run left an output"; fails=$((fails+1)); }

# v = 0: Vehicle 1 settles, saves its state, and a run at speed starts from it
check run-rest 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_rest.toml" --set contact.table="$tmp/table.h5" --set run.save_state="$tmp/rest_state.h5" -o "$tmp/rest.h5"
grep -q "settled at t = " "$tmp/out" || { echo "FAIL rest run did not settle"; cat "$tmp/out"; fails=$((fails+1)); }
[ -s "$tmp/rest_state.h5" ] || { echo "FAIL no state file"; fails=$((fails+1)); }
check run-from-state 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/table.h5" --set run.initial_state="$tmp/rest_state.h5" --set run.duration=0.1 -o "$tmp/go.h5"
check run-state-kind 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/table.h5" --set run.initial_state="$tmp/erri_high.h5" -o "$tmp/x.h5"
one_line_error "(expected 'state')" run-state-kind
check run-rest-speed 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_rest.toml" --set contact.table="$tmp/table.h5" --set run.speed=3 -o "$tmp/x.h5"
one_line_error "runs at v = 0" run-rest-speed

# in-train forces (the manual's example, §1.4.2.6.4): lateral 3 kN from 50-70 m
# to 150-170 m, front positive, rear negative (change_sign)
printf '0 0\n50 0\n70 3000\n150 3000\n170 0\n180 0\n' > "$tmp/lateral.txt"
cat > "$tmp/couplers.toml" <<EOF2
[vehicle]
type = "file"
file = "$SRCDIR/runtime/vehicles/manchester_vehicle1.toml"
[contact]
table = "$tmp/table.h5"
[run]
speed = 50.0
duration = 4.0
[solver]
rtol = 1e-4
atol = 1e-7
atol_rate = 1e-4
[[coupler]]
name = "front coupler"
point = [12.5, 0.0, 1.0]
axis = "distance"
fy = "$tmp/lateral.txt"
[[coupler]]
name = "rear coupler"
point = [-12.5, 0.0, 1.0]
axis = "distance"
fy = "$tmp/lateral.txt"
change_sign = true
EOF2
check run-couplers 0 "$FLANGE" run "$tmp/couplers.toml" -o "$tmp/couplers.h5"
check run-couplers-schema 0 "$FLANGE" run --check "$tmp/couplers.h5"
sed 's/^name = "rear coupler"/name = "rear coupler"\nbody = "tender"/' "$tmp/couplers.toml" > "$tmp/couplers2.toml"
check run-coupler-body 2 "$FLANGE" run "$tmp/couplers2.toml" -o "$tmp/x.h5"
one_line_error "no body 'tender' in the vehicle" run-coupler-body
check run-coupler-set 2 "$FLANGE" run "$tmp/couplers.toml" --set coupler.body=x -o "$tmp/x.h5"
one_line_error "--set cannot reach it" run-coupler-set

# out-of-roundness: a 1 mm new flat on the front left wheel at 20 m/s
# unloads the wheel and strikes the rail (§1.4.2.7.1)
sed -e 's/^speed = 50.0/speed = 20.0/' -e 's/^duration = 4.0/duration = 0.5/' -e '/^\[\[coupler\]\]/,$d' "$tmp/couplers.toml" > "$tmp/flat.toml"
printf '[[wheel_form]]\nwheelset = 1\nside = "left"\ntype = "flat"\ndepth_mm = 1.0\nphase_deg = 60\n' >> "$tmp/flat.toml"
check run-flat 0 "$FLANGE" run "$tmp/flat.toml" -o "$tmp/flat.h5"
check run-flat-schema 0 "$FLANGE" run --check "$tmp/flat.h5"
sed 's/^type = "flat"/type = "square"/' "$tmp/flat.toml" > "$tmp/flat2.toml"
check run-flat-type 2 "$FLANGE" run "$tmp/flat2.toml" -o "$tmp/x.h5"
one_line_error "wheel_form.type: expected one of round, flat" run-flat-type

# speed profile against distance in km/h: 150 -> 180 km/h over 1000 m
check run-profile 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_speed_profile.toml" --set contact.table="$tmp/table.h5" -o "$tmp/prof.h5"
grep -q "completed after 6.000 s" "$tmp/out" || { echo "FAIL profile run"; cat "$tmp/out"; fails=$((fails+1)); }
printf '0 10\n1 x\n' > "$tmp/badprofile.txt"
check run-profile-bad 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_speed_profile.toml" --set contact.table="$tmp/table.h5" --set run.speed_profile="$tmp/badprofile.txt" -o "$tmp/x.h5"
one_line_error "badprofile.txt:line 2: field 2 ('x') is not a finite number" run-profile-bad

if [ "$fails" -ne 0 ]; then echo "$fails CLI check(s) failed"; exit 1; fi
echo "all CLI checks passed"

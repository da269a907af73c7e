#!/usr/bin/env bash
# flange comfort, flange stats and flange plot comfort on Vehicle 1's 20 s
# through the R 1200 m curve (the "cli" fixture) and on CSV records made
# here: outputs, values that must hold, refusals.
source "$(dirname "$0")/cli_lib.sh"
res="$tmp/vehicle1_curve_r1200.h5"

check comfort 0 "$FLANGE" comfort "$res" --sensor "car body centre" -o "$tmp/comfort.h5" --csv "$tmp/comfort.csv"
for k in "N_MV" "Cc_y max" "P_CT standing" "P_DE max" "Sperling Wz lateral"; do
  grep -q "$k" "$tmp/out" || { echo "FAIL comfort output lacks $k"; cat "$tmp/out"; fails=$((fails+1)); }
done
head -1 "$tmp/comfort.csv" | grep -q '^index,value,units$' || { echo "FAIL comfort csv header"; fails=$((fails+1)); }
grep -q '^nmv,' "$tmp/comfort.csv" || { echo "FAIL comfort csv nmv"; fails=$((fails+1)); }
check comfort-json 0 "$FLANGE" comfort "$res" --sensor "car body centre" --index nmv,sperling --json
grep -q '"nmv"' "$tmp/out" && ! grep -q '"pde"' "$tmp/out" || { echo "FAIL comfort json indices"; cat "$tmp/out"; fails=$((fails+1)); }
check plot-comfort 0 "$FLANGE" plot comfort "$tmp/comfort.h5" -o "$tmp/comfort.png"
[ -s "$tmp/comfort.png" ] || { echo "FAIL plot comfort wrote nothing"; fails=$((fails+1)); }
check comfort-datasets 0 "$FLANGE" comfort "$res" --x sensors/car_body_front/accelerometer_x \
  --y sensors/car_body_front/accelerometer_y --z sensors/car_body_front/accelerometer_z \
  --roll-rate bodies/car_body/roll_rate --curve 2:18 --index pct,cc
grep -q "over 2.0:18.0 s" "$tmp/out" || { echo "FAIL comfort curve window"; cat "$tmp/out"; fails=$((fails+1)); }

# a measured record as CSV: 60 s of a 1 Hz lateral sine of 0.5 m/s^2 at 200 Hz
awk 'BEGIN { print "time_s,ax_m_s2,ay_m_s2,az_m_s2"; for (i = 0; i < 12000; i++) { t = i / 200; printf "%.3f,0,%.9f,0\n", t, 0.5 * sin(2 * 3.141592653589793 * t) } }' >"$tmp/rec.csv"
check comfort-csv 0 "$FLANGE" comfort "$tmp/rec.csv" --y ay_m_s2 --index cc,sperling --json
# Cc_y of a 1 Hz sine: |Wd(1 Hz)| 0.5 / sqrt 2 with |Wd(1 Hz)| = 1.01: 0.357 m/s^2, the largest
# window a little above it from the high-pass's start (measured 0.3606)
grep -q '"max_m_s2": 0.3[56]' "$tmp/out" || { echo "FAIL comfort csv Cc value"; cat "$tmp/out"; fails=$((fails+1)); }

check stats 0 "$FLANGE" stats "$res" --var 'wheelset*/*/Y' --filter lowpass:20 --functional rms,p99.85,_4max_mean --csv "$tmp/stats.csv"
[ "$(wc -l <"$tmp/stats.csv")" -eq 9 ] || { echo "FAIL stats csv: 8 wheels expected"; cat "$tmp/stats.csv"; fails=$((fails+1)); }
head -1 "$tmp/stats.csv" | grep -q '^variable,units,rms,p99.85,_4max_mean,samples$' || { echo "FAIL stats csv header"; fails=$((fails+1)); }
check stats-window 0 "$FLANGE" stats "$res" --var wheelset1/left/Q --window 100:600 --sliding-mean 2 --json
grep -q '"samples"' "$tmp/out" || { echo "FAIL stats json"; fails=$((fails+1)); }
check stats-csv-input 0 "$FLANGE" stats "$tmp/rec.csv" --var ay_m_s2 --functional max,min,rms --json
grep -q '"rms": 0.35355' "$tmp/out" || { echo "FAIL stats of the CSV sine"; cat "$tmp/out"; fails=$((fails+1)); }
check stats-help 0 "$FLANGE" stats --help
check comfort-help 0 "$FLANGE" comfort --help

# the force elements: at the start, in the results, their dynamic factors
check forces-at-start 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/table.h5" --forces-at-start
grep -q "stage primary: 8 elements, vertical 365226.3 N (static 365226.3 N); the bodies resting on it weigh 365226.3 N" "$tmp/out" \
  || { echo "FAIL forces at start: primary stage"; cat "$tmp/out"; fails=$((fails+1)); }
grep -q "stage secondary: 6 elements, vertical 313920.0 N" "$tmp/out" || { echo "FAIL forces at start: secondary stage"; fails=$((fails+1)); }
check forces-at-start-json 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$tmp/table.h5" --forces-at-start --json
grep -q '"weight_carried_n": 313920' "$tmp/out" || { echo "FAIL forces at start json"; fails=$((fails+1)); }
# a run's summary as JSON, with the shorthands of --set run.speed_kmh / run.duration
check run-json 0 "$FLANGE" run "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --set contact.table="$tmp/table.h5" \
  --speed 108km/h --duration 0.2 --json -o "$tmp/x.h5"
grep -q '"ok": true' "$tmp/out" && grep -q '"simulated_s": 0.2' "$tmp/out" && grep -q '"start_speed_m_s": 30' "$tmp/out" \
  && grep -A1 '"max_Q_n"' "$tmp/out" | grep -q '"at": "wheelset1 \(left\|right\)"' \
  || { echo "FAIL run-json: summary"; cat "$tmp/out"; fails=$((fails+1)); }
check run-speed-twice 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --speed 30 --speed-kmh 108 \
  -o "$tmp/x2.h5"
one_line_error "--speed and --speed-kmh name the same speed" run-speed-twice
check results-check-elements 0 "$FLANGE" run --check "$res"
check stats-stages 0 "$FLANGE" stats "$res" --var 'stages/*/dynamic_factor' --functional max,min --json
grep -q '"/stages/primary/dynamic_factor"' "$tmp/out" && grep -q '"/stages/secondary/dynamic_factor"' "$tmp/out" \
  || { echo "FAIL stage dynamic factors in the results"; cat "$tmp/out"; fails=$((fails+1)); }
check stats-elements 0 "$FLANGE" stats "$res" --var 'elements/primary_wheelset_1_*/force_z' --functional mean
[ "$(grep -c primary_wheelset_1 "$tmp/out")" -eq 2 ] || { echo "FAIL element forces in the results"; cat "$tmp/out"; fails=$((fails+1)); }

# refusals: one line, exit 2
check comfort-no-sensor 2 "$FLANGE" comfort "$res" --sensor "roof"
one_line_error "no sensor 'roof' in the results (sensors: car_body_centre" comfort-no-sensor
check comfort-not-acceleration 2 "$FLANGE" comfort "$res" --y wheelset1/left/Y --index cc
one_line_error "needs m/s^2, the signal is in N" comfort-not-acceleration
awk 'BEGIN { print "time_s,ay_m_s2"; for (i = 0; i < 400; i++) printf "%.3f,0.1\n", i / 100 }' >"$tmp/short.csv"
check comfort-short 2 "$FLANGE" comfort "$tmp/short.csv" --y ay_m_s2 --index cc
one_line_error "a step of at most 0.005 s, the signal's is 0.01 s" comfort-short
awk 'BEGIN { print "time_s,ay_m_s2"; for (i = 0; i < 800; i++) printf "%.3f,0.1\n", i / 200 }' >"$tmp/brief.csv"
check comfort-brief 2 "$FLANGE" comfort "$tmp/brief.csv" --y ay_m_s2 --index cc
one_line_error "needs at least 5 s, the signal lasts 4 s" comfort-brief
awk 'BEGIN { print "distance_m,ay_m_s2"; for (i = 0; i < 2000; i++) printf "%.3f,0.1\n", i / 200 }' >"$tmp/dist.csv"
check comfort-distance 2 "$FLANGE" comfort "$tmp/dist.csv" --y ay_m_s2 --index cc
one_line_error "needs time as abscissa" comfort-distance
check comfort-index 2 "$FLANGE" comfort "$res" --sensor "car body centre" --index wz
one_line_error "unknown comfort index 'wz'" comfort-index
check comfort-pct-no-roll 2 "$FLANGE" comfort "$tmp/rec.csv" --y ay_m_s2 --index pct
one_line_error "P_CT needs the car body's roll rate" comfort-pct-no-roll
check comfort-out-is-input 2 "$FLANGE" comfort "$res" --sensor "car body centre" -o "$res"
one_line_error "vehicle1_curve_r1200.h5" comfort-out-is-input
check stats-functional 2 "$FLANGE" stats "$res" --var wheelset1/left/Y --functional median
one_line_error "unknown functional 'median'" stats-functional
check stats-no-match 2 "$FLANGE" stats "$res" --var 'wheelset9*/*/Y'
one_line_error "no dataset matches" stats-no-match
check stats-window-bad 2 "$FLANGE" stats "$res" --var wheelset1/left/Y --window 600:100
one_line_error "expected from:to with from < to" stats-window-bad
check stats-filter-bad 2 "$FLANGE" stats "$res" --var wheelset1/left/Y --filter lowpass:150
one_line_error "the cut-off must lie in (0, 0.45 fs)" stats-filter-bad
check stats-few-extremes 2 "$FLANGE" stats "$tmp/short.csv" --var ay_m_s2 --functional _3max_zero
one_line_error "separate maxima" stats-few-extremes
finish

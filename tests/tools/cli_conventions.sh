#!/usr/bin/env bash
# One convention across commands (docs/guide.md "Talking to the commands",
# docs/conventions.md "Units"): the option spellings of every command's
# help, one-line errors with "did you mean", warnings for likely unit
# mistakes, profile kinds, unit suffixes, figures drawn from another folder.
source "$(dirname "$0")/cli_lib.sh"
cd "$tmp"

# --- the help of every command and subcommand, walked from flange --help
commands=()
subcommands() { awk '/^Subcommands:/ {on = 1; next} on && !NF {on = 0} on && /^  [a-z]/ {print $1}'; }
for c in $("$FLANGE" --help | subcommands); do
  commands+=("$c")
  for sub in $("$FLANGE" "$c" --help | subcommands); do
    commands+=("$c $sub")
  done
done
[ ${#commands[@]} -ge 30 ] || { echo "FAIL help walk: only ${#commands[@]} commands found"; fails=$((fails+1)); }
# the commands that print numbers or what they wrote, each with --json
no_json_ok=" profile plot render irregularities "
for c in "${commands[@]}"; do
  # shellcheck disable=SC2086
  if ! "$FLANGE" $c --help >"$tmp/help" 2>"$tmp/err"; then
    echo "FAIL help of '$c': exit $?"; cat "$tmp/err"; fails=$((fails+1)); continue
  fi
  # an output option is -o,--output (with --out kept as the older spelling)
  if grep -qE -- '^ +(-o,)?--out[ ,]' "$tmp/help" && ! grep -qE -- '-o,--output,--out' "$tmp/help"; then
    echo "FAIL '$c': --out without -o,--output"; fails=$((fails+1))
  fi
  if grep -qE -- '^ +-o,' "$tmp/help" && ! grep -qE -- '^ +-o,--output' "$tmp/help"; then
    echo "FAIL '$c': -o is not -o,--output"; fails=$((fails+1))
  fi
  if grep -qE -- '--out-dir' "$tmp/help" && ! grep -qE -- '--output-dir,--out-dir' "$tmp/help"; then
    echo "FAIL '$c': --out-dir without --output-dir"; fails=$((fails+1))
  fi
  # the time to draw is --time everywhere
  if grep -qE -- '--at[ ,]' "$tmp/help" && grep -qE -- '--at .*time' "$tmp/help"; then
    echo "FAIL '$c': a time named --at"; fails=$((fails+1))
  fi
  case "$no_json_ok" in *" $c "*) continue ;; esac
  grep -qE -- '--json' "$tmp/help" || { echo "FAIL '$c': no --json"; fails=$((fails+1)); }
done
check scan-help 0 "$FLANGE" scan --help
grep -q "scan file" "$tmp/out" || { echo "FAIL scan --help: not the scan tool's help"; fails=$((fails+1)); }

# --- one-line errors in one form, with "did you mean"
check misspelt-option 2 "$FLANGE" pair --whel s1002
one_line_error "flange: <command line>: pair: " misspelt-option
one_line_error "did you mean --wheel for --whel?" misspelt-option
check misspelt-alias 2 "$FLANGE" pair --wheel s1002 --outt x.h5
one_line_error "did you mean --output for --outt?" misspelt-alias
check misspelt-command 2 "$FLANGE" pari
one_line_error "did you mean pair for pari?" misspelt-command
check misspelt-subcommand 2 "$FLANGE" plot reslts x.h5 -o x.png
one_line_error "did you mean results for reslts?" misspelt-subcommand
check run-misspelt 2 "$(dirname "$FLANGE")/../runtime/flange-run" --outt x
one_line_error "flange-run: <command line>: " run-misspelt
# an error in a --set value names the command line, not the file's section
check set-error 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --set contact.table=table.h5 \
  --set run.speed=abc -o "$tmp/r.h5"
one_line_error "<command line>:--set run.speed: run.speed must be a number" set-error

# --- kinds: a rail given as a wheel, an HDF5 file as a profile, a missing file
check rail-as-wheel 2 "$FLANGE" pair --wheel 60e1 --csv "$tmp/p.csv"
one_line_error "'60e1' is a rail profile, expected a wheel" rail-as-wheel
check ban-as-wheel 2 "$FLANGE" pair --wheel "$REFDIR/contact-repo/avg_HR.BAN" --csv "$tmp/p.csv"
one_line_error "is a rail profile (its MiniProf .ban" ban-as-wheel
check ban-as-wheel-table 2 "$FLANGE" contact-table --wheel "$REFDIR/contact-repo/avg_HR.BAN" -o "$tmp/t.h5"
one_line_error "is a rail profile" ban-as-wheel-table
mkdir "$tmp/fleet" && cp "$REFDIR/contact-repo/avg_HR.BAN" "$tmp/fleet/"
check ban-in-fleet 2 "$FLANGE" conicity --rail 60e1 "$tmp/fleet/avg_HR.BAN"
grep -q "avg_HR.BAN: is a rail profile" "$tmp/err" || { echo "FAIL ban-in-fleet"; cat "$tmp/err"; fails=$((fails+1)); }
check table-as-wheel 2 "$FLANGE" pair --wheel "$tmp/table.h5" --csv "$tmp/p.csv"
one_line_error "is a flange contact-table file (HDF5), not a profile" table-as-wheel
check info-of-h5 2 "$FLANGE" profile info "$tmp/table.h5"
one_line_error "is a flange contact-table file (HDF5), not a profile" info-of-h5
check missing-profile 2 "$FLANGE" pair --wheel prof/nosuch.whl --csv "$tmp/p.csv"
one_line_error "prof/nosuch.whl: no such file" missing-profile
check unknown-standard 2 "$FLANGE" pair --wheel s1003 --csv "$tmp/p.csv"
one_line_error "unknown standard profile 's1003'" unknown-standard

# --- units: suffixes give the same numbers, unit mistakes are named
check gauge-mm 0 "$FLANGE" pair --wheel s1002 --rail 60e1 --gauge 1435 --json
cp "$tmp/out" "$tmp/gauge_mm.json"
check gauge-m 0 "$FLANGE" pair --wheel s1002 --rail 60e1 --gauge 1.435m --json
cmp -s "$tmp/out" "$tmp/gauge_mm.json" || { echo "FAIL --gauge 1.435m differs from --gauge 1435"; fails=$((fails+1)); }
check gauge-unit 2 "$FLANGE" pair --wheel s1002 --rail 60e1 --gauge 1435furlong
one_line_error "unknown unit 'furlong'" gauge-unit
# a gauge in the other unit is named as such
check gauge-in-m 2 "$FLANGE" pair --wheel s1002 --rail 60e1 --gauge 1.435
one_line_error "1.435 is outside [900, 2000] mm; did you mean 1.435 m (1.435m)?" gauge-in-m
check track-gauge-in-mm 2 "$FLANGE" track --measured nosuch.txt --gauge 1435 -o "$tmp/m.h5"
one_line_error "1435 is outside [0.5, 3] m; did you mean 1435 mm (1435mm)?" track-gauge-in-mm
check gauge-absurd 2 "$FLANGE" pair --wheel s1002 --rail 60e1 --gauge 500
one_line_error "500 is outside [900, 2000] mm (see" gauge-absurd
check inclination-as-n 2 "$FLANGE" pair --wheel s1002 --rail 60e1 --inclination 40
one_line_error "did you mean 1:40?" inclination-as-n
check speed-in-kmh 0 "$FLANGE" run -q "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --set contact.table=table.h5 \
  --set run.speed=160 --duration 0.02 -o "$tmp/fast.h5"
one_line_error "warning: <command line>: --set run.speed: run.speed = 160 m/s is 576 km/h; did you mean 160 km/h = 44.4 m/s" \
  speed-in-kmh
grep -q "(160.0 km/h)\|(576.0 km/h)" "$tmp/out" || { echo "FAIL run summary: no km/h"; cat "$tmp/out"; fails=$((fails+1)); }
check wheel-load-in-kn 0 "$FLANGE" creep --table table.h5 --dy 2mm --wheel-load 80 --xi-y 1e-3
one_line_error "80 N is the weight of 8.155 kg; did you mean 80 kN (--wheel-load 80000)?" wheel-load-in-kn
check creep-dy-units 0 "$FLANGE" creep --table table.h5 --dy 0.002 --wheel-load 8e4 --xi-y 1e-3 --json
cp "$tmp/out" "$tmp/dy_m.json"
check creep-dy-mm 0 "$FLANGE" creep --table table.h5 --dy 2mm --wheel-load 8e4 --xi-y 1e-3 --json
cmp -s "$tmp/out" "$tmp/dy_m.json" || { echo "FAIL creep --dy 2mm differs from --dy 0.002"; fails=$((fails+1)); }
# the warning comes before the scenario is read (here it then fails)
check deceleration 2 "$FLANGE" critical-speed "$SRCDIR/runtime/scenarios/bogie_stability.toml" --method slow-decrease \
  --from 70 --to 40 --deceleration 0.5 --set contact.table=nosuch.h5
grep -q "warning: <command line>: --deceleration: 0.5 m/s^2 is outside the manual's 0.1-0.2 m/s^2" "$tmp/err" \
  || { echo "FAIL deceleration warning"; cat "$tmp/err"; fails=$((fails+1)); }
check modes-speed 2 "$FLANGE" modes "$SRCDIR/runtime/scenarios/vehicle1_stability.toml" --speed 160 \
  --set contact.table=nosuch.h5
grep -q "did you mean --speed-kmh 160?" "$tmp/err" || { echo "FAIL modes --speed warning"; cat "$tmp/err"; fails=$((fails+1)); }

# --- a cant ramp without smoothing is named (legal: a warning)
check ramp-warning 0 "$FLANGE" track --tangent 50 --curve r=600,h=0.1,p1=30,s=100,p2=30 -o "$tmp/ramp.h5"
one_line_error "its cant ramps have no smoothing, so the cant rate steps at each ramp end" ramp-warning
check ramp-smoothed 0 "$FLANGE" track --tangent 50 --curve r=600,h=0.1,p1=30,s=100,p2=30,smoothing=10 -o "$tmp/ramp2.h5"
[ ! -s "$tmp/err" ] || { echo "FAIL smoothed ramp warned:"; cat "$tmp/err"; fails=$((fails+1)); }

# --- --output-dir makes its folder (its parent must exist)
check output-dir 0 "$FLANGE" profile standard s1002 60e1 --output-dir "$tmp/prof/"
[ -f "$tmp/prof/s1002.prf" ] && [ -f "$tmp/prof/60e1.prf" ] || { echo "FAIL --output-dir"; fails=$((fails+1)); }
check output-dir-deep 2 "$FLANGE" profile standard s1002 60e1 --output-dir "$tmp/no/such/prof"
one_line_error "cannot make the output folder" output-dir-deep

# --- a run's figures from another folder: the results name their inputs by absolute path
mkdir "$tmp/elsewhere" "$tmp/run"
cp table.h5 "$tmp/run/"
(cd "$tmp/run" && "$FLANGE" run -q "$SRCDIR/runtime/scenarios/wheelset_tangent.toml" --set contact.table=table.h5 \
  --duration 0.1 -o res.h5 >/dev/null) || { echo "FAIL run in its folder"; fails=$((fails+1)); }
(cd "$tmp/elsewhere" && check contact-elsewhere 0 "$FLANGE" plot contact ../run/res.h5 --time 0.05 -o c.png)
[ -s "$tmp/elsewhere/c.png" ] || { echo "FAIL plot contact from another folder"; cat "$tmp/err"; fails=$((fails+1)); }
(cd "$tmp/elsewhere" && check report-elsewhere 0 "$FLANGE" report ../run/res.h5 -o rep)
grep -q "contact_max_y_over_q.png" "$tmp/elsewhere/rep/index.md" 2>/dev/null \
  || { echo "FAIL report from another folder lacks the contact figure"; ls "$tmp/elsewhere/rep"; fails=$((fails+1)); }
finish

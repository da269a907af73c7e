#!/usr/bin/env bash
# flange plot, report and render: figures of every kind, twice the same
# bytes, refusals that leave no output.
source "$(dirname "$0")/cli_lib.sh"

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
# a report killed outright leaves the folder there as it was (the new one is
# built in report.part-<pid>); the next report removes such a leftover of a
# process that is gone and says so (the dead pid: a finished subshell's)
cp -r "$tmp/report" "$tmp/report_before"
"$FLANGE" report "$tmp/vehicle1_curve_r1200.h5" --table "$tmp/table.h5" -o "$tmp/report" >/dev/null 2>&1 &
pid=$!
sleep 1
kill -KILL $pid 2>/dev/null
wait $pid 2>/dev/null
diff -r "$tmp/report" "$tmp/report_before" >/dev/null || { echo "FAIL report-killed: the folder changed"; fails=$((fails+1)); }
sh -c 'exit 0' & gone=$!
wait $gone
mkdir -p "$tmp/report.part-$gone" && touch "$tmp/report.part-$gone/a.png" "$tmp/report.part-$gone/b.png"
check report-after-kill 0 "$FLANGE" report "$tmp/vehicle1_curve_r1200.h5" --table "$tmp/table.h5" -o "$tmp/report"
grep -q "note: removed $tmp/report.part-$gone, left by a report killed outright (process $gone is gone; 2 files, unfinished)" "$tmp/out" ||
  { echo "FAIL report-after-kill does not name the leftover"; cat "$tmp/out"; fails=$((fails+1)); }
ls -d "$tmp"/report.part-* >/dev/null 2>&1 && { echo "FAIL report-after-kill left part folders"; ls -d "$tmp"/report.part-*; fails=$((fails+1)); }
[ -s "$tmp/report/index.md" ] || { echo "FAIL report-after-kill: no index"; fails=$((fails+1)); }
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

# the readers on every storage (the fixture's runs are stored by default:
# rounded to the solver's rtol, float32, deflated): every bit in float64,
# and a selection, whose missing series are named as not recorded
sel='output.variables=["wheelset1/*/Q","wheelset1/*/Y","wheelset1/*/L_over_V","sensors"]'
check run-selected 0 "$FLANGE" run -q "$SRCDIR/runtime/scenarios/vehicle1_curve_r1200.toml" --set contact.table="$tmp/table.h5" \
  --set irregularities.file="$tmp/erri_high.h5" --set run.duration=2 --set "$sel" -o "$tmp/selected.h5"
check run-whole 0 "$FLANGE" run -q "$SRCDIR/runtime/scenarios/vehicle1_curve_r1200.toml" --set contact.table="$tmp/table.h5" \
  --set irregularities.file="$tmp/erri_high.h5" --set run.duration=2 --set output.digits=0 --set output.compression=0 -o "$tmp/whole.h5"
for f in selected whole; do
  check check-$f 0 "$FLANGE" run --check "$tmp/$f.h5"
  grep -q "ok, " "$tmp/out" || { echo "FAIL --check $f: $(cat "$tmp/out")"; fails=$((fails+1)); }
  check plot-$f 0 "$FLANGE" plot results "$tmp/$f.h5" --var wheelset1/left/Q,wheelset1/right/Y -o "$tmp/plot_$f.png"
  check report-$f 0 "$FLANGE" report "$tmp/$f.h5" --table "$tmp/table.h5" -o "$tmp/report_$f"
  [ -s "$tmp/report_$f/index.md" ] || { echo "FAIL report $f: no index"; fails=$((fails+1)); }
  check stats-$f 0 "$FLANGE" stats "$tmp/$f.h5" --var wheelset1/left/Q
done
check render-whole 0 "$FLANGE" render snapshot "$tmp/whole.h5" --time 1 --table "$tmp/table.h5" --width 160 --height 90 -o "$tmp/whole.png"
check plot-contact-whole 0 "$FLANGE" plot contact "$tmp/whole.h5" --time 1 --wheel 1R --table "$tmp/table.h5" -o "$tmp/whole_contact.png"
grep -q "wheel_forces_1.png" "$tmp/report_selected/index.md" || { echo "FAIL report selected: no wheel forces"; fails=$((fails+1)); }
check plot-unrecorded 2 "$FLANGE" plot results "$tmp/selected.h5" --var wheelset1/left/safety_factor -o "$tmp/x.png"
one_line_error "not recorded (the file keeps only its selection: include wheelset1/*/Q" plot-unrecorded
check derailment-unrecorded 2 "$FLANGE" plot derailment "$tmp/selected.h5" -o "$tmp/x.png"
one_line_error "not recorded" derailment-unrecorded
check render-unrecorded 2 "$FLANGE" render snapshot "$tmp/selected.h5" --time 1 --table "$tmp/table.h5" -o "$tmp/x.png"
one_line_error "no body motions recorded" render-unrecorded
check contact-unrecorded 2 "$FLANGE" plot contact "$tmp/selected.h5" --time 1 --wheel 1R --table "$tmp/table.h5" -o "$tmp/x.png"
one_line_error "not recorded" contact-unrecorded
[ ! -e "$tmp/x.png" ] || { echo "FAIL a refused figure of a selected file left a file"; fails=$((fails+1)); }
check run-bad-pattern 2 "$FLANGE" run "$SRCDIR/runtime/scenarios/vehicle1_curve_r1200.toml" --set contact.table="$tmp/table.h5" \
  --set irregularities.file="$tmp/erri_high.h5" --set 'output.variables=["wheelset[1"]' -o "$tmp/x.h5"
one_line_error "output.variables: 'wheelset[1' has an unclosed '['" run-bad-pattern

finish

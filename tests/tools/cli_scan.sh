#!/usr/bin/env bash
# flange scan: the same summary, number for number, with one worker, two
# workers and two MPI ranks; a killed scan started again runs only the
# cases missing; a derailing case is recorded and the scan completes; the
# prepared inputs are built once per distinct set of options; bad scan
# files (and an [output] pattern that selects nothing) are refused in one
# line before any case runs.
. "$(dirname "$0")/cli_lib.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI runs as root in its container
scenario="$SRCDIR/runtime/scenarios/vehicle1_curve_r1200.toml"
# eight cases: four speeds x two rail inclinations (two contact tables); at
# 240 km/h on 1:20 rails Vehicle 1 climbs off within the first second
cat >"$tmp/scan.toml" <<TOML
scenario = "$scenario"
[set]
"run.duration" = 1.0
"track.start" = 150.0
"output.variables" = ["wheelset*/*/Y", "wheelset*/*/Q", "wheelset*/*/safety_factor", "bodies/wheelset_1/y"]
[prepare.contact_table]
wheel = "s1002"
rail = "60e1"
inclination = "1:40"
[prepare.irregularities]
spectrum = "erri-high"
length = 1100
step = 0.25
lmin = 3
[[parameter]]
key = "run.speed_kmh"
values = [120, 160, 200, 240]
[[parameter]]
key = "prepare.contact_table.inclination"
values = ["1:40", "1:20"]
[[collect]]
name = "Y_max"
variable = "wheelset*/*/Y"
[[collect]]
name = "y1_rms"
variable = "bodies/wheelset_1/y"
functional = "rms"
TOML
check scan-help 0 "$FLANGE" scan --help
grep -q "mpirun" "$tmp/out" || { echo "FAIL scan --help should show how to run under mpirun"; fails=$((fails+1)); }
check scan-dry-run 0 "$FLANGE" scan "$tmp/scan.toml" -o "$tmp/s1" --dry-run
grep -q "8 cases, 8 to run; prepared inputs: 3 (3 built now, 0 cached, used 16 times)" "$tmp/out" ||
  { echo "FAIL dry run: expected 3 prepared inputs for 16 uses:"; cat "$tmp/out"; fails=$((fails+1)); }
check scan-jobs1 0 "$FLANGE" scan "$tmp/scan.toml" -o "$tmp/s1" --jobs 1
grep -q "prepared inputs: 3 (0 built, 3 cached)" "$tmp/err" ||
  { echo "FAIL the prepared inputs should come from the folder's cache:"; cat "$tmp/err"; fails=$((fails+1)); }
[ "$(wc -l <"$tmp/s1/summary.csv")" -eq 9 ] || { echo "FAIL summary: expected a header and 8 rows"; fails=$((fails+1)); }
grep -q '^8,240,1:20,stopped at .*(derailment),0,' "$tmp/s1/summary.csv" ||
  { echo "FAIL case 8 should be recorded as derailed:"; cat "$tmp/s1/summary.csv"; fails=$((fails+1)); }
[ "$(grep -c ',completed,1,' "$tmp/s1/summary.csv")" -eq 7 ] ||
  { echo "FAIL the other 7 cases should complete"; fails=$((fails+1)); }
[ -f "$tmp/s1/summary.h5" ] && [ "$(ls "$tmp/s1/cases" | grep -c '^case_000[1-8].h5$')" -eq 8 ] ||
  { echo "FAIL expected summary.h5 and the 8 cases' results"; fails=$((fails+1)); }
check scan-jobs2 0 "$FLANGE" scan "$tmp/scan.toml" -o "$tmp/s2" --jobs 2
cmp -s "$tmp/s1/summary.csv" "$tmp/s2/summary.csv" ||
  { echo "FAIL --jobs 2 gives another summary than --jobs 1:"; diff "$tmp/s1/summary.csv" "$tmp/s2/summary.csv"; fails=$((fails+1)); }
if command -v mpirun >/dev/null 2>&1; then
  # under the sanitizers, OpenMPI's own allocations (kept until exit, many in
  # plugins it unloads, so no suppression can name them) are not leak-checked;
  # the scan's code is, by the --jobs runs above
  check scan-mpi 0 env ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" mpirun -n 2 "$FLANGE" scan "$tmp/scan.toml" -o "$tmp/s3"
  cmp -s "$tmp/s1/summary.csv" "$tmp/s3/summary.csv" ||
    { echo "FAIL mpirun -n 2 gives another summary than --jobs 1:"; diff "$tmp/s1/summary.csv" "$tmp/s3/summary.csv"; fails=$((fails+1)); }
else
  echo "SKIP scan-mpi: mpirun is not installed (Debian package openmpi-bin)"
fi
# killed after two cases, started again: only the missing cases run
setsid "$FLANGE" scan "$tmp/scan.toml" -o "$tmp/s4" --jobs 1 -q >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1200); do
  [ -f "$tmp/s4/journal.jsonl" ] && [ "$(wc -l <"$tmp/s4/journal.jsonl")" -ge 2 ] && break
  sleep 0.02
done
kill -9 -- -"$pid" 2>/dev/null
wait "$pid" 2>/dev/null
if [ -f "$tmp/s4/summary.csv" ]; then
  echo "FAIL the scan finished before it could be killed"; fails=$((fails+1))
else
  done_before=$(wc -l <"$tmp/s4/journal.jsonl")
  check scan-restart 0 "$FLANGE" scan "$tmp/scan.toml" -o "$tmp/s4" --jobs 1
  grep -q "8 cases, $((8 - done_before)) run now, $done_before from the journal" "$tmp/out" ||
    { echo "FAIL restart should run only the $((8 - done_before)) missing cases:"; cat "$tmp/out"; fails=$((fails+1)); }
  cmp -s "$tmp/s1/summary.csv" "$tmp/s4/summary.csv" ||
    { echo "FAIL the restarted scan's summary differs:"; diff "$tmp/s1/summary.csv" "$tmp/s4/summary.csv"; fails=$((fails+1)); }
  ls "$tmp/s4/cases" | grep -q 'part-' && { echo "FAIL a half-written case was left"; fails=$((fails+1)); }
fi
# the figure and the report of a scan
check plot-scan 0 "$FLANGE" plot scan "$tmp/s1" --quantity Y_max,y1_rms --x run.speed_kmh -o "$tmp/scan.png"
[ -s "$tmp/scan.png" ] || { echo "FAIL plot scan wrote no figure"; fails=$((fails+1)); }
check plot-scan-where 0 "$FLANGE" plot scan "$tmp/s1/summary.h5" --quantity max_Y --where prepare.contact_table.inclination=1:40 -o "$tmp/scan40.svg"
grep -q "4 cases against run.speed_kmh" "$tmp/out" || { echo "FAIL --where should keep 4 cases:"; cat "$tmp/out"; fails=$((fails+1)); }
check plot-scan-no-quantity 2 "$FLANGE" plot scan "$tmp/s1" --quantity Y_mx -o "$tmp/no.png"
one_line_error "no quantity 'Y_mx'" plot-scan-no-quantity
check plot-scan-text-axis 2 "$FLANGE" plot scan "$tmp/s1" --quantity Y_max --x prepare.contact_table.inclination -o "$tmp/no.png"
one_line_error "is not numeric" plot-scan-text-axis
check report-scan 0 "$FLANGE" report "$tmp/s1" -o "$tmp/scan_report"
for f in index.md index.html scan_Y_max.png case_0008/index.md; do
  [ -s "$tmp/scan_report/$f" ] || { echo "FAIL the scan report lacks $f"; fails=$((fails+1)); }
done
# the derailed case is the worst for Y and links its own run report
grep -q '^| Y_max (N), largest | .* | 8 | .*(derailment) | \[case_0008\](case_0008/index.md) |$' "$tmp/scan_report/index.md" ||
  { echo "FAIL the scan report should name case 8 the worst for Y_max:"; grep Y_max "$tmp/scan_report/index.md"; fails=$((fails+1)); }
[ ! -e "$tmp/no.png" ] || { echo "FAIL a refused plot left a figure"; fails=$((fails+1)); }
# comfort indices collected per case: the same numbers as flange comfort gives for the case's results
cat >"$tmp/comfort.toml" <<TOML
scenario = "$scenario"
[set]
"run.duration" = 6.0
"contact.table" = "$tmp/table.h5"
"irregularities.file" = "$tmp/erri_high.h5"
[[parameter]]
key = "run.speed_kmh"
values = [120, 160]
[[collect]]
name = "nmv"
comfort = "nmv"
sensor = "car_body_centre"
[[collect]]
name = "wz_y"
comfort = "sperling_lateral"
sensor = "car_body_centre"
TOML
check scan-comfort 0 "$FLANGE" scan "$tmp/comfort.toml" -o "$tmp/c" -q
check comfort-of-case 0 "$FLANGE" comfort "$tmp/c/cases/case_0002.h5" --sensor car_body_centre --index nmv,sperling --json
nmv=$(sed -n 's/.*"nmv": \([-0-9.e+]*\).*/\1/p' "$tmp/out")
wz=$(sed -n 's/.*"wz_lateral": \([-0-9.e+]*\).*/\1/p' "$tmp/out")
[ -n "$nmv" ] && [ -n "$wz" ] && grep -q "^2,160,completed,1,.*,$nmv,$wz,," "$tmp/c/summary.csv" ||
  { echo "FAIL the scan's N_MV and Wz ($nmv, $wz) should be flange comfort's:"; cat "$tmp/c/summary.csv"; fails=$((fails+1)); }
# bad scan files: refused in one line naming the file and line, before any case
bad() {  # bad NAME EXPECTED_TEXT (the scan file is $tmp/bad.toml)
  check "scan-bad-$1" 2 "$FLANGE" scan "$tmp/bad.toml" -o "$tmp/bad_$1"
  one_line_error "$2" "scan-bad-$1"
  grep -qF "bad.toml" "$tmp/err" || { echo "FAIL scan-bad-$1: the message should name the scan file"; fails=$((fails+1)); }
  [ ! -e "$tmp/bad_$1/cases/case_0001.h5" ] || { echo "FAIL scan-bad-$1: a case ran"; fails=$((fails+1)); }
}
base="scenario = \"$scenario\"
[set]
\"contact.table\" = \"$tmp/table.h5\"
\"irregularities.file\" = \"$tmp/erri_high.h5\""
printf '%s\n[[parameter]]\nkey = "run.speed_kmh"\nvalues = [100]\nvalue = 3\n' "$base" >"$tmp/bad.toml"
bad unknown-key "unknown key parameter"
printf '%s\n[[parameter]]\nkey = "run.speed_kmh"\nvalues = []\n' "$base" >"$tmp/bad.toml"
bad empty-list "the list is empty"
printf '%s\n[[parameter]]\nkey = "run.speed_kmh"\nvalues = [100, 120]\n[[parameter]]\nkey = "track.cant"\nvalues = [0.1]\nzip = "run.speed_kmh"\n' "$base" >"$tmp/bad.toml"
bad zip-lengths "zipped lists have equal lengths"
printf '%s\n[[parameter]]\nkey = "vehicle.kz9"\nvalues = [1e6]\n' "$base" >"$tmp/bad.toml"
bad no-such-vehicle-parameter "kz9"
printf '%s\n[[parameter]]\nkey = "run.speed_kmh"\nrange = [100, 50, 10]\n' "$base" >"$tmp/bad.toml"
bad empty-range "expected [from, to, step]"
printf '%s\n[[parameter]]\nkey = "run.speed_kmh"\nvalues = [100]\n[[collect]]\nname = "q"\nvariable = "wheelset1/left/Y"\nfunctional = "p101"\n' "$base" >"$tmp/bad.toml"
bad bad-functional "functional"
# what only the built model can judge, once for the first case: a series
# pattern that selects nothing would fail every case alike
printf '%s\n"output.variables" = ["wheelst*/*/Y"]\n[[parameter]]\nkey = "run.speed_kmh"\nvalues = [100, 120]\n' "$base" >"$tmp/bad.toml"
bad output-pattern "'wheelst*/*/Y' matches no series of this run"
[ -z "$(ls -A "$tmp/bad_output-pattern/cases" 2>/dev/null)" ] ||
  { echo "FAIL scan-bad-output-pattern: the check left a file in cases/"; fails=$((fails+1)); }
finish

#!/usr/bin/env bash
# flange front door and profiles: help and version, exit codes, one-line
# errors naming the file and line, atomic outputs, --json, import, build.
source "$(dirname "$0")/cli_lib.sh"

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
grep -q "^# dropped_out_of_order_points: 1 (line 60)" "$tmp/swap.prf" || { echo "FAIL swapped-rows not recorded"; fails=$((fails+1)); }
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
one_line_error "use --output-dir" fleet-o

# generator and builder
check generate 0 "$FLANGE" profile generate-rail --flank-angle 1:20 -o "$tmp/g.prf"
check generate-bad 2 "$FLANGE" profile generate-rail --head-height 5
check build 0 "$FLANGE" profile build "$SRCDIR/profiles/data/samples/flange_wheel.toml" -o "$tmp/b.prf"
printf 'kind = "wheel"\npoints = [[0, 0], [1]]\n' >"$tmp/bad.toml"
check build-bad 2 "$FLANGE" profile build "$tmp/bad.toml"
one_line_error "points[1]" build-bad

# written files read back
check info-all 0 "$FLANGE" profile info "$tmp/s1002.prf" "$tmp/g.prf" "$tmp/b.prf" "$tmp"/fleet/*.prf --json

finish

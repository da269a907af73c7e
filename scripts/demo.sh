#!/usr/bin/env bash
# The flange demo on shipped data: standard profiles, a generated rail, a
# converted MiniProf file, and their summaries. Usage: demo.sh FLANGE OUTDIR
set -euo pipefail
flange=${1:-build/tools/flange}
out=${2:-out/demo}
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out/profiles"

echo "== standard profiles (analytic definitions)"
"$flange" profile standard s1002 cone20 cone40 60e1 54e1 --out-dir "$out/profiles"

echo; echo "== generated rail (rail generator, §1.4.1.1.4): a 60E1-like head with a R200 crown"
"$flange" profile generate-rail --r1 200 --r2 80 --r3 13 --crown-width 20 --flank-angle 1:20 \
  --head-width 74.35 --head-height 37.5 --name r200-head -o "$out/profiles/r200-head.prf"

echo; echo "== converted MiniProf wheel (shipped sample)"
"$flange" profile import "$here/profiles/data/samples/worn_s1002_synthetic.whl" \
  -o "$out/profiles/worn_s1002.prf"

echo; echo "== line/arc profile (§1.4.1.1.2)"
"$flange" profile build "$here/profiles/data/samples/flange_wheel.toml" -o "$out/profiles/example-cone40.prf"

echo; echo "== wheel/rail pair: S1002 on 60E1, 1:40, gauge 1435, back-to-back 1360 (§1.4.1.1.3)"
mkdir -p "$out/contact"
"$flange" pair --wheel s1002 --rail 60e1 --inclination 1:40 --gauge 1435 --back-to-back 1360 \
  -o "$out/contact/s1002_60e1_pair.h5" --csv "$out/contact/s1002_60e1_pair.csv"

echo; echo "== equivalent conicity from the pair's dr(y) (EN 15302 integration)"
"$flange" conicity --rrd "$out/contact/s1002_60e1_pair.csv" --csv "$out/contact/s1002_60e1_conicity.csv"

echo; echo "== worn wheel against the same rail (fleet summary row)"
"$flange" conicity --rail 60e1 --inclination 1:40 --csv "$out/contact/fleet.csv" "$out/profiles/worn_s1002.prf"

echo; echo "== contact table for the runtime (§1.3.1.1.2)"
"$flange" contact-table --wheel s1002 --rail 60e1 --inclination 1:40 -o "$out/contact/s1002_60e1_table.h5"

echo; echo "== track: the S-curve of §1.2.1.2, a sample layout, the R65 1/11 switch"
mkdir -p "$out/track"
"$flange" track --s-curve l0=10,p11=70,s1=150,r1=300,h1=0.09,p12=60,l=10,p21=50,s2=140,r2=330,h2=0.1,p22=70 \
  -o "$out/track/s_curve.h5"
"$flange" track "$here/tracks/data/samples/curve_600.toml" -o "$out/track/curve_600.h5"
"$flange" track --switch preset=r65-1/11,facing,left -o "$out/track/switch_r65.h5"

echo; echo "== irregularities: ERRI high over 2 km (seeded), checked against the spectrum, exported to .way"
"$flange" irregularities --spectrum erri-high --length 2000 --step 0.1 --seed 7 -o "$out/track/erri_high.h5"
"$flange" irregularities check "$out/track/erri_high.h5"
"$flange" irregularities export "$out/track/erri_high.h5" --way "$out/track/erri_high"
"$flange" irregularities --deterministic hump:L=20,H=0.015,x0=50,dx=5,n=2 --length 300 -o "$out/track/hump.h5"

echo; echo "== runtime (first model): one wheelset released 2 mm off centre on the S1002/60E1 table, 2 s at 30 m/s"
"$flange" run "$here/runtime/scenarios/wheelset_tangent.toml" --set contact.table="$out/contact/s1002_60e1_table.h5" \
  --set run.duration=2 -o "$out/contact/wheelset_run.h5"

echo; echo "== runtime: Manchester Vehicle 1 at 50 m/s on tangent track, front wheelset 2 mm off centre, 2 s"
"$flange" run "$here/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$out/contact/s1002_60e1_table.h5" \
  -o "$out/contact/vehicle1_run.h5"

echo; echo "== runtime: Manchester Vehicle 1 at 25 m/s through the sample R 600 m curve (track file) with ERRI high irregularities, 28 s"
"$flange" irregularities --spectrum erri-high --length 1100 --step 0.25 --lmin 3 --seed 1 -o "$out/track/erri_high_1100.h5"
"$flange" run "$here/runtime/scenarios/vehicle1_erri_high.toml" --set contact.table="$out/contact/s1002_60e1_table.h5" \
  --set irregularities.file="$out/track/erri_high_1100.h5" --set track.file="$out/track/curve_600.h5" \
  --set run.speed=25 --set run.duration=28 -o "$out/contact/vehicle1_curve_600.h5"
"$flange" run --check "$out/contact/vehicle1_curve_600.h5"

echo; echo "== assessment: the start forces, ride comfort at the car body centre, statistics of the wheel forces"
"$flange" run "$here/runtime/scenarios/vehicle1_tangent.toml" --set contact.table="$out/contact/s1002_60e1_table.h5" \
  --forces-at-start
"$flange" comfort "$out/contact/vehicle1_curve_600.h5" --sensor "car body centre" -o "$out/contact/comfort_centre.h5"
"$flange" stats "$out/contact/vehicle1_curve_600.h5" --var 'wheelset*/*/Y' --filter lowpass:20 \
  --functional max,p99.85,rms

echo; echo "== one contact on its own: the S1002/60E1 tread 2 mm off centre under an 80 kN wheel, and its creep curves"
"$flange" creep --table "$out/contact/s1002_60e1_table.h5" --dy 0.002 --wheel-load 8e4 --xi-y 1e-3 --spin 0.15
"$flange" creep --table "$out/contact/s1002_60e1_table.h5" --dy 0.002 --wheel-load 8e4 --sweep xi_y=0:0.01:101 \
  -o "$out/contact/creep_curves.h5"

echo; echo "== stability: Vehicle 1's modes at 40 m/s, its root locus and linear critical speed, the bogie's nonlinear one"
"$flange" modes "$here/runtime/scenarios/vehicle1_stability.toml" --set contact.table="$out/contact/s1002_60e1_table.h5" \
  --speed 40
"$flange" modes "$here/runtime/scenarios/vehicle1_stability.toml" --set contact.table="$out/contact/s1002_60e1_table.h5" \
  --speeds 5:120:5 -o "$out/contact/vehicle1_modes.h5"
"$flange" critical-speed "$here/runtime/scenarios/bogie_stability.toml" \
  --set contact.table="$out/contact/s1002_60e1_table.h5" --speeds 50:62:2 --jobs 2 --linear \
  -o "$out/contact/bogie_critical_speed.h5" --csv "$out/contact/bogie_critical_speed.csv"

mkdir -p "$out/figures"
echo; echo "== a small scan: one wheelset at three speeds and two friction levels, 1 s each, on the local pool"
"$flange" scan "$here/scans/examples/wheelset_speeds.toml" -o "$out/scan" --jobs 2 -q
"$flange" plot scan "$out/scan" --quantity y_rms,Y_max --x run.speed_kmh -o "$out/figures/scan_speeds.png"

echo; echo "== figures: wheel forces through the curve, the track, the irregularities"
mkdir -p "$out/figures"
"$flange" plot results "$out/contact/vehicle1_curve_600.h5" --vs distance \
  --var wheelset1/left/Q,wheelset1/right/Q,wheelset1/left/Y,wheelset1/right/Y,bodies/wheelset_1/y \
  -o "$out/figures/vehicle1_curve_600_wheelset1.png"
"$flange" plot track "$out/track/curve_600.h5" -o "$out/figures/curve_600.svg"
"$flange" plot profile s1002 "$out/profiles/worn_s1002.prf" 60e1 -o "$out/figures/profiles.png"
"$flange" plot pair "$out/contact/s1002_60e1_pair.h5" -o "$out/figures/s1002_60e1_pair.png"
"$flange" plot irregularities "$out/track/erri_high_1100.h5" -o "$out/figures/erri_high_1100.pdf"
"$flange" report "$out/contact/vehicle1_curve_600.h5" --table "$out/contact/s1002_60e1_table.h5" -o "$out/report"
"$flange" render snapshot "$out/contact/vehicle1_curve_600.h5" --time 14 --camera bird \
  --table "$out/contact/s1002_60e1_table.h5" -o "$out/figures/vehicle1_curve_600_snapshot.png"
"$flange" render snapshot "$out/contact/vehicle1_curve_600.h5" --time 14 --camera front --forces --exaggerate 50 \
  --antialias 2 --table "$out/contact/s1002_60e1_table.h5" -o "$out/figures/vehicle1_curve_600_front_forces.png"
"$flange" plot comfort "$out/contact/comfort_centre.h5" -o "$out/figures/comfort_centre.png"
"$flange" plot creep "$out/contact/creep_curves.h5" --at 0.002 -o "$out/figures/creep_curves.png"
"$flange" plot modes "$out/contact/vehicle1_modes.h5" -o "$out/figures/vehicle1_root_locus.png"
"$flange" plot critical-speed "$out/contact/bogie_critical_speed.h5" -o "$out/figures/bogie_bifurcation.png"

echo; echo "== summaries of everything written"
"$flange" profile info "$out"/profiles/*.prf
echo; echo "demo outputs are in $out"

#!/usr/bin/env bash
# End-to-end CLI check of the calibration tools (ctest: gyrocompass_cli_calibration_workflow):
# simulate a 12-pose campaign -> calibrate --out -> align --calibration (vs without) ->
# allan --plot/--config-out -> bearing simulate/evaluate, with the outputs checked.
# Usage: cli_workflow.sh GYROCOMPASS_BINARY DATA_DIR
set -euo pipefail
bin=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. A multi-pose campaign with biases; calibrate it.
"$bin" simulate --out "$work/cal.kvh" --poses cal12 --hold 30 --transition 4 \
  --gyro-bias 1,-0.8,1.2 --accel-bias 2,-1.5,2.5 --seed 3 2>/dev/null
"$bin" calibrate --source "file://$work/cal.kvh" --lat 49 --out "$work/cal.yaml" >"$work/cal.txt"
grep -q "static poses: 12 found (need 6)" "$work/cal.txt" || fail "12 poses: $(cat "$work/cal.txt")"
grep -q "^calibration:" "$work/cal.yaml" || fail "no calibration file"
"$bin" calibrate --source "file://$work/cal.kvh" --lat 49 --json --method paper >"$work/cal.json"
grep -q '"method":"paper"' "$work/cal.json" || fail "json method"
grep -q '"gyro_bias_std_rad_s":\[' "$work/cal.json" || fail "json gyro_bias_std_rad_s"

# 2. North seeking of a 30 s recording with the same biases: calibrated close to the truth
#    (123.4 deg), uncalibrated degrees off.
"$bin" simulate --out "$work/run.kvh" --heading 123.4 --pitch 2 --roll -3 --duration 30 \
  --gyro-bias 1,-0.8,1.2 --accel-bias 2,-1.5,2.5 --seed 8 2>/dev/null
heading() { sed -n 's/.*"heading_deg":\([-0-9.e+]*\).*/\1/p'; }
cal=$("$bin" align --source "file://$work/run.kvh" --lat 49 --calibration "$work/cal.yaml" --json | heading)
raw=$("$bin" align --source "file://$work/run.kvh" --lat 49 --json | heading)
awk -v h="$cal" 'BEGIN { d = h - 123.4; if (d < 0) d = -d; exit !(d < 3.0) }' ||
  fail "calibrated heading $cal vs 123.4"
awk -v h="$raw" -v c="$cal" 'BEGIN { d = h - c; if (d < 0) d = -d; exit !(d > 2.0) }' ||
  fail "uncalibrated heading $raw should differ from calibrated $cal by degrees"
# Against the truth and the reported sigma: calibrated within 3 sigma, uncalibrated beyond it
# and at least 3x further from the truth.
sigma=$("$bin" align --source "file://$work/run.kvh" --lat 49 --calibration "$work/cal.yaml" --json |
  sed -n 's/.*"heading_std_deg":\([-0-9.e+]*\).*/\1/p')
awk -v c="$cal" -v r="$raw" -v s="$sigma" 'BEGIN { dc = c - 123.4; if (dc < 0) dc = -dc;
  dr = r - 123.4; if (dr < 0) dr = -dr; exit !(dc < 3 * s && dr > 3 * s && dr > 3 * dc) }' ||
  fail "calibrated $cal / uncalibrated $raw vs truth 123.4 with sigma $sigma"
# The same file through the config key bias.calibration_file.
viakey=$("$bin" align --source "file://$work/run.kvh" --lat 49 \
  --set "bias.calibration_file=$work/cal.yaml" --json | heading)
[ "$viakey" = "$cal" ] || fail "bias.calibration_file gave $viakey, --calibration $cal"

# 3. Too few poses: refused, exit 1, with found/needed.
"$bin" simulate --out "$work/few.kvh" --poses "0,0,0;90,0,180;45,90,0" --hold 20 --transition 3 \
  2>/dev/null
if "$bin" calibrate --source "file://$work/few.kvh" >"$work/few.txt" 2>"$work/few.err"; then
  fail "3 poses accepted"
fi
grep -q "calibration refused: found 3 static poses, need 6" "$work/few.err" ||
  fail "refusal text: $(cat "$work/few.err")"

# 4. Allan deviation: the configured noise back, a config with it, a plot if gnuplot exists.
"$bin" simulate --out "$work/still.kvh" --duration 300 --arw 0.02 --seed 5 2>/dev/null
"$bin" allan --source "file://$work/still.kvh" --plot "$work/adev.png" \
  --config-out "$work/noise.yaml" >"$work/allan.txt" 2>"$work/allan.err"
arw=$(sed -n 's/^  gyro_arw_deg_sqrt_h: //p' "$work/allan.txt")
awk -v a="$arw" 'BEGIN { exit !(a > 0.0194 && a < 0.0206) }' || fail "ARW $arw vs 0.02"
grep -q "gyro_arw_deg_sqrt_h: 0.0" "$work/noise.yaml" || fail "config-out"
if command -v gnuplot >/dev/null; then
  [ -s "$work/adev.png" ] || fail "no plot: $(cat "$work/allan.err")"
else
  grep -q "gnuplot not found" "$work/allan.err" || fail "no gnuplot message"
fi

# 5. Bearings: azimuth, and the simulated example campaign.
"$bin" bearing azimuth --observer 49,8 --landmark 49.1,8 | grep -q "azimuth 0.000000 deg" ||
  fail "azimuth north"
"$bin" bearing simulate --spec "$data/example_campaign_spec.csv" --out "$work/camp" \
  --calibration-hold 30 >/dev/null
"$bin" calibrate --source "file://$work/camp/calibration.kvh" --lat 49.013 \
  --out "$work/camp/cal.yaml" >/dev/null
"$bin" bearing evaluate --campaign "$work/camp/campaign.csv" --calibration "$work/camp/cal.yaml" \
  >"$work/bearing.txt"
grep -q "135 pairs of bearings to different landmarks" "$work/bearing.txt" ||
  fail "pairs: $(cat "$work/bearing.txt")"
mad=$(sed -n 's/.*mean absolute deviation \([0-9.]*\) deg.*/\1/p' "$work/bearing.txt")
awk -v m="$mad" 'BEGIN { exit !(m < 1.5) }' || fail "calibrated pair deviation $mad deg"
echo "cli workflow ok: calibrated heading $cal (sigma $sigma), uncalibrated $raw, ARW $arw, bearing MAD $mad"

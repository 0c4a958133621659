#!/usr/bin/env bash
# Reproduces the paper's Fig. 3 and Table I on simulated KVH 1750 data from a fixed seed:
# writes docs/accuracy.md (tables and text) and docs/accuracy_fig3.png (gnuplot); then the
# moving-base Monte Carlo (tests/moving_base/report.cpp: still, sway, 100 Hz quantised sway,
# one-/two-/four-position, maytag, tilt change, maneuvers; MOVING_SEEDS=50; and, on 30 seeds,
# the 1 h unaided drift and the DVL-aided survey, about 30 min more) is appended to docs/accuracy.md.
# MOVING_ONLY=1 skips the paper's part (and keeps the rest of docs/accuracy.md as it is).
# Usage: scripts/accuracy.sh            (SEEDS=50 CAMPAIGNS=5 by default; about a minute)
#        SEEDS=200 CAMPAIGNS=10 scripts/accuracy.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build_dir=${GYROCOMPASS_ACCURACY_DIR:-build-release}
seeds=${SEEDS:-50}
campaigns=${CAMPAIGNS:-5}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DGYROCOMPASS_BUILD_TESTS=ON >/dev/null
cmake --build "$build_dir" -j"$(nproc 2>/dev/null || echo 2)" --target gyrocompass_accuracy_report \
  gyrocompass_moving_base_report
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The moving-base section: everything after its heading is regenerated.
moving_base() {
  local heading='## Moving base: the alignment filter (Monte Carlo)'
  local seeds=${MOVING_SEEDS:-50}
  local start=$SECONDS
  # Two processes (the report is single-threaded): the hour-long campaigns, and the rest.
  local report="$build_dir/bin/gyrocompass_moving_base_report"
  "$report" "$seeds" drift hover >"$work/moving-long.md" &
  local long_pid=$!
  "$report" "$seeds" still vibration noise-mismatch sway sway-100Hz-quantised one-position \
    two-position four-position maytag tilt maneuvers survey >"$work/moving.md"
  wait "$long_pid"
  tail -n +3 "$work/moving-long.md" >>"$work/moving.md"  # without its table header
  local took=$((SECONDS - start))
  if grep -qF "$heading" docs/accuracy.md; then
    sed -i "/^$heading/,\$d" docs/accuracy.md
  fi
  {
    echo "$heading"
    echo
    echo "Written by \`scripts/accuracy.sh\` ($seeds seeds per scenario, 4 x as many for still at 30 s, at most 30 for"
    echo "the unaided hour and 15 for the hover hour; $took s on this machine, two processes, commit $(git rev-parse --short HEAD)):"
    echo "\`FilterAligner\` (alignment.method: filter) on hal::sim trajectories, KVH 1750 noise, 49 deg N."
    echo "Scenarios and limits: tests/moving_base/scenarios.hpp, report.cpp, navigation_campaigns.hpp; the design and the bound"
    echo "of the filter: docs/estimator.md. RMS and sigma are over the seeds at each time; the limit is"
    echo "the issue's, with the floor ARW / (sqrt(T) Omega cos lat) = 0.763 deg at 30 s."
    echo
    cat "$work/moving.md"
  } >>docs/accuracy.md
  echo "accuracy: appended the moving-base Monte Carlo to docs/accuracy.md ($took s)"
}
if [ "${MOVING_ONLY:-0}" = "1" ]; then
  moving_base
  exit 0
fi
"$build_dir/bin/gyrocompass_accuracy_report" --out "$work" --seeds "$seeds" \
  --campaigns "$campaigns" --markdown docs/accuracy.md --figure accuracy_fig3.png >"$work/summary.json"

if ! command -v gnuplot >/dev/null; then
  echo "accuracy: gnuplot not found (install gnuplot-nox); docs/accuracy.md written without a new figure" >&2
  moving_base
  exit 0
fi
gnuplot <<GNUPLOT
set terminal pngcairo size 800,520 font ',10'
set output 'docs/accuracy_fig3.png'
set logscale xy
set grid xtics ytics mxtics mytics
set xlabel 'averaging time T [s]'
set ylabel 'RMS heading error [deg]'
set title 'Heading error vs averaging time, simulated KVH 1750 at 49 deg N ($seeds units)'
set key top right
set xrange [0.8:800]
plot '$work/fig3.tsv' u 1:3 w lp pt 5 ps 0.7 lw 2 t 'uncalibrated (biases ~1 deg/h, ~2 mg)', \
     '' u 1:5 w lp pt 9 ps 0.8 lw 2 t 'calibrated, paper method (magnitudes)', \
     '' u 1:4 w lp pt 7 ps 0.7 lw 2 t 'calibrated, joint (default)', \
     '' u 1:2 w l dt 2 lw 2 lc rgb 'black' t 'white-noise floor ARW/(sqrt(T) Omega cos lat)', \
     2.11 w l dt 3 lc rgb 'gray40' t 'paper, calibrated (2.11 deg at 30 s)', \
     0.76 w l dt 4 lc rgb 'gray60' t 'AHRS (0.76 deg, < 300 s)'
GNUPLOT
size=$(stat -c %s docs/accuracy_fig3.png)
echo "accuracy: wrote docs/accuracy.md and docs/accuracy_fig3.png ($size bytes)"
moving_base

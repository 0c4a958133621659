#!/usr/bin/env bash
# Data age at a reader of `gyrocompass run` (issue 15 item 2) beside ddsperf's latency, in the
# same run of this script, on the loopback interface:
#   1. ddsperf ping (100 Hz) / pong for SECONDS: round-trip latency, one-way = round trip / 2;
#   2. `gyrocompass run` on the simulator in real time at 1 kHz (Heading and Attitude at 10 Hz,
#      ImuSample at 1 kHz) and gyrocompass_data_age (tests/bench/data_age_reader.cpp): receive
#      wall time minus the sample's stamp, p50/p90/p99 per topic.
# Usage: scripts/bench-data-age.sh [SECONDS] [BUILD_DIR]   (default 30 s, build)
#   GYROCOMPASS_BENCH_DOMAIN  DDS domain (default 225)
# ddsperf comes with Cyclone DDS (Debian: cyclonedds-tools); without it the ddsperf part is
# skipped and said so.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build=${2:-build}
domain=${GYROCOMPASS_BENCH_DOMAIN:-225}
bin="$build/bin/gyrocompass"
age="$build/bin/gyrocompass_data_age"
for b in "$bin" "$age"; do [[ -x $b ]] || { echo "bench-data-age: $b not built" >&2; exit 2; }; done
export CYCLONEDDS_URI="file://$PWD/tests/component/cyclonedds-loopback.xml"
work=$(mktemp -d "${TMPDIR:-/tmp}/gyrocompass-data-age.XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
echo "bench-data-age: $(date -u +%FT%TZ), commit $(git rev-parse --short HEAD 2>/dev/null || echo ?)," \
  "load average $(cut -d' ' -f1-3 /proc/loadavg), ${seconds} s per part"

if command -v ddsperf >/dev/null 2>&1; then
  ddsperf -i "$domain" -D $((seconds + 4)) pong >"$work/pong.out" 2>&1 &
  pong=$!
  pids+=("$pong")
  sleep 1
  ddsperf -i "$domain" -D "$seconds" ping 100Hz >"$work/ping.out" 2>&1 ||
    { cat "$work/ping.out" >&2; echo "bench-data-age: ddsperf ping failed" >&2; exit 1; }
  kill "$pong" 2>/dev/null || true
  wait "$pong" 2>/dev/null || true
  pids=()
  # Lines: "... size 12 mean 142.2us min 94.9us 50% 136.1us 90% 162.4us 99% 255.0us max ... cnt 95"
  awk '/ 50% / {
         for (i = 1; i <= NF; i++) { v[$i] = $(i + 1) }
         n = v["cnt"]; gsub(/us/, "", v["50%"]); gsub(/us/, "", v["90%"]); gsub(/us/, "", v["99%"])
         gsub(/us/, "", v["max"]); total += n; p50 += n * v["50%"]; p90 += n * v["90%"]; p99 += n * v["99%"]
         if (v["max"] > mx) mx = v["max"]
       }
       END {
         if (total == 0) { print "ddsperf: no round trips"; exit 1 }
         printf "ddsperf ping/pong, 12-byte samples, %d round trips (per-second percentiles, averaged)\n", total
         printf "  round trip                       p50 %7.3f  p90 %7.3f  p99 %7.3f  max %8.3f ms\n", p50 / total / 1000, p90 / total / 1000, p99 / total / 1000, mx / 1000
         printf "  one-way (round trip / 2)         p50 %7.3f  p90 %7.3f  p99 %7.3f ms\n", p50 / total / 2000, p90 / total / 2000, p99 / total / 2000
       }' "$work/ping.out"
else
  echo "ddsperf: not installed (Debian package cyclonedds-tools): no transport baseline in this run"
fi

"$bin" run --domain "$domain" --source "sim://?duration=0&rate=1000&speed=realtime&seed=3" \
  --set publish.imu_rate_hz=1000 >/dev/null 2>"$work/run.err" &
run=$!
pids+=("$run")
ticks0=$(awk '{print $14 + $15}' "/proc/$run/stat")
t0=$(date +%s.%N)
"$age" "$domain" "$seconds" 3 || { tail -5 "$work/run.err" >&2; exit 1; }
ticks1=$(awk '{print $14 + $15}' "/proc/$run/stat")
t1=$(date +%s.%N)
kill -INT "$run"
wait "$run" || { echo "bench-data-age: run exited with $?" >&2; exit 1; }
pids=()
awk -v a="$ticks0" -v b="$ticks1" -v t0="$t0" -v t1="$t1" -v hz="$(getconf CLK_TCK)" \
  'BEGIN { printf "CPU of run (ImuSample at 1 kHz, one reader of three topics): %.2f %% of a core\n", 100 * (b - a) / hz / (t1 - t0) }'

#!/usr/bin/env bash
# CPU of `gyrocompass run` at 1 kHz in real time, per alignment method, with a reader of
# Heading and one of Health (two `echo` processes): utime + stime of the run process over the
# measured span, from /proc/PID/stat, as % of one core.
# Two sources per case: the simulator inside the run process (`sim://`, which also pays for
# generating the data: sway is sub-stepped for coning) and playback of a recording written
# beforehand by `simulate` (`file://...?speed=realtime`, the cost a serial device would see).
# Usage: scripts/measure-run-cpu.sh [seconds] [build dir]     (default 60 s, build)
# The figures go to docs/performance.md with the date, the commit and the load average.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build}
bin="$build/bin/gyrocompass"
[ -x "$bin" ] || { echo "measure-run-cpu: $bin not built" >&2; exit 2; }
ticks=$(getconf CLK_TCK)
domain=$((100 + RANDOM % 100))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }

# measure METHOD LABEL URI
measure() {
  local method=$1 label=$2 uri=$3
  "$bin" run --source "$uri" --method "$method" --domain "$domain" >/dev/null 2>&1 &
  local run_pid=$!
  "$bin" echo --topic Heading --domain "$domain" --count 1000000000 >/dev/null 2>&1 &
  local echo1=$!
  "$bin" echo --topic Health --domain "$domain" --count 1000000000 >/dev/null 2>&1 &
  local echo2=$!
  sleep 5  # discovery and the coarse stage are not the steady state
  local t0 c0 t1 c1
  t0=$(date +%s.%N)
  c0=$(cpu_ticks "$run_pid")
  sleep "$seconds"
  t1=$(date +%s.%N)
  c1=$(cpu_ticks "$run_pid")
  kill "$run_pid" "$echo1" "$echo2" 2>/dev/null || true
  wait "$run_pid" "$echo1" "$echo2" 2>/dev/null || true
  awk -v c0="$c0" -v c1="$c1" -v t0="$t0" -v t1="$t1" -v hz="$ticks" -v m="$method" -v l="$label" \
    'BEGIN { printf "run --method %-6s %-22s %5.2f %% of a core over %.0f s\n", m, l, 100 * (c1 - c0) / hz / (t1 - t0), t1 - t0 }'
}

sway_uri="&sway_roll=2,7&sway_pitch=1,9&sway_yaw=0.5,15&heave=0.3,6&lever_arm=0.4,0.3,-0.98"
sway_args=(--sway-roll 2,7 --sway-pitch 1,9 --sway-yaw 0.5,15 --heave 0.3,6 --lever-arm 0.4,0.3,-0.98)
length=$((seconds + 30))
"$bin" simulate --out "$work/still.kvh" --duration "$length" --seed 7 >/dev/null
"$bin" simulate --out "$work/sway.kvh" --duration "$length" --seed 7 "${sway_args[@]}" >/dev/null

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg); commit $(git rev-parse --short HEAD)"
sim="sim://?duration=0&rate=1000&speed=realtime&seed=7"
measure triad "sim, still" "$sim"
measure filter "sim, still" "$sim"
measure filter "sim, sway" "$sim$sway_uri"
measure triad "file, still" "file://$work/still.kvh?speed=realtime"
measure filter "file, still" "file://$work/still.kvh?speed=realtime"
measure filter "file, sway" "file://$work/sway.kvh?speed=realtime"

#!/usr/bin/env bash
# `gyrocompass send --topic Velocity|Depth` against `gyrocompass run` (child processes, alignment
# filter on the simulator, loopback DDS): bad values are refused locally (exit 1, the component's
# own reason) and never reach the component; valid ones and ones flagged invalid are delivered,
# and Health (read by `gyrocompass echo`) counts them: accepted by the component, flagged invalid
# by the filter. Every child's exit status is checked (the `run` after SIGTERM: 0), so a
# sanitizer report in any of them fails the test. Waits on conditions only (up to 90 s each).
# Usage: aiding_cli.sh GYROCOMPASS_BINARY CYCLONEDDS_XML DDS_DOMAIN
set -euo pipefail
# stop_child: SIGTERM, wait, the exit status must be 0
source "$(dirname "${BASH_SOURCE[0]}")/support/cli_children.sh"
bin=$1
export CYCLONEDDS_URI="file://$2"
domain=${3:?usage: aiding_cli.sh GYROCOMPASS_BINARY CYCLONEDDS_XML DDS_DOMAIN}
id="aiding-cli-$$"
work=$(mktemp -d)
run_pid=
echo_pid=
cleanup() {
  for p in $echo_pid $run_pid; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  [ -f "$work/run.err" ] && tail -20 "$work/run.err" >&2
  [ -f "$work/health.jsonl" ] && grep "\"$id\"" "$work/health.jsonl" | tail -1 >&2
  exit 1
}

"$bin" run --method filter --source 'sim://?duration=300&speed=realtime&lat=49' \
  --domain "$domain" --sensor-id "$id" --set publish.health_rate_hz=10 2>"$work/run.err" &
run_pid=$!
# Every Health of the domain, one JSON line each (echo flushes per line).
"$bin" echo --domain "$domain" --topic Health >"$work/health.jsonl" 2>"$work/echo.err" &
echo_pid=$!

# Waits until the latest Health of our sensor_id matches every extended regex given (90 s for a
# loaded 2-core machine under ASan); fails early when `run` or `echo` died.
health_until() {
  local end=$((SECONDS + 90)) last
  while ((SECONDS < end)); do
    kill -0 "$run_pid" 2>/dev/null || fail "gyrocompass run ended early"
    kill -0 "$echo_pid" 2>/dev/null || fail "gyrocompass echo ended: $(cat "$work/echo.err")"
    last=$(grep -F "\"sensor_id\":\"$id\"" "$work/health.jsonl" | tail -1 || true)
    local all=1 re
    for re in "$@"; do grep -qE -- "$re" <<<"$last" || all=0; done
    [ $all = 1 ] && return 0
    sleep 0.2
  done
  fail "no Health with $* within 90 s"
}

# The component has IMU samples: a ping before them is refused by design (no device time yet).
health_until '"samples_total":[1-9]' '"alignment_method":"filter"'

# Refused locally, before anything is sent: exit $1 and the text $2.
refused() {
  local want=$1 text=$2 rc=0
  shift 2
  "$bin" send --domain "$domain" --sensor-id "$id" --timeout 30 "$@" >"$work/out" 2>&1 || rc=$?
  [ "$rc" -eq "$want" ] || fail "send $*: exit $rc, expected $want: $(cat "$work/out")"
  grep -qF -- "$text" "$work/out" || fail "send $*: expected '$text', got: $(cat "$work/out")"
}
refused 1 "Velocity: velocity_dvl_m_s[0] = 25: out of range, allowed [-20, 20] m/s" \
  --topic Velocity --velocity-dvl-m-s 25,0,0 --sigma-m-s 0.01
refused 1 "Velocity: |velocity_dvl_m_s| = 20.303940504246953: out of range, allowed [0, 20] m/s" \
  --topic Velocity --velocity-dvl-m-s 16,0,12.5 --sigma-m-s 0.01
refused 1 "Velocity: sigma_m_s[2] = 6: out of range, allowed (0, 5] m/s" \
  --topic Velocity --velocity-dvl-m-s=-1,0,0.5 --sigma-m-s 0.1,0.1,6
refused 1 "Velocity: --sigma-m-s [m/s] is needed" --topic Velocity --velocity-dvl-m-s 1,0,0
refused 1 "Velocity: --sigma-m-s takes one value (every axis) or three (x,y,z), not two" \
  --topic Velocity --velocity-dvl-m-s 1,0,0 --sigma-m-s 0.1,0.1
refused 1 "--depth-m is an option of --topic Depth, not of --topic Velocity" \
  --topic Velocity --velocity-dvl-m-s 1,0,0 --sigma-m-s 0.1 --depth-m 3
refused 1 "Depth: depth_m = 13000: out of range, allowed [-100, 12000] m" \
  --topic Depth --depth-m 13000 --sigma-m 0.1
refused 1 "Depth: sigma_m = 0: out of range, allowed (0, 100] m" --topic Depth --depth-m 10 --sigma-m 0
refused 1 "Depth: --depth-m [m] and --sigma-m [m] are needed" --topic Depth --depth-m 10
# Usage errors (CLI11): a velocity of two values.
refused 2 "--velocity-dvl-m-s" --topic Velocity --velocity-dvl-m-s 1,0 --sigma-m-s 0.01

# Delivered: a ping with bottom lock and one without, a depth reading and one flagged invalid.
"$bin" send --domain "$domain" --sensor-id "$id" --topic Velocity --velocity-dvl-m-s=-0.5,0.25,0.1 \
  --sigma-m-s 0.02 --source "cli dvl" --timeout 30 2>"$work/send.err" ||
  fail "Velocity not delivered: $(cat "$work/send.err")"
"$bin" send --domain "$domain" --sensor-id "$id" --topic Velocity --invalid --timeout 30 \
  2>"$work/send.err" || fail "invalid Velocity not delivered: $(cat "$work/send.err")"
"$bin" send --domain "$domain" --sensor-id "$id" --topic Depth --depth-m 12.3 --sigma-m 0.05 \
  --source "cli pressure" --timeout 30 2>"$work/send.err" ||
  fail "Depth not delivered: $(cat "$work/send.err")"
"$bin" send --domain "$domain" --sensor-id "$id" --topic Depth --invalid --timeout 30 \
  2>"$work/send.err" || fail "invalid Depth not delivered: $(cat "$work/send.err")"
grep -q "sent gyrocompass/Depth to 1 reader(s) on domain $domain" "$work/send.err" ||
  fail "send log: $(cat "$work/send.err")"

# Health: two of each accepted, the no-lock ping and the invalid reading counted by the filter,
# nothing rejected (the local refusals never left the sender).
health_until '"velocities_accepted":2,' '"velocities_invalid":1,' '"depths_accepted":2,' \
  '"depths_invalid":1,'
health_until '"velocities_rejected":0,' '"depths_rejected":0,' '"last_input_rejection":"",'
grep -q "first Velocity (from cli dvl): the filter is DVL-aided" "$work/run.err" ||
  fail "no first-Velocity log line"
grep -q "first Depth (from cli pressure): the filter is depth-aided" "$work/run.err" ||
  fail "no first-Depth log line"

stop_child echo_pid "gyrocompass echo"
stop_child run_pid "gyrocompass run"
echo "aiding cli ok"

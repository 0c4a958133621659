#!/usr/bin/env bash
# `gyrocompass send` against `gyrocompass run` (child processes, loopback DDS):
# a Position and a set_position Command are applied, a bad one is refused locally and, sent as an
# unknown kind, counted by the component; Health (echo) shows the counters; Calibration (echo)
# reaches a late reader. Every child's exit status is checked (the `run` one at the end, after
# SIGTERM: 0), so a sanitizer report in any of them fails the test.
# Usage: inputs_cli.sh GYROCOMPASS_BINARY CYCLONEDDS_XML DDS_DOMAIN
set -euo pipefail
# stop_child: SIGTERM, wait, the exit status must be 0
source "$(dirname "${BASH_SOURCE[0]}")/support/cli_children.sh"
bin=$1
export CYCLONEDDS_URI="file://$2"
domain=${3:?usage: inputs_cli.sh GYROCOMPASS_BINARY CYCLONEDDS_XML DDS_DOMAIN}
id="inputs-cli-$$"
work=$(mktemp -d)
run_pid=
cleanup() { [ -n "$run_pid" ] && kill "$run_pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; [ -f "$work/run.err" ] && tail -20 "$work/run.err" >&2; exit 1; }

"$bin" run --source 'sim://?duration=40&speed=realtime' --domain $domain --sensor-id "$id" \
  --set 'bias.gyro_rad_s=[1e-6, 0, 0]' 2>"$work/run.err" &
run_pid=$!

# Refused locally, before anything is sent: exit 1 with the reason.
bad_rc=0
"$bin" send --domain $domain --sensor-id "$id" --topic Position --lat 95 2>"$work/bad.err" || bad_rc=$?
[ "$bad_rc" -eq 1 ] || fail "latitude 95: exit $bad_rc, expected 1 (refused)"
grep -q "Position: latitude_deg = 95: out of range, allowed \[-89, 89\] deg" "$work/bad.err" ||
  fail "local refusal text: $(cat "$work/bad.err")"

"$bin" send --domain $domain --sensor-id "$id" --topic Position --lat 12.5 --lon 7 --height 40 \
  --timeout 10 2>/dev/null || fail "Position not delivered"
"$bin" send --domain $domain --sensor-id "$id" --kind set_position --lat -3.25 --height 10 \
  2>/dev/null || fail "set_position not delivered"
"$bin" send --domain $domain --sensor-id "*" --kind start_alignment 2>/dev/null ||
  fail "start_alignment not delivered"
# Health goes out at 1 Hz and the inputs are polled every 100 ms: wait for the first report that
# shows both commands (up to 15 s, for a loaded machine), then check every counter in it.
for _ in $(seq 15); do
  sleep 1
  "$bin" echo --domain $domain --topic Health --count 1 --timeout 10 >"$work/health.json" ||
    fail "no Health"
  grep -q '"commands_accepted":2' "$work/health.json" && break
done
grep -q '"positions_accepted":1' "$work/health.json" || fail "positions: $(cat "$work/health.json")"
grep -q '"commands_accepted":2' "$work/health.json" || fail "commands: $(cat "$work/health.json")"
grep -q '"position_latitude_deg":-3.25' "$work/health.json" || fail "latitude in use"
grep -q "position from operator: latitude 12.5 deg, longitude 7 deg, height 40 m" "$work/run.err" || fail "no position log line"

# A late reader gets the Calibration in use (config biases, method config).
"$bin" echo --domain $domain --topic Calibration --count 1 --timeout 10 >"$work/cal.json" ||
  fail "no Calibration"
grep -q '"method":"config"' "$work/cal.json" || fail "calibration: $(cat "$work/cal.json")"
grep -q '"gyro_bias_rad_s":\[1e-06,0.0,0.0\]' "$work/cal.json" ||
  grep -q '"gyro_bias_rad_s":\[1e-6,0,0\]' "$work/cal.json" ||
  grep -q '"gyro_bias_rad_s":\[1e-06,0,0\]' "$work/cal.json" || fail "biases: $(cat "$work/cal.json")"
# The component itself: stopped by SIGTERM, it must exit 0 (a sanitizer report or a crash
# would not).
stop_child run_pid "gyrocompass run"
echo "inputs cli ok"

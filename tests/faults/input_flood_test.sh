#!/usr/bin/env bash
# Issue 15 item 5: a foreign writer floods the Command and Position inputs of `gyrocompass run`
# at 1 kHz with malformed and out-of-range samples (gyrocompass_input_flood). Nothing but the
# rejection counters may change: the same simulation (same seed, real time) is run twice, once
# without and once with the flood, and the Heading streams must be identical sample for sample
# (heading, sigma, state, averaging time), no command or position accepted, the position in use
# unchanged, and the rejection counters > 0. The CPU time of `run` in both runs is printed (a
# figure for docs/performance.md, not judged: no timed assertions here).
# Usage: input_flood_test.sh GYROCOMPASS INPUT_FLOOD CYCLONEDDS_XML    (DDS domain 224)
set -euo pipefail
bin=$1
flood=$2
export CYCLONEDDS_URI="file://$3"
domain=224
seconds=${GYROCOMPASS_FLOOD_SECONDS:-25}
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.err; do echo "== $f" >&2; tail -5 "$f" >&2; done; exit 1; }
ticks=$(getconf CLK_TCK)

# one_run NAME FLOOD(0/1): run + Heading reader (+ flooder); Heading and the final Health in
# $work/NAME.*; the CPU time of run [s] in $work/NAME.cpu
one_run() {
  local name=$1 with_flood=$2 id="flood-$$"
  "$bin" echo --domain $domain --topic Heading \
    --fields stamp,state,heading_rad,heading_std_rad,averaging_time_s,samples \
    >"$work/$name.heading" 2>"$work/$name.echo.err" &
  local echo_pid=$!
  pids+=("$echo_pid")
  "$bin" echo --domain $domain --topic Health >"$work/$name.health" 2>"$work/$name.health.err" &
  local health_pid=$!
  pids+=("$health_pid")
  sleep 1  # the reader exists before the writer: it gets the whole stream
  "$bin" run --domain $domain --sensor-id "$id" \
    --source "sim://?duration=$seconds&rate=1000&speed=realtime&seed=5&heading=77" \
    --set alignment.window_s=10 >/dev/null 2>"$work/$name.run.err" &
  local run_pid=$!
  pids+=("$run_pid")
  local flood_pid=
  if [[ $with_flood == 1 ]]; then
    "$flood" $domain "$id" $((seconds - 3)) 1000 >"$work/$name.flood.out" 2>"$work/$name.flood.err" &
    flood_pid=$!
    pids+=("$flood_pid")
  fi
  local cpu=0
  while kill -0 "$run_pid" 2>/dev/null; do
    cpu=$(awk '{print $14 + $15}' "/proc/$run_pid/stat" 2>/dev/null || echo "$cpu")
    sleep 0.5
  done
  wait "$run_pid" || fail "$name: run exited with $?"
  echo "$cpu" >"$work/$name.cpu"
  if [[ -n $flood_pid ]]; then
    wait "$flood_pid" || fail "$name: the flooder exited with $?"
    cat "$work/$name.flood.out"
  fi
  kill -INT "$echo_pid" "$health_pid"
  wait "$echo_pid" || fail "$name: echo Heading exited with $?"
  wait "$health_pid" || fail "$name: echo Health exited with $?"
  pids=()
}

one_run reference 0
one_run flooded 1

python3 - "$work" "$ticks" <<'PY' || fail "comparison"
import json, re, sys
work, hz = sys.argv[1], float(sys.argv[2])
def load(name):
    return [json.loads(l) for l in open(f"{work}/{name}.heading") if l.strip()]
ref, got = load("reference"), load("flooded")
key = lambda m: (m["state"], m["heading_rad"], m["heading_std_rad"], m["averaging_time_s"], m["samples"])
# Both readers started before the writer; align on the first common sample anyway (a sample
# published before the match is not in a stream).
rk, gk = [key(m) for m in ref], [key(m) for m in got]
start = next((i for i, k in enumerate(gk) if k == rk[0]), None)
if start is None:
    start_r = next((i for i, k in enumerate(rk) if k == gk[0]), None)
    assert start_r is not None, "no common Heading sample"
    rk = rk[start_r:]
else:
    gk = gk[start:]
n = min(len(rk), len(gk))
assert n > 100, f"only {n} common Heading samples"
diff = [i for i in range(n) if rk[i] != gk[i]]
assert not diff, f"Heading differs from sample {diff[0]}: {rk[diff[0]]} vs {gk[diff[0]]}"
aligned = sum(1 for k in gk[:n] if k[0] == "ALIGNED")
print(f"flood: {n} Heading samples identical with and without the flood ({aligned} ALIGNED)")
cpu_ref = float(open(f"{work}/reference.cpu").read()) / hz
cpu_got = float(open(f"{work}/flooded.cpu").read()) / hz
# The final Health of each run (SOURCE_ENDED): only the rejection counters differ.
last = lambda name: [json.loads(l) for l in open(f"{work}/{name}.health") if l.strip()][-1]
h0, h1 = last("reference"), last("flooded")
print(f"flood: commands rejected {h1['commands_rejected']}, positions rejected {h1['positions_rejected']}; "
      f"last: {h1['last_input_rejection'][:100]}")
assert h1["commands_accepted"] == 0 and h1["positions_accepted"] == 0, "an input was accepted"
assert h1["commands_rejected"] > 0 and h1["positions_rejected"] > 0, "nothing rejected"
assert h0["commands_rejected"] == 0 and h0["positions_rejected"] == 0, "reference saw inputs"
for k in ("position_latitude_deg", "position_height_m", "state", "samples_total", "frames_ok",
          "campaign_state", "alignment_method", "north_finding", "publish_errors"):
    assert h0[k] == h1[k], f"Health.{k}: {h0[k]} without, {h1[k]} with the flood"
print(f"flood: CPU of run {cpu_ref:.2f} s without, {cpu_got:.2f} s with the flood")
PY

echo "flood test ok"

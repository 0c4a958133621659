#!/usr/bin/env bash
# Tether test (docs/tether.md): a vehicle and a topside network namespace joined by a veth pair,
# each end rate-limited to 100 kbit/s with tc tbf (netem is not available), loss injected by
# Cyclone's Internal/Test/XmitLossiness on both ends. The vehicle runs `gyrocompass run --tether`
# on the simulator; the topside runs gyrocompass_tether_receiver (readers of Heading, Attitude,
# Health, as a topside display has) with the tether profile. For 0 % and 10 % loss it asserts
# (issue 5 acceptance):
#   - at least 95 % of the 10 Hz Heading samples delivered to the topside application, none of
#     them stale (older than 500 ms, the lifespan): the topside uses the product's StaleFilter,
#     as Cyclone 0.10.2 counts LIFESPAN from reception (docs/qos.md); every arrival younger than
#     the lifespan plus the link queue (1 s), and the filter dropped exactly the stale arrivals;
#   - the bytes the vehicle sends on the link (ip statistics), in the budget of docs/tether.md:
#     steady state (after 5 s) at most a third of 100 kbit/s, and at most 16 kB above that rate
#     in the first 5 s (discovery: SPDP probes, SEDP of every endpoint, the first samples).
#     The whole-run rate is printed too.
# Prints the measured figures. Root only: exits 77 (ctest SKIP_RETURN_CODE) with a SKIPPED line
# when namespaces cannot be made.
#
#   tether_netns_test.sh GYROCOMPASS RECEIVER [seconds per run, default 15] [loss list, default "0 100"]
set -euo pipefail

gyrocompass=${1:?usage: tether_netns_test.sh GYROCOMPASS RECEIVER [SECONDS] [LOSSES]}
receiver=${2:?usage: tether_netns_test.sh GYROCOMPASS RECEIVER [SECONDS] [LOSSES]}
run_s=${3:-15}
losses=${4:-"0 100"}   # per mille, as XmitLossiness takes it
rate=100kbit
budget_bit_s=33333           # steady state: a third of 100 kbit/s
startup_budget_bytes=16000   # discovery and first samples above the steady rate: 1.3 s of the link
warm_up_s=5
min_fraction=0.95
stale_ms=500
skip=77

tag="gct$$"
ns_v="${tag}v"
ns_t="${tag}t"
if_v="${tag}a"
if_t="${tag}b"
addr_v=10.231.0.1
addr_t=10.231.0.2
pids=()
workdir=$(mktemp -d)

cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  ip netns del "$ns_v" 2>/dev/null || true
  ip netns del "$ns_t" 2>/dev/null || true
  rm -rf "$workdir"
}
trap cleanup EXIT

if [[ $(id -u) -ne 0 ]]; then
  echo "SKIPPED: the tether test needs root (network namespaces, veth, tc)"
  exit $skip
fi
if ! ip netns add "$ns_v" 2>"$workdir/err"; then
  echo "SKIPPED: cannot create a network namespace: $(cat "$workdir/err")"
  exit $skip
fi
ip netns add "$ns_t"
ip link add "$if_v" type veth peer name "$if_t"
ip link set "$if_v" netns "$ns_v"
ip link set "$if_t" netns "$ns_t"
ip -n "$ns_v" addr add "$addr_v/24" dev "$if_v"
ip -n "$ns_t" addr add "$addr_t/24" dev "$if_t"
for ns_if in "$ns_v:$if_v" "$ns_t:$if_t"; do
  ns=${ns_if%%:*}
  dev=${ns_if#*:}
  ip -n "$ns" link set lo up
  ip -n "$ns" link set "$dev" up
  # 100 kbit/s each way; a 2 kB bucket (above one 1400 B DDS message) and at most 500 ms queued.
  tc -n "$ns" qdisc add dev "$dev" root tbf rate "$rate" burst 2kb latency 500ms
done

# Site settings after the tether profile (they win): pin the tether interface, inject loss.
site_xml() {  # $1 interface, $2 loss per mille
  printf '<CycloneDDS><Domain><General><Interfaces><NetworkInterface name="%s"/></Interfaces></General><Internal><Test><XmitLossiness>%s</XmitLossiness></Test></Internal></Domain></CycloneDDS>' "$1" "$2"
}

tx_bytes() { ip netns exec "$ns_v" cat "/sys/class/net/$if_v/statistics/tx_bytes"; }
rx_bytes() { ip netns exec "$ns_v" cat "/sys/class/net/$if_v/statistics/rx_bytes"; }

failures=0
domain=0
for loss in $losses; do
  domain=$((domain + 1))
  ip netns exec "$ns_v" env GYROCOMPASS_PEERS="localhost,$addr_t" \
    CYCLONEDDS_URI="$(site_xml "$if_v" "$loss")" \
    "$gyrocompass" run --tether --source "sim://?heading=123.4&duration=0" --window 5 \
    --domain "$domain" --sensor-id "tether-test" >"$workdir/vehicle-$loss.log" 2>&1 &
  vehicle=$!
  pids+=("$vehicle")
  tx0=$(tx_bytes)
  rx0=$(rx_bytes)
  t0_ns=$(date +%s%N)
  ip netns exec "$ns_t" env GYROCOMPASS_PEERS="$addr_v" \
    CYCLONEDDS_URI="$(site_xml "$if_t" "$loss")" \
    "$receiver" --tether --domain "$domain" --duration "$run_s" --rate 10 \
    --stale-ms "$stale_ms" --max-age-ms "$stale_ms" >"$workdir/receiver-$loss.json" 2>"$workdir/receiver-$loss.err" &
  topside=$!
  pids+=("$topside")
  # Discovery is over well before warm_up_s: the counters from here on are the steady state.
  sleep "$warm_up_s"
  txw=$(tx_bytes)
  tw_ns=$(date +%s%N)
  topside_rc=0
  wait "$topside" || topside_rc=$?
  tx1=$(tx_bytes)
  rx1=$(rx_bytes)
  t1_ns=$(date +%s%N)
  kill -TERM "$vehicle" 2>/dev/null || true
  vehicle_rc=0
  wait "$vehicle" || vehicle_rc=$?
  # Both children must exit 0 (the vehicle after SIGTERM): a crash or a sanitizer report fails.
  if [[ $topside_rc -ne 0 || $vehicle_rc -ne 0 ]]; then
    echo "FAIL loss ${loss}/1000: receiver exited $topside_rc, vehicle exited $vehicle_rc"
    tail -5 "$workdir/receiver-$loss.err" "$workdir/vehicle-$loss.log"
    failures=$((failures + 1))
    continue
  fi

  result=$(cat "$workdir/receiver-$loss.json")
  if [[ -z "$result" ]]; then
    echo "FAIL loss ${loss}/1000: the receiver printed nothing: $(cat "$workdir/receiver-$loss.err")"
    tail -5 "$workdir/vehicle-$loss.log"
    failures=$((failures + 1))
    continue
  fi
  # Rates over the time the counters really spanned: the receiver's start-up and shutdown come on
  # top of its --duration (about a second under a sanitizer build), and the bytes sent meanwhile
  # were counted.
  elapsed_ms=$(( (t1_ns - t0_ns) / 1000000 ))
  tx_bit_s=$(( (tx1 - tx0) * 8 * 1000 / elapsed_ms ))
  rx_bit_s=$(( (rx1 - rx0) * 8 * 1000 / elapsed_ms ))
  steady_ms=$(( (t1_ns - tw_ns) / 1000000 ))
  steady_bit_s=$(( (tx1 - txw) * 8 * 1000 / steady_ms ))
  # Start-up: what the first warm_up_s sent beyond the steady rate (discovery, first samples).
  startup_bytes=$(( (txw - tx0) - steady_bit_s * ((tw_ns - t0_ns) / 1000000) / 8000 ))
  deadline_warnings=$(grep -c "deadline(s) missed" "$workdir/vehicle-$loss.log" || true)
  echo "loss ${loss}/1000 over ${elapsed_ms} ms (receiver ${run_s} s): vehicle->topside ${tx_bit_s} bit/s" \
    "(steady ${steady_bit_s} bit/s after ${warm_up_s} s, start-up ${startup_bytes} B above it)," \
    "topside->vehicle ${rx_bit_s} bit/s; vehicle deadline warnings ${deadline_warnings}; receiver: $result"
  verdict=$(python3 - "$result" "$steady_bit_s" "$budget_bit_s" "$min_fraction" "$stale_ms" \
    "$startup_bytes" "$startup_budget_bytes" <<'PY'
import json, sys
r = json.loads(sys.argv[1]); tx = int(sys.argv[2]); budget = int(sys.argv[3])
fraction_min = float(sys.argv[4]); stale_ms = float(sys.argv[5]); queue_ms = 500.0
startup = int(sys.argv[6]); startup_budget = int(sys.argv[7])
bad = []
if r["slots_due"] < 50: bad.append(f"only {r['slots_due']} Heading slots seen (discovery too slow?)")
if r["delivered_fraction"] < fraction_min: bad.append(f"delivered {r['delivered_fraction']:.3f} < {fraction_min}")
# Arrivals: bounded by the lifespan plus the link's queue (tbf latency 500 ms)
if r["age_ms_max"] >= stale_ms + queue_ms: bad.append(f"max arrival age {r['age_ms_max']:.0f} ms >= {stale_ms + queue_ms:.0f} ms")
# The application: nothing stale, and the guard dropped exactly the stale arrivals
if r["stale_used"] != 0: bad.append(f"{r['stale_used']} stale samples reached the application")
if r["filter_dropped"] != r["stale"]: bad.append(f"filter dropped {r['filter_dropped']}, stale arrivals {r['stale']}")
if r["attitude_received"] == 0 or r["health_received"] == 0: bad.append("no Attitude or no Health")
if tx > budget: bad.append(f"steady link use {tx} bit/s > budget {budget} bit/s")
if startup > startup_budget: bad.append(f"start-up {startup} B > budget {startup_budget} B")
print("; ".join(bad) if bad else "ok")
PY
)
  if [[ "$verdict" != "ok" ]]; then
    echo "FAIL loss ${loss}/1000: $verdict"
    tail -5 "$workdir/vehicle-$loss.log"
    failures=$((failures + 1))
  fi
done

if [[ $failures -ne 0 ]]; then
  echo "tether test: $failures run(s) failed"
  exit 1
fi
echo "tether test: passed"

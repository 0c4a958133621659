#!/usr/bin/env bash
# Soak of issue 15 item 3: `gyrocompass run` at 1 kHz on the simulator in real time for DURATION,
# with a reader of every topic (`gyrocompass echo` of Heading, Attitude, Health, ImuSample,
# Calibration) and a tether-profile reader of Heading (`echo --tether`), all on the loopback
# interface in DDS domain GYROCOMPASS_SOAK_DOMAIN (default 222). The RSS of `run` is sampled
# every second. At the end (SIGINT to everything, every exit status checked) it checks:
#   - no sample lost that the counters do not account for: every reader's stream is gap-free on
#     its device-time grid from its first sample to the end (Heading, Attitude and ImuSample
#     stamps, Health samples_total), samples_total == frames_ok, sequence_gaps == 0, no publish
#     error, no deadline missed, and samples_total close to the wall time at 1 kHz;
#   - RSS flat after warm-up: median RSS of the last 10 % minus median of the first 10 % after
#     the warm-up <= the limit (64 KiB by default; GYROCOMPASS_SOAK_RSS_LIMIT_KIB);
#   - heading within 3 sigma of the simulator truth: at most 1 % of the ALIGNED Heading samples
#     beyond 3 sigma and none beyond 4 (successive samples are correlated).
# Prints the figures (one "soak:" line each) and exits 1 on a failed check.
#
# Usage: scripts/soak.sh DURATION [BUILD_DIR]
#   DURATION   seconds, or with a suffix: 120, 2m, 1h
#   BUILD_DIR  default build (bin/gyrocompass in it)
#   GYROCOMPASS_SOAK_DOMAIN       DDS domain (default 222)
#   GYROCOMPASS_SOAK_WARMUP_S     warm-up not judged for RSS (default: min(600, DURATION / 3))
#   GYROCOMPASS_SOAK_RSS_LIMIT_KIB  RSS growth allowed after warm-up (default 64)
#   GYROCOMPASS_SOAK_MAX_DEADLINE_MISSES  offered deadlines that may be missed (default 0)
#   GYROCOMPASS_SOAK_DIR          keep the logs there (default: a temp dir, removed on success)
#   GYROCOMPASS_BIN               the gyrocompass executable (default BUILD_DIR/bin/gyrocompass)
set -euo pipefail
cd "$(dirname "$0")/.."

to_seconds() {
  local v=$1
  case $v in
    *h) echo $((${v%h} * 3600)) ;;
    *m) echo $((${v%m} * 60)) ;;
    *s) echo "${v%s}" ;;
    *) echo "$v" ;;
  esac
}
[[ $# -ge 1 ]] || { sed -n '2,/^set -e/p' "$0" | sed 's/^# \{0,1\}//;/^set -e/d' >&2; exit 2; }
duration=$(to_seconds "$1")
[[ $duration =~ ^[0-9]+$ && $duration -ge 30 ]] || { echo "soak: DURATION >= 30 s" >&2; exit 2; }
build=${2:-build}
bin=${GYROCOMPASS_BIN:-$build/bin/gyrocompass}
[[ -x $bin ]] || { echo "soak: $bin not built" >&2; exit 2; }
domain=${GYROCOMPASS_SOAK_DOMAIN:-222}
max_deadline_misses=${GYROCOMPASS_SOAK_MAX_DEADLINE_MISSES:-0}
warmup=${GYROCOMPASS_SOAK_WARMUP_S:-$((duration / 3 < 600 ? duration / 3 : 600))}
rss_limit_kib=${GYROCOMPASS_SOAK_RSS_LIMIT_KIB:-64}
heading_truth=123.4
seed=11

keep=${GYROCOMPASS_SOAK_DIR:-}
if [[ -n $keep ]]; then
  work=$keep
  mkdir -p "$work"
else
  work=$(mktemp -d "${TMPDIR:-/tmp}/gyrocompass-soak.XXXXXX")
fi
export CYCLONEDDS_URI="file://$PWD/tests/component/cyclonedds-loopback.xml"
export GYROCOMPASS_PEERS=127.0.0.1

pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap cleanup EXIT

id="soak-$$"
"$bin" run --domain "$domain" --sensor-id "$id" \
  --source "sim://?duration=0&rate=1000&speed=realtime&seed=$seed&heading=$heading_truth" \
  --set publish.imu_rate_hz=100 >"$work/run.out" 2>"$work/run.err" &
run_pid=$!
pids+=("$run_pid")
# Readers: echo prints one JSON line per sample; --fields keeps the logs small.
declare -A reader_pid
start_reader() {
  local name=$1
  shift
  "$bin" echo --domain "$domain" "$@" >"$work/$name.jsonl" 2>"$work/$name.err" &
  reader_pid[$name]=$!
  pids+=("$!")
}
start_reader heading --topic Heading --fields stamp,state,heading_deg,heading_std_rad
start_reader attitude --topic Attitude --fields stamp,state
start_reader health --topic Health
start_reader imu --topic ImuSample --fields stamp,t_device_ns
start_reader calibration --topic Calibration
start_reader tether --tether --topic Heading --fields stamp,state

echo "soak: ${duration} s, run pid $run_pid, domain $domain, logs $work" >&2
t_start=$(date +%s.%N)
: >"$work/rss.csv"
end=$((SECONDS + duration))
while ((SECONDS < end)); do
  kill -0 "$run_pid" 2>/dev/null || { echo "soak: run exited early" >&2; tail -20 "$work/run.err" >&2; exit 1; }
  # elapsed [s], VmRSS [kB], RssAnon [kB], utime + stime [ticks]
  now=$(date +%s.%N)
  rss=$(awk '/^VmRSS:/ {r = $2} /^RssAnon:/ {a = $2} END {print r, a}' "/proc/$run_pid/status")
  cpu=$(awk '{print $14 + $15}' "/proc/$run_pid/stat")
  echo "$(awk -v a="$now" -v b="$t_start" 'BEGIN {printf "%.2f", a - b}') $rss $cpu" >>"$work/rss.csv"
  sleep 1
done
t_stop=$(date +%s.%N)

# Stop the writer first so that its final samples reach the readers, then the readers.
status=0
kill -INT "$run_pid"
wait "$run_pid" || { echo "soak: run exited with status $?" >&2; status=1; }
sleep 1
for name in "${!reader_pid[@]}"; do
  kill -INT "${reader_pid[$name]}" 2>/dev/null || true
  wait "${reader_pid[$name]}" || { echo "soak: echo $name exited with status $?" >&2; status=1; }
done
pids=()

python3 - "$work" "$warmup" "$rss_limit_kib" "$heading_truth" "$(getconf CLK_TCK)" \
  "$(awk -v a="$t_stop" -v b="$t_start" 'BEGIN {print a - b}')" "$max_deadline_misses" <<'EOF' || status=1
import json, math, statistics, sys
work, warmup, limit_kib, truth, hz, wall = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5]), float(sys.argv[6])
max_misses = int(sys.argv[7])
failed = []
def check(ok, text):
    print(("soak: ok   " if ok else "soak: FAIL ") + text)
    if not ok: failed.append(text)

def lines(name):
    out = []
    with open(f"{work}/{name}.jsonl") as f:
        for line in f:
            line = line.strip()
            if line: out.append(json.loads(line))
    return out

def stamp_ns(m): return m["stamp"]["sec"] * 1_000_000_000 + m["stamp"]["nanosec"]

def gaps(values, period_ns):
    """intervals longer than 1.5 periods (a lost sample) and non-increasing steps"""
    lost = 0; back = 0
    for a, b in zip(values, values[1:]):
        if b < a: back += 1
        elif b - a > 1.5 * period_ns: lost += round((b - a) / period_ns) - 1
    return lost, back

heading, attitude, health = lines("heading"), lines("attitude"), lines("health")
imu, tether, calibration = lines("imu"), lines("tether"), lines("calibration")
for name, stream, period in (("Heading", heading, 100e6), ("Attitude", attitude, 100e6),
                             ("Heading (tether profile)", tether, 100e6)):
    lost, back = gaps([stamp_ns(m) for m in stream], period)
    check(len(stream) > 0 and lost == 0 and back == 0,
          f"{name}: {len(stream)} samples, {lost} lost, {back} out of order")
lost, back = gaps([m["t_device_ns"] for m in imu], 10e6)
check(len(imu) > 0 and lost == 0 and back == 0, f"ImuSample (100 Hz): {len(imu)} samples, {lost} lost, {back} out of order")
check(len(calibration) >= 1, f"Calibration: {len(calibration)} sample(s)")
totals = [m["samples_total"] for m in health]
lost, back = gaps(totals, 1000)
check(len(health) > 0 and lost == 0 and back == 0, f"Health: {len(health)} reports, {lost} lost, {back} out of order")
last = health[-1] if health else {}
check(last.get("samples_total") == last.get("frames_ok") and last.get("sequence_gaps") == 0,
      f"source: samples_total {last.get('samples_total')}, frames_ok {last.get('frames_ok')}, sequence_gaps {last.get('sequence_gaps')}")
expected = wall * 1000
check(abs(last.get("samples_total", 0) - expected) <= 0.02 * expected + 5000,
      f"source: {last.get('samples_total')} samples in {wall:.0f} s of wall time ({expected:.0f} at 1 kHz)")
check(last.get("publish_errors") == 0 and last.get("deadlines_missed", 1 << 60) <= max_misses,
      f"DDS: published {last.get('published_count')}, publish errors {last.get('publish_errors')}, deadlines missed {last.get('deadlines_missed')} (allowed {max_misses})")

# Successive Headings share most of their data (a correlated error), so "every sample within
# 3 sigma" fails now and then with an honest sigma; judged instead: at most 1 % beyond 3 sigma
# (Gaussian: 0.27 %) and none beyond 4 sigma.
worst = 0.0; aligned = 0; beyond = 0
for m in heading:
    if m["state"] not in ("ALIGNED", "NAVIGATING"): continue
    aligned += 1
    err = (m["heading_deg"] - truth + 180.0) % 360.0 - 180.0
    ratio = abs(math.radians(err)) / m["heading_std_rad"]
    worst = max(worst, ratio)
    beyond += ratio > 3.0
share = 100.0 * beyond / max(aligned, 1)
check(aligned > 0 and share <= 1.0 and worst <= 4.0, f"heading: {aligned} ALIGNED samples, {share:.2f} % beyond 3 sigma (<= 1 %), worst |error| = {worst:.2f} sigma (<= 4; truth {truth} deg)")

rows = [list(map(float, l.split())) for l in open(f"{work}/rss.csv") if l.strip()]
judged = [r for r in rows if r[0] >= warmup]
if len(judged) >= 20:
    n = max(5, len(judged) // 10)
    first = statistics.median(r[1] for r in judged[:n]); final = statistics.median(r[1] for r in judged[-n:])
    first_anon = statistics.median(r[2] for r in judged[:n]); final_anon = statistics.median(r[2] for r in judged[-n:])
    span = judged[-1][0] - judged[0][0]
    cpu = (rows[-1][3] - judged[0][3]) / hz / (rows[-1][0] - judged[0][0]) * 100
    print(f"soak: RSS {rows[0][1]:.0f} kB at {rows[0][0]:.0f} s, {first:.0f} kB after the {warmup:.0f} s warm-up, "
          f"{final:.0f} kB at the end (anonymous {first_anon:.0f} -> {final_anon:.0f} kB), peak {max(r[1] for r in rows):.0f} kB; "
          f"CPU of run {cpu:.2f} % of a core after warm-up")
    check(final - first <= limit_kib, f"RSS growth after warm-up {final - first:+.0f} KiB over {span:.0f} s (limit {limit_kib:.0f} KiB)")
else:
    check(False, "RSS: too few samples after the warm-up")
sys.exit(1 if failed else 0)
EOF
if [[ $status -ne 0 ]]; then
  echo "soak: FAILED (logs in $work)" >&2
  exit 1
fi
[[ -n $keep ]] || rm -rf "$work"
echo "soak: passed"

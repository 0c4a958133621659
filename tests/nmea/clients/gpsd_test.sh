#!/usr/bin/env bash
# gpsd + gpspipe (Debian gpsd, gpsd-clients) read the heading from `gyrocompass run`'s NMEA over
# UDP with nmea.talker IN: gpsd listens on a UDP source, gpspipe -w -r prints its JSON reports and
# the raw sentences. The heading of gpsd's ATT reports must be within 3 sigma of the simulated
# truth, sigma as $PGYRO publishes it. Exit 77 (ctest SKIP_RETURN_CODE) only when gpsd is not
# installed or cannot start for a reason it names; any other failure is a failure.
# Usage: gpsd_test.sh GYROCOMPASS_BINARY CYCLONEDDS_XML DDS_DOMAIN
set -uo pipefail
bin=$1
export CYCLONEDDS_URI="file://$2"
domain=$3
truth=123.4
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
skip() { echo "SKIP: $*"; exit 77; }
fail() {
  echo "FAIL: $*" >&2
  for f in gpsd.err gpspipe.out run.err; do
    [ -s "$work/$f" ] && { echo "--- $f" >&2; tail -15 "$work/$f" >&2; }
  done
  exit 1
}
# Waits up to $1 seconds for the command in "${@:2}" to succeed.
wait_until() {
  local limit=$1
  shift
  local end=$((SECONDS + limit))
  while ((SECONDS < end)); do
    "$@" && return 0
    sleep 0.2
  done
  return 1
}

command -v gpsd >/dev/null || skip "gpsd not installed (Debian package gpsd; scripts/setup.sh)"
command -v gpspipe >/dev/null || skip "gpspipe not installed (Debian package gpsd-clients)"

# A free UDP port for gpsd's input and a free TCP port for its clients, chosen by the kernel.
read -r udp_port tcp_port < <(/usr/bin/env python3 - <<'PY' 2>/dev/null || echo "0 0"
import socket
u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); u.bind(("127.0.0.1", 0))
t = socket.socket(); t.bind(("127.0.0.1", 0))
print(u.getsockname()[1], t.getsockname()[1])
PY
)
[ "$udp_port" != 0 ] || fail "no free ports (python3 needed to pick them)"

gpsd -N -n -b -S "$tcp_port" -F "$work/gpsd.sock" "udp://127.0.0.1:$udp_port" \
  >"$work/gpsd.err" 2>&1 &
pids+=($!)
gpsd_pid=$!
# gpsd is up when it accepts clients on its TCP port; if it exits first, say why and skip.
gpsd_up() { (exec 3<>"/dev/tcp/127.0.0.1/$tcp_port") 2>/dev/null; }
if ! wait_until 30 gpsd_up; then
  if ! kill -0 "$gpsd_pid" 2>/dev/null; then
    skip "gpsd did not start: $(tr '\n' ' ' <"$work/gpsd.err" | cut -c1-300)"
  fi
  fail "gpsd running but not listening on 127.0.0.1:$tcp_port after 30 s"
fi
gpsd -V >"$work/gpsd.version" 2>&1 || true

gpspipe -w -r "127.0.0.1:$tcp_port" >"$work/gpspipe.out" 2>&1 &
pids+=($!)
sleep 1

# Simulated still IMU with a low-noise gyro, heading 123.4 deg, played 20x real time, 10 s window.
"$bin" simulate --out "$work/static.kvh" --heading $truth --lat 49 --seed 5 --arw 0.003 \
  --duration 40 >/dev/null 2>"$work/sim.err" || fail "simulate: $(cat "$work/sim.err")"
"$bin" run --source "file://$work/static.kvh?speed=10" --domain "$domain" --lat 49 --window 10 \
  --sensor-id "gpsd-$$" --set noise.gyro_arw_deg_sqrt_h=0.003 --set nmea.enabled=true \
  --set "nmea.destination=udp://127.0.0.1:$udp_port" --set nmea.rate_hz=2 \
  --set nmea.talker=IN --set nmea.when_not_aligned=silent >/dev/null 2>"$work/run.err" &
run_pid=$!
pids+=($run_pid)

# Three ATT reports with a heading (gpsd turns $INHDT into {"class":"ATT","heading":...}).
att_count() { grep -c '"class":"ATT".*"heading"' "$work/gpspipe.out" 2>/dev/null || true; }
have_three() { [ "$(att_count)" -ge 3 ]; }
wait_until 120 have_three || fail "fewer than 3 gpsd ATT reports with a heading after 120 s"
wait "$run_pid" || fail "gyrocompass run failed"

/usr/bin/env python3 - "$work/gpspipe.out" "$truth" <<'PY' || exit 1
import json, sys
truth = float(sys.argv[2])
headings, sigmas = [], []
for line in open(sys.argv[1], errors="replace"):
    line = line.strip()
    if line.startswith("{"):
        try:
            report = json.loads(line)
        except ValueError:
            continue
        if report.get("class") == "ATT" and "heading" in report:
            headings.append(float(report["heading"]))
    elif line.startswith("$PGYRO,ALIGNED,A,"):
        sigmas.append(float(line.split(",")[3]))
if not headings or not sigmas:
    sys.exit("FAIL: %d ATT headings, %d ALIGNED $PGYRO sigmas" % (len(headings), len(sigmas)))
sigma = max(sigmas)
worst = max(abs((h - truth + 180.0) % 360.0 - 180.0) for h in headings)
print("gpsd ATT: %d headings, worst error %.3f deg, published sigma %.3f deg" %
      (len(headings), worst, sigma))
if worst > 3.0 * sigma:
    sys.exit("FAIL: gpsd heading %.3f deg off the truth, more than 3 sigma (%.3f)" % (worst, sigma))
PY

# The reason for nmea.talker: gpsd 3.22 drops $HEHDT in its packet reader (it takes $HC after
# $H; $HE came in 3.24): with talker HE the $PGYRO of the same run arrive (gpspipe -r), but
# neither the raw $HEHDT nor an ATT report. A newer gpsd may read them: then this part only
# reports what it saw.
: >"$work/gpspipe.out"
"$bin" run --source "file://$work/static.kvh?speed=10" --domain "$domain" --lat 49 --window 10 \
  --sensor-id "gpsd-he-$$" --set noise.gyro_arw_deg_sqrt_h=0.003 --set nmea.enabled=true \
  --set "nmea.destination=udp://127.0.0.1:$udp_port" --set nmea.rate_hz=2 \
  --set nmea.when_not_aligned=silent >/dev/null 2>"$work/run.err" || fail "gyrocompass run (HE)"
sleep 1
he_raw=$(grep -c '^\$HEHDT,' "$work/gpspipe.out" || true)
pgyro_raw=$(grep -c '^\$PGYRO,' "$work/gpspipe.out" || true)
he_att=$(att_count)
[ "$pgyro_raw" -ge 3 ] || fail "talker HE run: gpspipe -r showed $pgyro_raw \$PGYRO sentences"
version=$(cat "$work/gpsd.version")
case "$version" in
  *" 3.22 "*)
    [ "$he_att" -eq 0 ] && [ "$he_raw" -eq 0 ] ||
      fail "gpsd 3.22 read \$HEHDT ($he_raw raw, $he_att ATT); docs/nmea.md says it drops them" ;;
  *) echo "note: $version: $he_raw raw \$HEHDT, $he_att ATT reports" ;;
esac
echo "PASS: $version: IN read within 3 sigma; HE: $he_raw raw, $he_att ATT ($pgyro_raw \$PGYRO)"

#!/usr/bin/env bash
# Measures the link cost of DDS Security (docs/security.md): `gyrocompass run` (simulator, real
# time, Heading + Attitude at 10 Hz, Health at 1 Hz) and one `gyrocompass echo --topic Heading`
# subscriber in a private network namespace, once without and once with DDS Security (a
# scripts/make-security.sh PKI). The bytes and packets sent on the namespace's loopback are read
# at T1 (discovery and, when secured, the authentication handshake done) and at T2.
# Prints one line per mode: bytes up to T1, then bytes/s and packets/s between T1 and T2.
# Needs root (ip netns). Usage: scripts/measure-security-cost.sh BUILD_DIR [T1_S] [T2_S]
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [T1_S] [T2_S]}
t1=${2:-8}
t2=${3:-28}
exe="$build/bin/gyrocompass"
[ -x "$exe" ] || { echo "measure-security-cost: $exe not found" >&2; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
ns="gcsec$$"
cleanup() { ip netns del "$ns" 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
ip netns add "$ns"
ip -n "$ns" link set lo up
"$here/make-security.sh" "$work/pki" >/dev/null
plain_uri="file://$here/../tests/component/cyclonedds-loopback.xml"
p="$work/pki"
# echo has no config file: the topside identity goes into its CYCLONEDDS_URI directly.
topside="<CycloneDDS><Domain id=\"any\"><Security><Authentication><IdentityCA>file:$p/identity_ca.pem</IdentityCA><IdentityCertificate>file:$p/topside_cert.pem</IdentityCertificate><PrivateKey>file:$p/topside_key.pem</PrivateKey></Authentication><AccessControl><PermissionsCA>file:$p/permissions_ca.pem</PermissionsCA><Governance>file:$p/governance.p7s</Governance><Permissions>file:$p/permissions.p7s</Permissions></AccessControl></Security></Domain></CycloneDDS>"

counters() {
  ip netns exec "$ns" sh -c \
    'echo $(cat /sys/class/net/lo/statistics/tx_bytes) $(cat /sys/class/net/lo/statistics/tx_packets)'
}

measure() {  # $1 = label, $2 = echo's CYCLONEDDS_URI, $3.. = extra `run` arguments
  local label=$1 echo_uri=$2
  shift 2
  local duration=$((t2 + 3)) b0 p0 b1 p1 b2 p2
  read -r b0 p0 < <(counters)
  CYCLONEDDS_URI="$echo_uri" ip netns exec "$ns" "$exe" echo --topic Heading --domain 9 \
    --timeout "$duration" >"$work/echo.out" 2>"$work/echo.err" &
  local echo_pid=$!
  CYCLONEDDS_URI="$plain_uri" ip netns exec "$ns" "$exe" run --domain 9 --window 10 \
    --source "sim://?duration=$duration" "$@" >"$work/run.out" 2>"$work/run.err" &
  local run_pid=$!
  sleep "$t1"
  read -r b1 p1 < <(counters)
  sleep $((t2 - t1))
  read -r b2 p2 < <(counters)
  wait "$run_pid" || true
  wait "$echo_pid" || true
  awk -v l="$label" -v b0="$b0" -v b1="$b1" -v b2="$b2" -v p1="$p1" -v p2="$p2" \
      -v dt=$((t2 - t1)) -v t1="$t1" -v n="$(wc -l <"$work/echo.out")" 'BEGIN {
    printf "%-6s first %d s: %7d B | steady: %6.0f B/s = %5.1f kbit/s, %5.1f packets/s | echo: %d Heading\n",
           l, t1, b1 - b0, (b2 - b1) / dt, (b2 - b1) * 8 / dt / 1000, (p2 - p1) / dt, n }'
}

measure plain "$plain_uri"
measure secure "$plain_uri,$topside" --config "$p/gyrocompass.yaml"

#!/usr/bin/env bash
# `gyrocompass monitor` driven in tmux and read off the screen: two `run`s with different
# sensor_ids on DDS domain DOMAIN, the monitor in a detached tmux session (private tmux server),
# `tmux capture-pane -p` polled until both sensor_ids are ALIGNED, then the columns checked.
# Then the same over the tether profile (run --tether, monitor --tether, peers localhost) on
# DOMAIN+1. Then the navigation table on NAV_DOMAIN: a `run` with the filter, pinged by
# `gyrocompass send --topic Velocity|Depth` (a still DVL, a depth sensor), until the monitor
# shows it DVL- and depth-aided with the pings used.
# Usage: monitor_tmux.sh GYROCOMPASS_BINARY CYCLONEDDS_XML DOMAIN NAV_DOMAIN
set -uo pipefail
bin=$1
export CYCLONEDDS_URI="file://$2"
domain=$3
nav_domain=${4:?usage: monitor_tmux.sh GYROCOMPASS_BINARY CYCLONEDDS_XML DOMAIN NAV_DOMAIN}
command -v tmux >/dev/null || { echo "SKIP: tmux not installed (Debian package tmux)"; exit 77; }
work=$(mktemp -d)
sock="gc-monitor-$$"
pids=()
cleanup() {
  rm -f "$work/pinging"
  tmux -L "$sock" kill-server 2>/dev/null
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  echo "--- screen" >&2
  cat "$work/screen" >&2 2>/dev/null
  for f in "$work"/*.err; do [ -s "$f" ] && { echo "--- $f" >&2; tail -5 "$f" >&2; }; done
  exit 1
}

# Column of the header word $2 in the header line of screen file $1 (0-based), and the text of a
# row from that column on.
column_of() { awk -v w="$2" '/^SENSOR_ID/ { print index($0, w) - 1; exit }' "$1"; }
row_of() { grep -m1 "^$2 " "$1"; }
field_at() { # file sensor_id header-word: the word of that row under that header
  local col
  col=$(column_of "$1" "$3")
  row_of "$1" "$2" | cut -c$((col + 1))- | awk '{print $1}'
}

phase() {
  local name=$1 dom=$2 flag=$3
  local a="mon-a-$$" b="mon-b-$$"
  for id in "$a" "$b"; do
    "$bin" run $flag --source 'sim://?duration=300&speed=realtime&heading=45' --window 3 \
      --domain "$dom" --sensor-id "$id" >/dev/null 2>"$work/$name-$id.err" &
    pids+=($!)
  done
  tmux -L "$sock" new-session -d -s "$name" -x 200 -y 40 \
    "exec $bin monitor $flag --domain $dom 2>$work/$name-monitor.err" ||
    fail "$name: tmux new-session"
  local end=$((SECONDS + 120)) ok=0
  while ((SECONDS < end)); do
    sleep 0.5
    tmux -L "$sock" capture-pane -p -t "$name" >"$work/screen" 2>/dev/null || continue
    # Both ALIGNED, and a Health sent after the monitor matched (the tether profile sends Health
    # less often, and the first report of a run predates the monitor's readers).
    if [ "$(field_at "$work/screen" "$a" STATE)" = ALIGNED ] &&
      [ "$(field_at "$work/screen" "$b" STATE)" = ALIGNED ] &&
      [[ "$(field_at "$work/screen" "$a" READERS)" =~ ^[1-9] ]] &&
      [[ "$(field_at "$work/screen" "$b" READERS)" =~ ^[1-9] ]]; then
      ok=1
      break
    fi
  done
  [ $ok = 1 ] || fail "$name: both sensor_ids not ALIGNED with a Health counting the monitor within 120 s"
  grep -q "DDS domain $dom" "$work/screen" || fail "$name: title"
  for id in "$a" "$b"; do
    # HEADING: 45 deg +/- sigma (sim ARW 0.012 deg/sqrt(h), 3 s window: a few deg); the value
    # only has to be plausible here, the accuracy tests check it.
    local col heading sigma
    col=$(column_of "$work/screen" HEADING)
    read -r heading _ sigma < <(row_of "$work/screen" "$id" | cut -c$((col + 1))-)
    awk -v h="$heading" -v s="$sigma" 'BEGIN { exit !(h >= 0 && h < 360 && s > 0 && s < 90) }' ||
      fail "$name: $id heading '$heading' sigma '$sigma'"
    [ "$(field_at "$work/screen" "$id" PROGRESS)" = "100%" ] || fail "$name: $id progress"
    [ "$(field_at "$work/screen" "$id" SOURCE)" = OK ] || fail "$name: $id source state"
    [ "$(field_at "$work/screen" "$id" DEVICE)" = NOT_APPLICABLE ] || fail "$name: $id device"
    local rate
    rate=$(field_at "$work/screen" "$id" RATE_HZ)
    [[ "$rate" =~ ^[0-9]+/1000$ ]] || fail "$name: $id rate '$rate'"
    [ "$(field_at "$work/screen" "$id" ERRORS)" = 0 ] || fail "$name: $id errors"
    # The monitor itself is a Heading and a Health reader of each gyrocompass.
    [[ "$(field_at "$work/screen" "$id" READERS)" =~ ^[1-9][0-9]*/[0-9]+/[1-9][0-9]*$ ]] ||
      fail "$name: $id readers '$(field_at "$work/screen" "$id" READERS)'"
  done
  echo "$name: OK"
  sed -n 1,6p "$work/screen"
  tmux -L "$sock" kill-session -t "$name"
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  pids=()
}

# The navigation table (below the main one, header NAVIGATION): the word of sensor $2's row
# under header word $3, and the whole cell text from there.
nav_cell() {
  awk -v id="$2" -v w="$3" '/^NAVIGATION/ { col = index($0, w); next }
    col && index($0, id " ") == 1 { print substr($0, col); exit }' "$1"
}
nav_field() { nav_cell "$@" | awk '{print $1}'; }

navigation_phase() {
  local dom=$1 id="mon-nav-$$"
  "$bin" run --method filter --source 'sim://?duration=600&speed=realtime&heading=45' --window 3 \
    --domain "$dom" --sensor-id "$id" >/dev/null 2>"$work/nav-run.err" &
  pids+=($!)
  tmux -L "$sock" new-session -d -s nav -x 200 -y 40 \
    "exec $bin monitor --domain $dom 2>$work/nav-monitor.err" || fail "nav: tmux new-session"
  # Pings only once the component has IMU samples (earlier ones are refused by design): its row
  # in the navigation table (a Health saying filter) with a measured rate.
  local end=$((SECONDS + 120)) ok=0
  while ((SECONDS < end)); do
    sleep 0.5
    tmux -L "$sock" capture-pane -p -t nav >"$work/screen" 2>/dev/null || continue
    if [ -n "$(nav_field "$work/screen" "$id" DVL_AIDED)" ] &&
      [[ "$(field_at "$work/screen" "$id" RATE_HZ)" =~ ^[1-9] ]]; then
      ok=1
      break
    fi
  done
  [ $ok = 1 ] || fail "nav: $id not in the navigation table with samples within 120 s"
  # A still DVL and a depth sensor at 20 m, one send after the other, until told to stop; a
  # failed send is recorded.
  touch "$work/pinging"
  (
    while [ -f "$work/pinging" ]; do
      "$bin" send --domain "$dom" --sensor-id "$id" --topic Velocity --velocity-dvl-m-s 0,0,0 \
        --sigma-m-s 0.01 --timeout 20 2>>"$work/nav-send.err" || echo velocity >>"$work/nav-send.failed"
      "$bin" send --domain "$dom" --sensor-id "$id" --topic Depth --depth-m 20 --sigma-m 0.05 \
        --timeout 20 2>>"$work/nav-send.err" || echo depth >>"$work/nav-send.failed"
    done
  ) &
  local pinger=$!
  end=$((SECONDS + 180))
  ok=0
  while ((SECONDS < end)); do
    sleep 0.5
    tmux -L "$sock" capture-pane -p -t nav >"$work/screen" 2>/dev/null || continue
    if [ "$(nav_field "$work/screen" "$id" DVL_AIDED)" = yes ] &&
      [ "$(nav_field "$work/screen" "$id" DEPTH_AIDED)" = yes ] &&
      [[ "$(nav_field "$work/screen" "$id" DVL_USED/GATED/REJ)" =~ ^[1-9][0-9]*/ ]] &&
      [[ "$(nav_field "$work/screen" "$id" DEPTH_USED/GATED/REJ)" =~ ^[1-9][0-9]*/ ]]; then
      ok=1
      break
    fi
  done
  rm -f "$work/pinging"
  wait "$pinger"
  [ $ok = 1 ] || fail "nav: $id not DVL- and depth-aided with pings used within 180 s"
  [ ! -s "$work/nav-send.failed" ] ||
    fail "nav: a send failed: $(sort "$work/nav-send.failed" | uniq -c); $(tail -3 "$work/nav-send.err")"
  # The truth: the IMU is still (speed about 0, a 1 cm/s DVL), it has not moved far from where
  # the filter started, and nothing was refused.
  local speed horizontal sigma
  speed=$(nav_field "$work/screen" "$id" SPEED_M_S)
  awk -v v="$speed" 'BEGIN { exit !(v >= 0 && v < 0.1) }' || fail "nav: speed '$speed'"
  read -r horizontal _ sigma < <(nav_cell "$work/screen" "$id" HORIZONTAL_M)
  awk -v h="$horizontal" -v s="$sigma" 'BEGIN { exit !(h >= 0 && h < 10 && s > 0 && s < 100) }' ||
    fail "nav: horizontal '$horizontal' +/- '$sigma'"
  [[ "$(nav_field "$work/screen" "$id" DVL_USED/GATED/REJ)" =~ /0$ ]] || fail "nav: DVL rejected"
  [[ "$(nav_field "$work/screen" "$id" DEPTH_USED/GATED/REJ)" =~ /0$ ]] || fail "nav: depth rejected"
  echo "navigation: OK"
  grep -A3 "^NAVIGATION" "$work/screen"
  tmux -L "$sock" kill-session -t nav
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  pids=()
}

phase default "$domain" ""
GYROCOMPASS_PEERS=localhost phase tether "$((domain + 1))" --tether
navigation_phase "$nav_domain"
echo PASS

#!/usr/bin/env bash
# Whole-process decode + estimate figure of issue 15: `gyrocompass align --source file://X.kvh` on
# a 20 min 1 kHz recording (simulated here, 1.2 M frames, 43.2 MB) timed against
# `cat X.kvh > /dev/null` of the same file from the page cache, in the same run. Prints one line
# per binary with the mean wall times, frames/s and the align/cat speed ratio (target >= 0.3).
#
# Usage: scripts/bench-align.sh [GYROCOMPASS_BINARY ...]
#   default binary: build-release/bin/gyrocompass (build it with scripts/bench.sh or cmake).
#   Several binaries (e.g. a 'before' build from a temporary git worktree) are measured in the
#   same run against the same cat figure.
#   BENCH_ALIGN_DURATION_S  recording length [s] (default 1200)
#   BENCH_ALIGN_RUNS        runs per command (default 10)
# Uses hyperfine if present (apt-get install hyperfine is tried once, quietly), else bash `time`.
set -euo pipefail
cd "$(dirname "$0")/.."

duration_s=${BENCH_ALIGN_DURATION_S:-1200}
runs=${BENCH_ALIGN_RUNS:-10}
binaries=("$@")
[[ ${#binaries[@]} -gt 0 ]] || binaries=(build-release/bin/gyrocompass)
for binary in "${binaries[@]}"; do
  [[ -x $binary ]] || { echo "bench-align: no executable '$binary'" >&2; exit 1; }
done

if ! command -v hyperfine >/dev/null 2>&1; then
  if [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null 2>&1; then
    apt-get install -y -qq hyperfine >/dev/null 2>&1 || true
  fi
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/gyrocompass-bench-align.XXXXXX")
trap 'rm -rf "$work"' EXIT
recording="$work/recording.kvh"
"${binaries[0]}" simulate --out "$recording" --heading 123.4 --duration "$duration_s" \
  >"$work/simulate.log" 2>&1 || { cat "$work/simulate.log" >&2; exit 1; }
bytes=$(stat -c %s "$recording")
frames=$((bytes / 36))
cat "$recording" >/dev/null  # into the page cache

# mean wall time [s] of a shell command over $runs runs (after one warm-up run)
mean_s() {
  local command=$1
  if command -v hyperfine >/dev/null 2>&1; then
    hyperfine --warmup 1 --runs "$runs" --export-json "$work/h.json" --style none \
      "$command" >/dev/null 2>&1
    python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['results'][0]['mean'])" \
      "$work/h.json"
  else
    bash -c "$command" >/dev/null 2>&1
    local start end
    start=$(date +%s.%N)
    for ((i = 0; i < runs; ++i)); do bash -c "$command" >/dev/null 2>&1; done
    end=$(date +%s.%N)
    python3 -c "import sys; print((float(sys.argv[2]) - float(sys.argv[1])) / int(sys.argv[3]))" \
      "$start" "$end" "$runs"
  fi
}

tool=$(command -v hyperfine >/dev/null 2>&1 && echo "hyperfine $(hyperfine --version | cut -d' ' -f2)" || echo "bash time loop")
echo "bench-align: $(date -u +%Y-%m-%dT%H:%MZ), $(git rev-parse --short HEAD), load average $(cut -d' ' -f1-3 /proc/loadavg), $tool, $runs runs"
echo "bench-align: recording ${duration_s} s at 1 kHz, $frames frames, $bytes bytes"
cat_s=$(mean_s "cat '$recording' > /dev/null")
python3 -c "import sys; s=float(sys.argv[1]); print(f'cat: {s*1e3:.2f} ms, {int(sys.argv[2])/s/1e6:.1f} M frames/s')" \
  "$cat_s" "$frames"
for binary in "${binaries[@]}"; do
  # the binary must decode every frame: check once that align saw them all
  "$binary" align --source "file://$recording" --json >"$work/align.json"
  python3 -c "
import json, sys
read = json.load(open(sys.argv[1]))['samples_read']
if read != int(sys.argv[2]):
    sys.exit(f'bench-align: {sys.argv[3]} read {read} of {sys.argv[2]} frames')
" "$work/align.json" "$frames" "$binary"
  align_s=$(mean_s "'$binary' align --source 'file://$recording' > /dev/null")
  python3 -c "
import sys
a, c, n = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
print(f'{sys.argv[4]}: align {a*1e3:.1f} ms, {n/a/1e6:.2f} M frames/s, {c/a:.3f} x the speed of cat')
" "$align_s" "$cat_s" "$frames" "$binary"
done

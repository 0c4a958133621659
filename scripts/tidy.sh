#!/usr/bin/env bash
# Runs clang-tidy 14 (.clang-tidy: naming, bugprone, performance, a modernize subset) over
# sources in compile_commands.json, two files at a time. Any finding fails (WarningsAsErrors).
# The headers of the libraries are checked through the sources that include them.
#
# By default the DDS-free libraries that the next issues change: estimator/, common/ (through
# its users), component/{config,nmea,runtime,tools}/ (41 files, about 4 minutes of CPU:
# measured 10 min 45 s wall with -j1 on a 2-core machine shared with two other builds, so
# 2-3 minutes with -j2 on idle cores). --all adds hal/, the DDS component
# and the executable (about 4 times as long). Tests, benchmarks and fuzzers are not checked.
#
# Usage: scripts/tidy.sh [--all] [build dir]   default: build (configure first: cmake --preset ci)
set -euo pipefail
cd "$(dirname "$0")/.."

scope="estimator|component/(config|nmea|runtime|tools)"
if [ "${1:-}" = "--all" ]; then
  scope="hal|estimator|component"
  shift
fi
build_dir=${1:-build}
if [ ! -f "$build_dir/compile_commands.json" ]; then
  echo "tidy: no $build_dir/compile_commands.json; configure first (cmake --preset ci)" >&2
  exit 2
fi
run_tidy=${RUN_CLANG_TIDY:-run-clang-tidy-14}
jobs=${GYROCOMPASS_TIDY_JOBS:-2}
# The idl-generated headers must exist before their users can be parsed.
cmake --build "$build_dir" --target gyrocompass_idl >/dev/null
start=$SECONDS
"$run_tidy" -quiet -p "$build_dir" -j "$jobs" -clang-tidy-binary clang-tidy-14 \
  "^$(pwd)/($scope)/.*\.cpp$" >"$build_dir/tidy.log" 2>&1 || {
  grep -E 'warning:|error:' "$build_dir/tidy.log" | sort -u | head -50
  echo "tidy: findings above (full output: $build_dir/tidy.log)" >&2
  exit 1
}
echo "tidy: clean in $((SECONDS - start)) s"

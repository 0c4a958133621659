#!/usr/bin/env bash
# Sets up, builds, and runs the component on the embedded default source (a simulated
# KVH 1750 at 49 deg N, heading 0 deg by default, in real time): you see the alignment progress
# and the heading converging, published on DDS domain 0. Extra arguments go to `gyrocompass run`,
# e.g. scripts/demo.sh --source 'sim://?heading=123.4&duration=45'
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
build_dir=${GYROCOMPASS_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build_dir" -j"$(nproc 2>/dev/null || echo 2)" --target gyrocompass
exec "$build_dir/bin/gyrocompass" run "$@"

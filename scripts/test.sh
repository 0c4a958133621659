#!/usr/bin/env bash
# Sets up (installs missing Debian packages), builds and runs every test.
# Usage: scripts/test.sh [extra ctest args]     e.g. scripts/test.sh -L estimator
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
build_dir=${GYROCOMPASS_BUILD_DIR:-build}
jobs=$(nproc 2>/dev/null || echo 2)

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGYROCOMPASS_BUILD_TESTS=ON \
  -DGYROCOMPASS_WARNINGS_AS_ERRORS=ON
cmake --build "$build_dir" -j"$jobs"
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 600 "$@"

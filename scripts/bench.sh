#!/usr/bin/env bash
# Builds (Release) and runs the benchmarks; prints the table that docs/performance.md quotes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build_dir=${GYROCOMPASS_BENCH_DIR:-build-release}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DGYROCOMPASS_BUILD_TESTS=ON >/dev/null
cmake --build "$build_dir" -j"$(nproc 2>/dev/null || echo 2)" --target gyrocompass_bench
"$build_dir/bin/gyrocompass_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"

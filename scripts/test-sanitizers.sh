#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer (gcc) in its own
# build directory and runs ctest there. Any report fails the run (no recovery from UB).
# Usage: scripts/test-sanitizers.sh [extra ctest args]     e.g. scripts/test-sanitizers.sh -L hal
#   GYROCOMPASS_SANITIZE_DIR  build directory (default build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

build_dir=${GYROCOMPASS_SANITIZE_DIR:-build-asan}
jobs=$(nproc 2>/dev/null || echo 2)
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGYROCOMPASS_BUILD_TESTS=ON \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build_dir" -j"$jobs"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 900 "$@"

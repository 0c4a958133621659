#!/usr/bin/env bash
# Sets up (installs missing Debian packages), builds and runs every test.
#
# The suite is built with clang, AddressSanitizer and UndefinedBehaviorSanitizer (-O1, asserts
# on): any out-of-bounds access, use after free, leak or undefined behaviour fails the test that
# hit it, and nothing recovers from a report. One build serves both purposes, the tests and the
# sanitizers, which keeps CI within its budget (docs/performance.md lists the times).
#
# Usage: scripts/test.sh [extra ctest args]     e.g. scripts/test.sh -L estimator
# Env:   GYROCOMPASS_SANITIZE=0   a plain gcc RelWithDebInfo build instead (no sanitizers)
#        GYROCOMPASS_BUILD_DIR    build directory (default build-asan; build with SANITIZE=0)
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
sanitize=${GYROCOMPASS_SANITIZE:-1}

config=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DGYROCOMPASS_BUILD_TESTS=ON
        -DGYROCOMPASS_WARNINGS_AS_ERRORS=ON)
if [ "$sanitize" = "1" ]; then
  build_dir=${GYROCOMPASS_BUILD_DIR:-build-asan}
  flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  link="-fsanitize=address,undefined"
  config+=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
           "-DCMAKE_C_FLAGS=$flags" "-DCMAKE_CXX_FLAGS=$flags"
           "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only"
           "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only"
           "-DCMAKE_EXE_LINKER_FLAGS=$link" "-DCMAKE_SHARED_LINKER_FLAGS=$link")
  # Leaks are fatal; the stack is checked for use after return; a report aborts the process.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  echo "test: clang + ASan + UBSan build in $build_dir"
else
  build_dir=${GYROCOMPASS_BUILD_DIR:-build}
  echo "test: plain build in $build_dir (GYROCOMPASS_SANITIZE=0)"
fi

cmake -S . -B "$build_dir" "${config[@]}" >/dev/null
build_start=$SECONDS
cmake --build "$build_dir" -j"$jobs"
echo "test: built in $((SECONDS - build_start)) s"
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 600 "$@"

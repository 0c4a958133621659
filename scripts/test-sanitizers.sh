#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer + UndefinedBehaviorSanitizer (gcc) in its own build
# directory and runs ctest there. Any report fails the run (no recovery from UB, leaks fatal).
# Usage: scripts/test-sanitizers.sh [--core] [extra ctest args]
#   (default)  every test
#   --core     the in-process suites of the libraries without DDS (hal, estimator,
#              calibration, nmea): the code that parses untrusted bytes and the numerics, without the DDS component and the
#              process-level suites (cli, e2e, acceptance, accuracy, tether, interop, install);
#              this is what .ci/run uses, to keep CI within its time budget
#   GYROCOMPASS_SANITIZE_DIR  build directory (default build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

core=0
if [ "${1:-}" = "--core" ]; then core=1; shift; fi
build_dir=${GYROCOMPASS_SANITIZE_DIR:-build-asan}
jobs=$(nproc 2>/dev/null || echo 2)
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGYROCOMPASS_BUILD_TESTS=ON \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
if [ "$core" -eq 1 ]; then
  labels='^(hal|estimator|calibration|nmea)$'
  # every test executable whose first label is one of those (gyrocompass_add_gtest blocks)
  targets=$(awk '/gyrocompass_add_gtest\(/ { sub(/.*gyrocompass_add_gtest\(/, ""); name = $1 }
    name != "" && /LABELS/ { l = $0; sub(/.*LABELS +"?/, "", l); split(l, a, /[ ;")]/);
      if (a[1] ~ /^(hal|estimator|calibration|nmea)$/ && l !~ /e2e/) print name; name = "" }' \
    tests/*/CMakeLists.txt | sort -u)
  # shellcheck disable=SC2086
  cmake --build "$build_dir" -j"$jobs" --target $targets
  # tests of executables in other label groups are not built: leave them out, not failed
  ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 900 -L "$labels" \
    -LE e2e -E '_NOT_BUILT' "$@"
else
  cmake --build "$build_dir" -j"$jobs"
  ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 900 "$@"
fi

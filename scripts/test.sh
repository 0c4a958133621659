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
#        GYROCOMPASS_ALLOW_SKIPS=1  list skipped tests but do not fail on them (a developer
#                                 machine without root, vcan, ...; never in CI)
#
# Both presets set GYROCOMPASS_REQUIRE_ALL=ON: a missing test dependency (Fast DDS, the DDS
# Security plugins, gpsd, tmux, ...) fails at configure time and names its Debian package.
# ctest runs with --no-tests=error; afterwards every skipped test is printed with its reason,
# and a skip that tests/skip-allowlist.txt does not list fails this script (docs/testing.md).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
sanitize=${GYROCOMPASS_SANITIZE:-1}

# The flags live in CMakePresets.json: "asan" (clang, ASan + UBSan, -O1) and "ci" (gcc
# RelWithDebInfo); both build the tests with warnings as errors.
if [ "$sanitize" = "1" ]; then
  preset=asan
  build_dir=${GYROCOMPASS_BUILD_DIR:-build-asan}
  # Leaks are fatal; the stack is checked for use after return; a report aborts the process.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  echo "test: clang + ASan + UBSan build in $build_dir (preset asan)"
else
  preset=ci
  build_dir=${GYROCOMPASS_BUILD_DIR:-build}
  echo "test: plain build in $build_dir (GYROCOMPASS_SANITIZE=0, preset ci)"
fi

# Configure output is kept: a missing dependency's error must be seen.
configure_log=$(mktemp /tmp/gyrocompass-configure.XXXXXX)
junit=$(mktemp /tmp/gyrocompass-ctest.XXXXXX)
trap 'rm -f "$configure_log" "$junit"' EXIT
if ! cmake --preset "$preset" -B "$build_dir" >"$configure_log" 2>&1; then
  cat "$configure_log" >&2
  echo "test: configure failed (preset $preset)" >&2
  exit 1
fi
grep -A3 "CMake Warning" "$configure_log" >&2 || true
build_start=$SECONDS
cmake --build "$build_dir" -j"$jobs"
echo "test: built in $((SECONDS - build_start)) s"
rc=0
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 600 --no-tests=error \
  --output-junit "$junit" --test-output-size-passed 65536 "$@" || rc=$?
# Every skip, with its reason; one not on the allow-list fails the run.
skip_args=()
if [ "${GYROCOMPASS_ALLOW_SKIPS:-0}" = "1" ]; then skip_args=(--report-only); fi
python3 scripts/ctest-skips.py "$junit" tests/skip-allowlist.txt "${skip_args[@]}" || {
  [ "$rc" -ne 0 ] || rc=1
  echo "test: a test was skipped that must run here (tests/skip-allowlist.txt, docs/testing.md)" >&2
}
exit "$rc"

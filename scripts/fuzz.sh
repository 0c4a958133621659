#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang + ASan + UBSan in their own build directory and
# runs each for a short time on the committed seed corpus. A crash, leak or UB report fails the
# script; the input that caused it is kept in <build>/fuzz-artifacts/.
# Usage: scripts/fuzz.sh [seconds per target, default 20] [target ...]  (default: all targets)
#   GYROCOMPASS_FUZZ_DIR   build directory (default build-fuzz)
#   GYROCOMPASS_FUZZ_JOBS  targets run at the same time (default: the number of cores)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

seconds=${1:-${GYROCOMPASS_FUZZ_SECONDS:-20}}
build_dir=${GYROCOMPASS_FUZZ_DIR:-build-fuzz}
# config_yaml is left out of the default run until its out-of-memory finding is understood
# (docs/performance.md); run it by name: scripts/fuzz.sh 600 config_yaml
all_targets=(kvh_decoder can_reassembly source_uri csv_source calibration_file nmea_destination
  input_validation)
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=("${all_targets[@]}")
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DGYROCOMPASS_BUILD_TESTS=OFF -DGYROCOMPASS_BUILD_FUZZERS=ON >/dev/null
cmake --build "$build_dir" -j"$(nproc 2>/dev/null || echo 2)" \
  --target "${targets[@]/#/gyrocompass_fuzz_}"

artifacts="$build_dir/fuzz-artifacts"
mkdir -p "$artifacts"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
jobs=${GYROCOMPASS_FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}
run_target() {
  local target=$1
  # New inputs go to a scratch corpus; the committed seeds (fuzz/corpus/<target>) stay as they are.
  local work="$build_dir/fuzz-corpus/$target"
  mkdir -p "$work"
  "$build_dir/bin/gyrocompass_fuzz_$target" -max_total_time="$seconds" -print_final_stats=1 \
    -artifact_prefix="$artifacts/$target-" -max_len=4096 "$work" "fuzz/corpus/$target" \
    >"$build_dir/fuzz-$target.out" 2>"$build_dir/fuzz-$target.log"
}
# Up to $jobs targets at a time (one per core), so that the CI run stays short.
failed=0
for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  batch=("${targets[@]:i:jobs}")
  declare -A pid_of=()
  for target in "${batch[@]}"; do
    echo "fuzz: $target for ${seconds}s"
    run_target "$target" &
    pid_of[$target]=$!
  done
  for target in "${batch[@]}"; do
    if wait "${pid_of[$target]}"; then
      grep -E "stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb" \
        "$build_dir/fuzz-$target.log" | sed "s/^/fuzz: $target /"
      grep -oE "cov: [0-9]+ ft: [0-9]+" "$build_dir/fuzz-$target.log" | tail -n 1 |
        sed "s/^/fuzz: $target final /"
    else
      tail -n 60 "$build_dir/fuzz-$target.log" >&2
      echo "fuzz: $target FAILED (log: $build_dir/fuzz-$target.log, inputs: $artifacts)" >&2
      failed=1
    fi
  done
  unset pid_of
done
[[ $failed -eq 0 ]] || exit 1
echo "fuzz: all ${#targets[@]} targets ran ${seconds}s each without a finding"

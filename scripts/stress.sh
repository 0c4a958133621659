#!/usr/bin/env bash
# Runs the timing-sensitive tests RUNS times (default 10) beside two busy loops (two more
# runnable processes on top of ctest -j2: load about 4 on a 2-core machine) and reports, per
# test, how many runs it passed. Exit 1 if any test failed in any run (docs/performance.md has
# the figures, docs/testing.md the method).
#
# Usage: scripts/stress.sh [-n RUNS] [-L LABEL_REGEX] [-R TEST_REGEX] [-j JOBS] [BUILD_DIR]
#   BUILD_DIR  an already built tree (default build; build-asan for the sanitized suite)
#   -L         ctest labels (default: the wall-clock ones, io|e2e|component|redundancy|security|tether)
#   -R         restrict further to tests matching this regex (ctest -R)
# On a shared machine run it niced: `nice -n 10 scripts/stress.sh`; the busy loops inherit it.
set -euo pipefail
cd "$(dirname "$0")/.."

runs=10
labels='io|e2e|component|redundancy|security|tether'
regex=
jobs=2
while getopts "n:L:R:j:" opt; do
  case $opt in
    n) runs=$OPTARG ;;
    L) labels=$OPTARG ;;
    R) regex=$OPTARG ;;
    j) jobs=$OPTARG ;;
    *) sed -n 2,12p "$0" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
build_dir=${1:-build}
[ -f "$build_dir/CTestTestfile.cmake" ] || { echo "stress: $build_dir is not a built tree" >&2; exit 2; }

work=$(mktemp -d /tmp/gyrocompass-stress.XXXXXX)
busy=()
cleanup() {
  for pid in "${busy[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${busy[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
for _ in 1 2; do
  bash -c 'while :; do :; done' &
  busy+=($!)
done
echo "stress: $runs run(s) of labels /$labels/${regex:+ tests /$regex/} in $build_dir, ctest -j$jobs," \
  "beside 2 busy loops (pids ${busy[*]})"

ctest_args=(--test-dir "$build_dir" -L "$labels" -j"$jobs" --timeout 600 --no-tests=error
  --output-on-failure
  --test-output-size-passed 65536)
[ -n "$regex" ] && ctest_args+=(-R "$regex")
start=$SECONDS
for i in $(seq "$runs"); do
  run_start=$SECONDS
  rc=0
  ctest "${ctest_args[@]}" --output-junit "$work/run-$i.xml" >"$work/run-$i.log" 2>&1 || rc=$?
  load=$(cut -d' ' -f1 /proc/loadavg)
  echo "stress: run $i/$runs: ctest exit $rc in $((SECONDS - run_start)) s (load $load):" \
    "$(grep -E '^[0-9]+% tests passed' "$work/run-$i.log" || echo 'no summary')"
  if [ "$rc" -ne 0 ]; then
    grep -E '\*\*\*Failed|\*\*\*Timeout|\(Failed\)|\(Timeout\)' "$work/run-$i.log" | sed 's/^/stress:   /' || true
    mkdir -p "$build_dir/stress-logs"
    cp "$work/run-$i.log" "$build_dir/stress-logs/run-$i.log"
  fi
done
echo "stress: $runs run(s) in $((SECONDS - start)) s"

python3 - "$runs" "$work"/run-*.xml <<'PY'
import sys
import xml.etree.ElementTree as ET
runs = int(sys.argv[1])
passed, skipped, seen = {}, {}, {}
for path in sys.argv[2:]:
    for case in ET.parse(path).getroot().iter("testcase"):
        name, status = case.get("name"), case.get("status")
        seen[name] = seen.get(name, 0) + 1
        if status == "run":
            passed[name] = passed.get(name, 0) + 1
        elif status in ("notrun", "disabled"):
            skipped[name] = skipped.get(name, 0) + 1
bad = [n for n in seen if passed.get(n, 0) + skipped.get(n, 0) < runs]
for name in sorted(seen, key=lambda n: (passed.get(n, 0), n)):
    if name in bad or skipped.get(name):
        print("stress: %-70s passed %2d/%d%s" % (name, passed.get(name, 0), runs,
              ", skipped %d" % skipped[name] if skipped.get(name) else ""))
print("stress: %d test(s), %d passed %d/%d, %d failed at least once" %
      (len(seen), len(seen) - len(bad), runs, runs, len(bad)))
sys.exit(1 if bad else 0)
PY

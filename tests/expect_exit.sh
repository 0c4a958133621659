#!/usr/bin/env bash
# Runs a command that must fail in a given way: its exit code must be EXPECTED and its output
# (stdout and stderr) must match the extended regular expression REGEX. Unlike ctest's
# PASS_REGULAR_EXPRESSION, which ignores the exit code, a crash, a sanitizer report (their exit
# codes differ) or a success with the right text fails.
# Usage: expect_exit.sh EXPECTED REGEX COMMAND [ARGS...]
set -uo pipefail
expected=${1:?usage: expect_exit.sh EXPECTED REGEX COMMAND [ARGS...]}
regex=${2:?usage: expect_exit.sh EXPECTED REGEX COMMAND [ARGS...]}
shift 2
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" -ne "$expected" ]; then
  echo "expect_exit: exit code $rc, expected $expected: $*"
  exit 1
fi
if ! grep -qE -- "$regex" <<<"$out"; then
  echo "expect_exit: output does not match /$regex/: $*"
  exit 1
fi
echo "expect_exit: exit $rc and /$regex/ as expected"

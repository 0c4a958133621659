# shellcheck shell=bash
# Sourced by the CLI tests (tests/component/aiding_cli.sh, inputs_cli.sh): the end of their
# gyrocompass child processes.

# stop_child VAR NAME: SIGTERM to the child whose pid is in $VAR, waits for it and empties VAR
# (so that the caller's cleanup leaves it alone); the caller's fail() unless it exited 0.
stop_child() {
  local var=$1 name=$2 pid=${!1} rc=0
  kill -TERM "$pid" 2>/dev/null || true
  wait "$pid" || rc=$?
  printf -v "$var" '%s' ''
  [ "$rc" -eq 0 ] || fail "$name exited $rc"
}

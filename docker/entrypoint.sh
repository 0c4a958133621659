#!/bin/sh
# Container entrypoint: `gyrocompass run` from the environment (see docker/Dockerfile), extra
# arguments appended (e.g. `--window 60` or `--set nmea.enabled=true`).
set -eu
set -- --config "${GYROCOMPASS_CONFIG:-/etc/gyrocompass/gyrocompass.yaml}" "$@"
[ -n "${GYROCOMPASS_SOURCE:-}" ] && set -- "$@" --source "${GYROCOMPASS_SOURCE}"
[ -n "${GYROCOMPASS_DOMAIN:-}" ] && set -- "$@" --domain "${GYROCOMPASS_DOMAIN}"
if [ -z "${CYCLONEDDS_URI:-}" ] && [ "${GYROCOMPASS_TETHER:-0}" = "1" ]; then
  export CYCLONEDDS_URI=file:///usr/share/gyrocompass/cyclonedds-tether.xml
fi
exec /usr/bin/gyrocompass run "$@"

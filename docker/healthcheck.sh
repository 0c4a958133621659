#!/bin/sh
# HEALTHCHECK: one Health sample on the component's DDS domain within 5 s.
set -eu
domain="${GYROCOMPASS_DOMAIN:-}"
if [ -z "$domain" ]; then
  domain=$(sed -n 's/^[[:space:]]*domain_id:[[:space:]]*\([0-9]*\).*/\1/p' \
    "${GYROCOMPASS_CONFIG:-/etc/gyrocompass/gyrocompass.yaml}" 2>/dev/null | head -n 1)
fi
if [ -z "${CYCLONEDDS_URI:-}" ] && [ "${GYROCOMPASS_TETHER:-0}" = "1" ]; then
  export CYCLONEDDS_URI=file:///usr/share/gyrocompass/cyclonedds-tether.xml
fi
exec /usr/bin/gyrocompass echo --topic Health --count 1 --timeout 5 --domain "${domain:-0}" >/dev/null

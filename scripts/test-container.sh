#!/usr/bin/env bash
# Container test: builds docker/Dockerfile with podman on a locally made Debian 12 base image,
# runs the image on the simulator source (host network, a DDS domain of its own) and checks
# FROM THE HOST that Heading arrives and reaches ALIGNED near the simulated heading.
#
# Usage: scripts/test-container.sh            (as root; installs podman/debootstrap/runc if missing)
#        scripts/test-container.sh --prepare  only steps 1-2 (tools and the base image), so that a
#                                             caller can run the slow debootstrap in the background
# Env:   GYROCOMPASS_HOST_BUILD  build dir with bin/gyrocompass for the host side (default: build;
#                                configured and built (target gyrocompass only) when missing)
#        GYROCOMPASS_BASE_CACHE  cache of the debootstrapped rootfs tarball
#                                (default /var/cache/gyrocompass/bookworm-minbase.tar)
# Exit:  0 pass, 1 fail, 77 skipped only for a cause detected before the build and named: not
#        root, podman/debootstrap/runc not installable, podman info failing, no CAP_SYS_ADMIN,
#        no mount/PID namespaces, debootstrap or podman import failing. A failing podman build or
#        podman run is a failure.
set -uo pipefail

cd "$(dirname "$0")/.."
prepare_only=0
if [ "${1:-}" = "--prepare" ]; then prepare_only=1; fi
repo=$(pwd)
start_s=$(date +%s)
image=localhost/gyrocompass:test
base=localhost/debian:bookworm
cache=${GYROCOMPASS_BASE_CACHE:-/var/cache/gyrocompass/bookworm-minbase.tar}
host_build=${GYROCOMPASS_HOST_BUILD:-build}
domain=$(( 120 + $$ % 100 ))   # 120..219: apart from the e2e tests' domains
name=gyrocompass-test-$$
heading=77.7
work=$(mktemp -d /tmp/gyrocompass-container.XXXXXX)
podman_run=(podman --runtime runc --cgroup-manager cgroupfs)

log() { echo "test-container: $*"; }
elapsed() { echo $(( $(date +%s) - start_s )); }
skip() { log "SKIPPED: $*"; exit 77; }
fail() { log "FAIL: $* ($(elapsed) s)"; exit 1; }
cleanup() {
  "${podman_run[@]}" rm -f "$name" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

# 1. Tools.
[ "$(id -u)" -eq 0 ] || skip "needs root (debootstrap, podman import)"
missing=()
for tool in podman:podman debootstrap:debootstrap runc:runc; do
  command -v "${tool%%:*}" >/dev/null 2>&1 || missing+=("${tool#*:}")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}"; } \
    >"$work/apt.log" 2>&1 || skip "cannot install ${missing[*]}: $(tail -n 2 "$work/apt.log" | tr '\n' ' ')"
fi
podman info >"$work/info.log" 2>&1 || skip "podman info fails: $(tail -n 3 "$work/info.log" | tr '\n' ' ')"
# The causes for which podman cannot run on a machine, each detected here and named. Any later
# failure of podman build or podman run is a failure, never a skip.
cap_eff=$(sed -n 's/^CapEff:[[:space:]]*//p' /proc/self/status)
if [ -n "$cap_eff" ] && (( (16#$cap_eff >> 21 & 1) == 0 )); then
  skip "no CAP_SYS_ADMIN (CapEff $cap_eff; an unprivileged container): podman cannot mount"
fi
if ! unshare --mount --pid --fork --mount-proc true 2>"$work/unshare.log"; then
  skip "cannot create mount and PID namespaces: unshare: $(tr '\n' ' ' <"$work/unshare.log")"
fi

# 2. Base image: a debootstrapped minbase bookworm, cached as a tarball.
if ! podman image exists "$base"; then
  if [ ! -s "$cache" ]; then
    log "debootstrap minbase bookworm (once; cached in $cache)"
    phase_start=$(date +%s)
    mkdir -p "$(dirname "$cache")"
    rootfs="$work/rootfs"
    debootstrap --variant=minbase bookworm "$rootfs" http://deb.debian.org/debian \
      >"$work/debootstrap.log" 2>&1 \
      || skip "debootstrap failed: $(tail -n 3 "$work/debootstrap.log" | tr '\n' ' ')"
    tar -C "$rootfs" -cf "$cache.tmp" . && mv "$cache.tmp" "$cache" || fail "cannot write $cache"
    rm -rf "$rootfs"
    log "debootstrap + tar: $(( $(date +%s) - phase_start )) s"
  fi
  log "importing $cache as $base"
  podman import "$cache" "$base" >"$work/import.log" 2>&1 \
    || skip "podman import failed: $(tail -n 3 "$work/import.log" | tr '\n' ' ')"
fi
# FROM debian:bookworm resolves to this local image (no registry is reachable here).
podman tag "$base" docker.io/library/debian:bookworm || fail "podman tag"
if [ "$prepare_only" -eq 1 ]; then
  log "base image $base ready ($(elapsed) s)"
  exit 0
fi

# 3. Build the image from the sources as the work tree has them (tracked and new files, as git
#    sees them; no build directories).
log "building $image (Release, target gyrocompass, -j$(nproc))"
mkdir -p "$work/context"
git ls-files -z --cached --others --exclude-standard \
  | while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done \
  | tar --null -T - -cf - | tar -C "$work/context" -xf - || fail "cannot stage the build context"
build_start=$(date +%s)
if ! podman build --isolation chroot --pull=never --format docker \
      --from "$base" --build-arg BASE_IMAGE="$base" \
      -f "$work/context/docker/Dockerfile" -t "$image" "$work/context" >"$work/build.log" 2>&1; then
  tail -n 40 "$work/build.log"
  fail "podman build failed"
fi
log "image built in $(( $(date +%s) - build_start )) s ($(podman image inspect "$image" --format '{{.Size}}' 2>/dev/null) bytes)"

# 4. The host side: gyrocompass echo from a host build.
host_bin="$host_build/bin/gyrocompass"
if [ ! -x "$host_bin" ]; then
  log "building the host gyrocompass in $host_build"
  { cmake -S . -B "$host_build" -DCMAKE_BUILD_TYPE=Release >/dev/null && \
    cmake --build "$host_build" --parallel 2 --target gyrocompass >/dev/null; } || fail "host build failed"
fi

# 5. Run the container on the simulator: a 5 s window so that ALIGNED comes quickly.
run_start=$(date +%s)
source_uri="sim://?heading=${heading}&pitch=2&roll=-1&duration=120&speed=realtime"
log "running $image on DDS domain $domain: $source_uri"
if ! "${podman_run[@]}" run -d --name "$name" --network host \
      --ulimit nofile=1024:1024 --ulimit nproc=1024:1024 \
      -e GYROCOMPASS_SOURCE="$source_uri" -e GYROCOMPASS_DOMAIN="$domain" \
      "$image" --window 5 >"$work/run.log" 2>&1; then
  cat "$work/run.log"
  fail "podman run failed"
fi

# 6. From the host: Heading arrives, then ALIGNED within 3 sigma (its own heading_std_rad) of
#    the truth.
if ! "$host_bin" echo --topic Heading --count 1 --timeout 60 --domain "$domain" >"$work/first.json" 2>"$work/echo.err"; then
  "${podman_run[@]}" logs "$name" 2>&1 | tail -n 20
  cat "$work/echo.err"
  fail "no Heading from the container on domain $domain"
fi
log "first Heading: $(cat "$work/first.json")"
"$host_bin" echo --topic Heading --count 150 --timeout 30 --domain "$domain" >"$work/heading.json" 2>"$work/echo.err" || true
aligned=$(grep '"state":"ALIGNED"' "$work/heading.json" | tail -n 1)
[ -n "$aligned" ] || { tail -n 3 "$work/heading.json"; fail "Heading never ALIGNED"; }
got=$(sed -n 's/.*"heading_deg":\([-0-9.e+]*\).*/\1/p' <<<"$aligned")
sigma_rad=$(sed -n 's/.*"heading_std_rad":\([-0-9.e+]*\).*/\1/p' <<<"$aligned")
[ -n "$got" ] && [ -n "$sigma_rad" ] || fail "cannot read heading_deg/heading_std_rad from: $aligned"
sigma_deg=$(awk -v s="$sigma_rad" 'BEGIN { printf "%.3f", s * 180 / 3.14159265358979 }')
awk -v g="$got" -v t="$heading" -v s="$sigma_deg" \
  'BEGIN { d = g - t; if (d < 0) d = -d; exit !(s > 0 && s < 5 && d < 3 * s) }' \
  || fail "ALIGNED heading $got deg, simulated $heading deg, sigma $sigma_deg deg: not within 3 sigma"
log "ALIGNED Heading from the container: $got deg (simulated $heading deg, sigma $sigma_deg deg)"
user=$("${podman_run[@]}" exec "$name" id -un 2>/dev/null || echo "?")
[ "$user" = "gyrocompass" ] || fail "the component runs as '$user', not the unprivileged gyrocompass user"
log "run + checks: $(( $(date +%s) - run_start )) s"
log "PASS in $(elapsed) s (component user: $user)"

#!/usr/bin/env bash
# Installs the Debian 12 packages gyrocompass needs, only those that are missing.
# Usage: scripts/setup.sh               (as root, or with sudo available)
#        scripts/setup.sh --build-only  only what building the gyrocompass executable needs
#                                       (the container's build stage, docker/Dockerfile)
set -euo pipefail

# Building the gyrocompass executable and libraries (GYROCOMPASS_BUILD_TESTS=OFF).
build_packages=(
  build-essential cmake pkg-config
  cyclonedds-dev cyclonedds-tools
  libeigen3-dev libgeographiclib-dev
  libcli11-dev libyaml-cpp-dev libspdlog-dev nlohmann-json3-dev
)
# Everything else: tests, benchmarks, fuzzing, plots, network test tools, the real NMEA
# clients of the client tests (gpsd, gpspipe, pynmea2) and tmux (the monitor test).
packages=(
  "${build_packages[@]}"
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev iproute2 python3
  gnuplot-nox
  libfastrtps-dev fastddsgen default-jre-headless openssl
  gpsd gpsd-clients python3-nmea2 tmux
)
if [ "${1:-}" = "--build-only" ]; then
  packages=("${build_packages[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs the Debian 12 packages Pelorus needs, but only those that are missing.
# Safe to run repeatedly; needs root (or sudo) only when something is missing.
set -euo pipefail
PKGS=(
  cmake ninja-build g++ pkg-config ccache git
  libeigen3-dev libboost-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpcap-dev zlib1g-dev
  clang libc++-dev libc++abi-dev libclang-rt-14-dev
  python3 python3-nmea2 gpsd gpsd-clients
  valgrind
  libfastrtps-dev libfastcdr-dev iproute2
  librsvg2-dev libcairo2-dev
  libzstd-dev liblz4-dev nlohmann-json3-dev nodejs
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Debian's nodejs comes without npm (the Signal K end-to-end test installs its server with it);
# a nodejs from elsewhere may bring its own npm, which a Debian npm package would conflict with.
command -v npm >/dev/null || missing+=(npm)
if ((${#missing[@]})); then
  echo "setup-deps: installing ${missing[*]}" >&2
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

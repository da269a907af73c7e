#!/usr/bin/env bash
# Installs the Debian 12 packages flange builds with (only those missing).
set -euo pipefail
packages=(
  build-essential cmake pkg-config clang-format
  libeigen3-dev libhdf5-dev libsundials-dev libcgal-dev libceres-dev
  libosmesa6-dev libcairo2-dev libfftw3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev libmuparser-dev nlohmann-json3-dev
  libopenmpi-dev openmpi-bin libdeflate-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

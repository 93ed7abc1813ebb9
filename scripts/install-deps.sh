#!/usr/bin/env bash
# Installs every build, test and plotting dependency of mtsflow from Debian 12 packages.
# Idempotent: packages already present are skipped, and nothing is done when all are there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git clang-format
  libtbb-dev libeigen3-dev libembree-dev libvtk9-dev libhdf5-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libtomlplusplus-dev
  libspdlog-dev libfmt-dev libgmsh-dev
  python3 python3-matplotlib python3-numpy
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs the Debian packages the build needs, and only those that are missing.
# Idempotent: when everything is present it returns after one dpkg query.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libboost-dev libboost-filesystem-dev libboost-system-dev
  libtomlplusplus-dev nlohmann-json3-dev libbz2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfcl-dev libccd-dev libbullet-dev libode-dev
  libassimp-dev libcoin-dev libsoqt520-dev
  libopenscenegraph-dev qtbase5-dev
  libqhull-dev liborocos-kdl-dev zlib1g-dev libompl-dev
  libopenmpi-dev openmpi-bin
  xvfb xauth libgl1-mesa-dri libosmesa6-dev libegl-dev libegl-mesa0
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

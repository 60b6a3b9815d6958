#!/usr/bin/env bash
# Installs the Debian 12 packages lwv builds and tests with. Idempotent: installs only what is
# missing, so a second run costs one dpkg query per package.
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config git
  libboost-dev libboost-filesystem-dev libboost-graph-dev
  libspdlog-dev libfmt-dev libeigen3-dev libcli11-dev nlohmann-json3-dev
  zlib1g-dev libpng-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
  qt6-base-dev libgl-dev
  libfreetype-dev fonts-dejavu-core
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  sudo_cmd=""; [[ $(id -u) -ne 0 ]] && sudo_cmd="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

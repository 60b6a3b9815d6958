#!/usr/bin/env bash
# Installs the Debian 12 packages lwv builds and tests with. Idempotent: installs only what is
# missing, so a second run costs one dpkg query per package. The format libraries (issue 25):
# GDCM (DICOM), the NIfTI C library, ITK's MetaIO (MetaImage; the ITK package is the one that
# ships it), expat (VTK XML); pydicom writes the DICOM series of the tests.
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config git
  libboost-dev libboost-filesystem-dev libboost-graph-dev
  libspdlog-dev libfmt-dev libeigen3-dev libcli11-dev nlohmann-json3-dev
  zlib1g-dev libzstd-dev libpng-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
  qt6-base-dev libgl-dev
  libfreetype-dev fonts-dejavu-core
  libgdcm-dev libnifti2-dev libinsighttoolkit5-dev libexpat1-dev
  python3-pydicom python3-numpy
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

#!/usr/bin/env bash
# Quick start: installs what is missing, builds lwv, and runs the main job on the shipped sample.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build -DCMAKE_BUILD_TYPE=Release
sample=data/tooth_103x94x161_uint8.raw.gz
echo "== lwv plugins"
build/bin/lwv plugins
echo "== lwv info $sample"
build/bin/lwv info "$sample"

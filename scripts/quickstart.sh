#!/usr/bin/env bash
# Quick start: installs what is missing, builds lwv, and runs the main job on the shipped sample.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build -DCMAKE_BUILD_TYPE=Release
sample=data/tooth_103x94x161_uint8.raw.gz
out=${LWV_OUT:-out}
mkdir -p "$out"
echo "== lwv plugins"
build/bin/lwv plugins
echo "== lwv info $sample"
build/bin/lwv info "$sample"
echo "== lwv preprocess: contour tree, 32 branches -> $out/tooth.lwv"
build/bin/lwv preprocess "$sample" --branches 32 -o "$out/tooth.lwv"
echo "== lwv render -> $out/tooth.png"
build/bin/lwv render "$out/tooth.lwv" -o "$out/tooth.png" --azimuth 30 --elevation 20 --stats
echo "== lwv apply: a scripted edit (colour the crown, outline the root) -> $out/tooth-edited.png"
build/bin/lwv apply "$out/tooth.lwv" --session data/sessions/tooth-crown-blue.json -o "$out/tooth-edited.png" \
  --azimuth 30 --elevation 20 --dump-tf "$out/tooth-edited.tf.json"
echo "images in $out/"

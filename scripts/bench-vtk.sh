#!/usr/bin/env bash
# lwv's CPU renderer against VTK's CPU ray caster (vtkFixedPointVolumeRayCastMapper, Debian's
# python3-vtk9) on the same volume, image size (800×600), step (0.5 voxel), shading and transfer
# function, both on 2 threads, both with precomputed gradients (VTK precomputes encoded normals), in one run. Needs python3-vtk9, python3-numpy and xvfb (VTK's
# render window wants an X display even for its CPU mapper).
# Usage: scripts/bench-vtk.sh [BUILD_DIR] [VOLUME_NAME...]   (names from ../shared/data, .raw.gz)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}; shift || true
names=("$@"); [ ${#names[@]} -gt 0 ] || names=(engine_256x256x128_uint8 lidc2_chest_ct_256x256x133_uint8)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# One transfer function for both: lwv's automatic default is replaced by a fixed one.
cat > "$tmp/tf.json" <<'TF'
{"points":[[0,0,0,0,0],[0.3,0.55,0.2,0.1,0],[0.5,0.85,0.45,0.25,0.02],[0.75,0.95,0.8,0.6,0.12],[1,1,0.97,0.92,0.6]]}
TF
for name in "${names[@]}"; do
  gunzip -c "../shared/data/$name.raw.gz" > "$tmp/$name.raw"
  "$build/bin/lwv" preprocess "$tmp/$name.raw" --branches 16 -o "$tmp/$name.lwv" > /dev/null
  lwv=$("$build/bin/lwv" render "$tmp/$name.lwv" -o "$tmp/$name-lwv.png" --tf "$tmp/tf.json" --step 0.5 \
        --threads 2 --frames 7 --stats --azimuth 30 --elevation 20 --gradient precomputed)
  vtk=$(xvfb-run -a /usr/bin/python3 scripts/vtk_render.py "$tmp/$name.raw" "$tmp/tf.json" "$tmp/$name-vtk.png")
  echo "{\"volume\":\"$name\",\"lwv\":$lwv,\"vtk\":$vtk}"
  mkdir -p out && cp "$tmp/$name-lwv.png" "$tmp/$name-vtk.png" out/
done

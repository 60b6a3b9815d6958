#!/usr/bin/env bash
# Topology preprocessing on the real volumes of ../shared/data, next to numpy's argsort of the
# same voxels (Debian's python3-numpy), and the paper's Table 2 figures. Writes JSON lines to
# stdout; docs/topology-performance.md holds a run's figures.
# Usage: scripts/bench-topology.sh [BUILD_DIR]   (default build/)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
data=../shared/data
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for name in engine_256x256x128_uint8 lidc2_chest_ct_256x256x133_uint8 bonsai_256x256x256_uint8; do
  gunzip -c "$data/$name.raw.gz" > "$tmp/$name.raw"
  lwv=$("$build/bin/lwv" bench topology "$tmp/$name.raw" --repeat 5 --json)
  numpy=$(/usr/bin/python3 - "$tmp/$name.raw" <<'PY'
import sys, time, json
import numpy as np
a = np.fromfile(sys.argv[1], dtype=np.uint8)
def med(kind):
    ts = []
    for _ in range(5):
        t = time.perf_counter(); np.argsort(a, kind=kind); ts.append(time.perf_counter() - t)
    return sorted(ts)[2]
print(json.dumps({"numpy": np.__version__, "argsort_quicksort": med("quicksort"), "argsort_stable": med("stable")}))
PY
)
  echo "{\"lwv\":$lwv,\"numpy\":$numpy}"
done

#!/usr/bin/env bash
# Configures and builds one build folder. Usage: scripts/build.sh BUILD_DIR [cmake args...]
# Idempotent: an existing configured folder is reused and only rebuilt where sources changed.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:?build dir}; shift
jobs=${LWV_JOBS:-$(nproc)}
cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
cmake --build "$dir" -j "$jobs"

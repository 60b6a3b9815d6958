#!/usr/bin/env bash
# Nightly-style fuzzing: builds the libFuzzer targets (build-fuzz/) and runs each for
# LWV_FUZZ_LONG_SECONDS (default 3600: an hour each) in libFuzzer's fork mode on LWV_JOBS
# processes, going on past crashes, timeouts and memory blow-ups so that one run finds all it can.
# Every input that crashed, hung or ran out of memory is kept as a regression input in
# tests/fuzz/regressions/NAME/ (commit it with the fix: the short CTest fuzz runs replay it).
# The grown corpora stay in build-fuzz/long/NAME/corpus for the next night.
# Exit status: 0 when nothing was found, 1 when some target kept an input.
# Usage: scripts/fuzz-long.sh [TARGET...]   (default: every target; e.g. fuzz_bundle)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${LWV_FUZZ_LONG_SECONDS:-3600}
jobs=${LWV_JOBS:-$(nproc)}
targets=("$@")
((${#targets[@]})) || targets=(fuzz_raw_name fuzz_nrrd_header fuzz_bundle fuzz_session)

scripts/install-deps.sh
scripts/build.sh build-fuzz -DLWV_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14
# The session fuzzer's tools and gestures: the release build's plugins, where there is a build.
if [[ -d build/lib/lwv/plugins ]]; then export LWV_PLUGIN_PATH=$PWD/build/lib/lwv/plugins; fi

found=0
for target in "${targets[@]}"; do
  name=${target#fuzz_}
  work=build-fuzz/long/$name
  kept=tests/fuzz/regressions/$name
  mkdir -p "$work/corpus" "$work/artifacts" "$kept"
  echo "== $target: $seconds s on $jobs processes"
  # (exit status ignored: with -ignore_* libFuzzer reports what it found through its artifacts)
  build-fuzz/bin/"$target" -fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$work/artifacts/" \
    "$work/corpus" "tests/fuzz/corpus/$name" "$kept" >"$work/log.txt" 2>&1 || true
  grep -E 'oom/timeout/crash|exiting' "$work/log.txt" | tail -n 2 || true
  shopt -s nullglob
  for artifact in "$work"/artifacts/{crash,timeout,oom,leak}-*; do
    cp -n "$artifact" "$kept/" && echo "$target: kept $kept/$(basename "$artifact")"
    found=1
  done
  shopt -u nullglob
done
exit "$found"

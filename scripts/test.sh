#!/usr/bin/env bash
# The whole test suite: installs what is missing, then
#   1. Release build with warnings as errors, every CTest test (GPU tests skip without a GPU);
#   2. the libFuzzer targets (clang), each fuzzing for LWV_FUZZ_SECONDS (default 20);
#   3. an AddressSanitizer + UBSan build running the unit, CLI and end-to-end tests.
# Idempotent; build folders build/, build-fuzz/, build-asan/ are reused.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
export CTEST_OUTPUT_ON_FAILURE=1
jobs=${LWV_JOBS:-$(nproc)}

echo "== [1/3] release build + tests"
scripts/build.sh build -DCMAKE_BUILD_TYPE=Release -DLWV_WERROR=ON
ctest --test-dir build -j "$jobs" --timeout 900

echo "== [2/3] fuzzing the header parsers"
scripts/build.sh build-fuzz -DLWV_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DLWV_FUZZ_SECONDS="${LWV_FUZZ_SECONDS:-20}"
ctest --test-dir build-fuzz -j "$jobs"

echo "== [3/3] AddressSanitizer + UndefinedBehaviorSanitizer"
# (without the CUDA plugin: the sanitizers cover host code, and nvcc would double the build time)
# (-O1 -g1: sanitizer builds compile slowly; line tables are enough for the reports)
scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  -DLWV_SANITIZE=ON -DLWV_WERROR=ON -DLWV_CUDA=OFF
# Of the studio suite, the sanitizers run what is the studio's own: its worker threads (stroke
# queue, render workers, session replay, the crosshair picker, the property worker, the background
# loader), the slice images' raw indexing and the hostile inputs. Its other tests replay sessions
# through kernel code that the CLI, editing and unit suites run sanitized already, and took half
# of this stage's time (544 of 1096 s of test time, session 14). --no-tests=error: a renamed suite
# must not leave this selection empty without a word.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan -j "$jobs" -LE "gpu|bench|sdk|extremes|studio" --timeout 900
ctest --test-dir build-asan -j "$jobs" --no-tests=error --timeout 900 \
  -R "^(StudioWorkers|RenderWorkerAlone|StudioSlices|SliceGeometry|StudioCache)\.|^StudioCommandLine\.Hostile|^Studio\.(OpeningARawVolume|TheGhostWindowDraws)"

#!/usr/bin/env bash
# Builds ompl_dirt twice (Release, and AddressSanitizer + UndefinedBehaviorSanitizer) and runs the whole
# test suite in each. Usage: scripts/run-tests.sh   (JOBS=N to change the build parallelism, default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-2}"

echo "== Release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== Sanitizer build (ASan + UBSan) and tests"
# libtorch is left out here: its own tests run in the Release build.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DIRT_SANITIZE=ON -DOMPL_DIRT_BUILD_BENCHMARKS=OFF \
    -DOMPL_DIRT_BUILD_TRAINING=OFF
cmake --build build-sanitize -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -LE install

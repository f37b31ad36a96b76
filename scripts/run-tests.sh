#!/usr/bin/env bash
# Builds ompl_dirt three times and runs the tests in each: Release (the whole suite), AddressSanitizer +
# UndefinedBehaviorSanitizer (the whole suite but the install test), and ThreadSanitizer (the multi-threaded
# planning tests, label threads). Usage: scripts/run-tests.sh   (JOBS=N to change the build parallelism, default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-2}"

echo "== Release build and tests"
# Tests ON explicitly: scripts/run-demo.sh configures the same build/ with them off, and the cache keeps that.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DOMPL_DIRT_BUILD_TESTS=ON
cmake --build build -j"$jobs"
# --no-tests=error: a stage that finds no test fails instead of passing silently.
ctest --test-dir build --output-on-failure --no-tests=error -j"$jobs"

echo "== Sanitizer build (ASan + UBSan) and tests"
# libtorch is left out here: its own tests run in the Release build.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DIRT_SANITIZE=ON -DOMPL_DIRT_BUILD_TESTS=ON \
    -DOMPL_DIRT_BUILD_BENCHMARKS=OFF -DOMPL_DIRT_BUILD_TRAINING=OFF
cmake --build build-sanitize -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure --no-tests=error -j"$jobs" -LE install

echo "== ThreadSanitizer build and the multi-threaded tests"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DIRT_TSAN=ON -DOMPL_DIRT_BUILD_TESTS=ON \
    -DOMPL_DIRT_BUILD_BENCHMARKS=OFF -DOMPL_DIRT_BUILD_TRAINING=OFF
cmake --build build-tsan -j"$jobs" --target ompl_dirt_conformance_tests
# Only the conformance binary is built here, so ctest runs the tests of label threads (the others are not built).
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
    ctest --test-dir build-tsan --output-on-failure --no-tests=error -j"$jobs" -L threads

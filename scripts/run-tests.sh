#!/usr/bin/env bash
# Builds ompl_dirt three times and runs the tests in each: Release (the whole suite), AddressSanitizer +
# UndefinedBehaviorSanitizer (the whole suite but the install test), and ThreadSanitizer (the multi-threaded
# planning tests, label threads). Usage: scripts/run-tests.sh   (JOBS=N to change the build parallelism, default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-2}"
source scripts/lib/builds.sh

echo "== Release build and tests"
# Every option explicit: scripts/run-demo.sh configures the same build/ with the tests off, and the cache keeps that.
configure_release_tests_build build
cmake --build build -j"$jobs"
# Each stage fails when it finds no test or runs fewer than it registers (scripts/lib/builds.sh).
run_counted_tests build

echo "== Sanitizer build (ASan + UBSan) and tests"
# libtorch is left out here: its own tests run in the Release build.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DIRT_SANITIZE=ON -DOMPL_DIRT_BUILD_TESTS=ON \
    -DOMPL_DIRT_BUILD_BENCHMARKS=OFF -DOMPL_DIRT_BUILD_TRAINING=OFF
cmake --build build-sanitize -j"$jobs"
# Not here: the install test and the test that configures the scripts' builds (label scripts); both ran above.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    run_counted_tests build-sanitize -LE "install|scripts"

echo "== ThreadSanitizer build and the multi-threaded tests"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_DIRT_TSAN=ON -DOMPL_DIRT_BUILD_TESTS=ON \
    -DOMPL_DIRT_BUILD_BENCHMARKS=OFF -DOMPL_DIRT_BUILD_TRAINING=OFF
cmake --build build-tsan -j"$jobs" --target ompl_dirt_conformance_tests
# Only the conformance binary is built here, so ctest runs the tests of label threads (the others are not built).
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 run_counted_tests build-tsan -L threads

#!/usr/bin/env bash
# Builds ompl_dirt four times and runs the tests in each: Release (the whole suite), AddressSanitizer +
# UndefinedBehaviorSanitizer (the whole suite but the install test), ThreadSanitizer (the multi-threaded planning
# tests, label threads), and clang's libFuzzer build (a fixed number of runs of each fuzz target).
# Usage: scripts/run-tests.sh   (JOBS=N to change the build parallelism, default 2)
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

echo "== libFuzzer build (clang, ASan + UBSan) and a fixed number of fuzzing runs per target"
# docs/fuzzing.md. Only the fuzz targets and what they link are built. Each runs from its seed corpus, copied to a
# scratch directory (libFuzzer adds the inputs it finds to the first directory it is given), plus its regression
# cases, with a fixed seed and number of runs; a crash, sanitizer report, leak, timeout or out-of-memory ends the
# script, leaving the input in build-fuzz/findings/.
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DOMPL_DIRT_FUZZ=ON -DOMPL_DIRT_BUILD_TRAINING=OFF
# Target:runs, sized so that the stage (build and runs) takes about 6 minutes on 2 cores (docs/fuzzing.md).
fuzz_runs=(world:40000 map:20000 vehicle:20000 model:30000 dataset:5000 plan_flags:20000 collect_flags:20000
           benchmark_flags:20000 conformance_flags:20000 train_flags:20000
           longrun_flags:20000 worlds_flags:20000 benchmark_config:20000)
fuzz_targets=()
for entry in "${fuzz_runs[@]}"; do
    fuzz_targets+=("fuzz_${entry%%:*}")
done
cmake --build build-fuzz -j"$jobs" --target "${fuzz_targets[@]}"
fuzz_scratch="$(mktemp -d)"
trap 'rm -rf "$fuzz_scratch"' EXIT
mkdir -p build-fuzz/findings
for entry in "${fuzz_runs[@]}"; do
    target="${entry%%:*}"
    cp -r "tests/fuzz/corpus/$target" "$fuzz_scratch/$target"
    inputs=("$fuzz_scratch/$target")
    if [ -d "tests/fuzz/regressions/$target" ]; then
        inputs+=("tests/fuzz/regressions/$target")
    fi
    echo "-- fuzz_$target: ${entry##*:} runs"
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "build-fuzz/tests/fuzz/fuzz_$target" -seed=1 -runs="${entry##*:}" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$target-" "${inputs[@]}"
done

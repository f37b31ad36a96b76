#!/usr/bin/env bash
# README command 1 then command 2 in one tree: configures a scratch build directory as scripts/run-demo.sh does
# (tests off), then as scripts/run-tests.sh does, and fails unless the second configure turned the tests back on
# and registered them. Usage: DemoThenTestsConfigure.sh SCRATCH_BUILD_DIR
set -euo pipefail
build="$1"
source "$(dirname "$0")/../../scripts/lib/builds.sh"
rm -rf "$build"
mkdir -p "$(dirname "$build")"

configure_demo_build "$build" > "$build.demo.log" 2>&1 || { cat "$build.demo.log"; exit 1; }
demo_tests="$(ctest --test-dir "$build" -N | sed -n 's/^Total Tests: *//p')"
[ "$demo_tests" = "0" ] || { echo "the demo's configure registered $demo_tests tests, expected none" >&2; exit 1; }

configure_release_tests_build "$build" > "$build.tests.log" 2>&1 || { cat "$build.tests.log"; exit 1; }
grep -q '^OMPL_DIRT_BUILD_TESTS:BOOL=ON$' "$build/CMakeCache.txt" ||
    { echo "after the test configure, the cache still has the tests off" >&2; exit 1; }
grep -q '^OMPL_DIRT_BUILD_TRAINING:BOOL=ON$' "$build/CMakeCache.txt" ||
    { echo "after the test configure, the training tests are off" >&2; exit 1; }
# Tests declared by add_test() are listed before anything is built (gtest cases appear only after a build).
listed="$(ctest --test-dir "$build" -N)"
found="$(sed -n 's/^Total Tests: *//p' <<< "$listed")"
for test in consumer_find_package package_xml_version layering_no_include_cycle; do
    grep -q " $test\$" <<< "$listed" || { echo "test $test is not registered:" >&2; echo "$listed" >&2; exit 1; }
done
echo "demo configure: 0 tests; then test configure: $found tests registered"

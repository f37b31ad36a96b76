# The build configurations of scripts/run-demo.sh and scripts/run-tests.sh, and the test run they share.
# Sourced, not run: `source scripts/lib/builds.sh`. Every option the stage depends on is given explicitly, so a
# build directory configured earlier with other values (its CMake cache keeps them) is set back.

ompl_dirt_source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

# configure_demo_build DIR: the Release build of the demo (scripts/run-demo.sh), the Python module included, without
# the test suite.
configure_demo_build() {
    cmake -S "$ompl_dirt_source_dir" -B "$1" -DCMAKE_BUILD_TYPE=Release -DOMPL_DIRT_BUILD_TESTS=OFF \
        -DOMPL_DIRT_BUILD_DEMOS=ON -DOMPL_DIRT_BUILD_BENCHMARKS=ON -DOMPL_DIRT_PYTHON=ON \
        -DOMPL_DIRT_PYTHON_REQUIRED=ON -DOMPL_DIRT_SANITIZE=OFF -DOMPL_DIRT_TSAN=OFF
}

# configure_release_tests_build DIR: the Release build of the whole suite, libtorch training tests and the Python
# module's tests included (a machine without libtorch or pybind11 fails here instead of skipping them).
configure_release_tests_build() {
    cmake -S "$ompl_dirt_source_dir" -B "$1" -DCMAKE_BUILD_TYPE=Release -DOMPL_DIRT_BUILD_TESTS=ON \
        -DOMPL_DIRT_BUILD_DEMOS=ON -DOMPL_DIRT_BUILD_BENCHMARKS=ON -DOMPL_DIRT_BUILD_TRAINING=ON \
        -DOMPL_DIRT_PYTHON=ON -DOMPL_DIRT_PYTHON_REQUIRED=ON -DOMPL_DIRT_SANITIZE=OFF -DOMPL_DIRT_TSAN=OFF
}

# run_counted_tests DIR [CTEST ARGS...]: runs the tests of DIR that CTEST ARGS select (e.g. -LE install) and fails
# unless every one of them ran: none found is an error (--no-tests=error), and the count ctest reports as run must
# equal the count it lists (ctest -N) for the same selection.
run_counted_tests() {
    local dir="$1"
    shift
    local registered ran log
    registered="$(ctest --test-dir "$dir" -N "$@" | sed -n 's/^Total Tests: *\([0-9]*\)$/\1/p')"
    log="$(mktemp)"
    ctest --test-dir "$dir" --output-on-failure --no-tests=error -j"${jobs:-2}" "$@" | tee "$log"
    ran="$(sed -n 's/.*tests passed, [0-9]* tests failed out of \([0-9]*\)$/\1/p' "$log" | tail -n 1)"
    rm -f "$log"
    if [ -z "$registered" ] || [ "$registered" -eq 0 ] || [ "$ran" != "$registered" ]; then
        echo "error: $dir: ${ran:-no} tests ran of ${registered:-no} registered ($*)" >&2
        return 1
    fi
    echo "== $dir: all $ran registered tests ran"
}

#!/usr/bin/env bash
# Installs every Debian 12 package ompl_dirt needs to build, test and benchmark.
# Idempotent: packages already present are left as they are.
set -euo pipefail

packages=(
    build-essential cmake pkg-config
    libompl-dev ompl-demos
    # libompl-dev's CMake config names these dev links but does not depend on them.
    libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
    libboost-program-options-dev
    libfcl-dev libccd-dev libeigen3-dev
    libgtest-dev libgmock-dev googletest libbenchmark-dev
    # SQLite's shell, with which the tests inspect and alter benchmark databases.
    sqlite3
    # Occupancy-grid maps in the ROS map_server format: the YAML file and its PGM or PNG image.
    libyaml-cpp-dev libpng-dev
    # The unit tests decode the test map's PNG with stb_image, a decoder independent of the library's libpng reader.
    libstb-dev
    # The libFuzzer build of scripts/run-tests.sh (docs/fuzzing.md): clang 14 and its fuzzer and sanitizer runtimes.
    clang libclang-rt-14-dev
    # The training tool ompl_dirt_train (optional component); OpenBLAS replaces the slow reference BLAS.
    libtorch-dev libopenblas0
    # The Slurm test of the sweep runner (a private single-node cluster) and the local runner (GNU parallel).
    slurmctld slurmd slurm-client slurm-wlm-basic-plugins parallel
    # The Python module (pybind11, numpy), its pytest suite, and the Python demo's plots.
    pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
    # `pip install .` of the module in a virtual environment, offline (its test): venv, and the build backend's wheels.
    python3-venv python3-setuptools-whl python3-wheel-whl
)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -gt 0 ]; then
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -q
    $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

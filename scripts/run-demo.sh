#!/usr/bin/env bash
# Builds ompl_dirt (Release) and runs the main job: plans the embedded Greedy and Explore worlds and writes
# SVG pictures to results/. Usage: scripts/run-demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-2}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DOMPL_DIRT_BUILD_TESTS=OFF
cmake --build build -j"$jobs" --target ompl_dirt_plan
mkdir -p results
for world in Greedy Explore; do
    echo "== $world"
    ./build/demos/ompl_dirt_plan --world "$world" --planner sst --seed 1 --time 30 --quiet \
        --svg "results/${world,,}_sst.svg" || true
done
echo "Pictures: results/greedy_sst.svg results/explore_sst.svg"

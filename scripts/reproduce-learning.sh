#!/usr/bin/env bash
# Reproduces the shipped models from scratch and benchmarks them: collect curated data on random training
# worlds -> train the FC and Conv networks -> benchmark every sampler on Greedy and Explore.
# Usage: scripts/reproduce-learning.sh [OUT_DIR]   (default build-reproduce; models go to OUT_DIR/models,
# copy them to models/ to ship them). Needs the training component (libtorch-dev, scripts/install-deps.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build-reproduce}"
jobs="${JOBS:-2}"
start=$(date +%s)

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DOMPL_DIRT_BUILD_TRAINING=ON
cmake --build build -j"$jobs" --target ompl_dirt_collect ompl_dirt_train ompl_dirt_benchmark ompl_dirt_report
mkdir -p "$out/models"

echo "== collect (DIRT-Curated, M = 1000, on random worlds of seed 1)"
build/demos/ompl_dirt_collect --out "$out/data" --worlds 0:400 --seed 1 --max-samples 100000 --quiet

echo "== train"
for arch in fc conv; do
    OPENBLAS_NUM_THREADS=1 build/learning/ompl_dirt_train --data "$out"/data/*.ods --arch "$arch" \
        --out "$out/models/$arch.model" --seed 1 --epochs 30
done

echo "== benchmark"
build/benchmarks/ompl_dirt_benchmark --runs 30 --iterations 50000 --seed 1 --integrator euler \
    --sampler random,curated,fc-exploit,fc-all,conv-exploit,conv-all --planners dirt \
    --models "$out/models" --log "$out/learned.log"
ompl_benchmark_statistics -d "$out/learned.db" "$out"/learned.*.log > /dev/null
build/benchmarks/ompl_dirt_report "$out/learned.db" --markdown "$out/learned.md" --plots "$out/plots"
echo "total wall time: $(( $(date +%s) - start )) s"

#!/usr/bin/env bash
# Reproduces the shipped models from scratch and benchmarks them (models/README.md):
#   round 0: curated data on the random training worlds 0..347 of seed 1 (DIRT-Curated, M = 1000);
#   round r = 1 .. ROUNDS, data aggregation (DAgger): DIRT with round r-1's FC-All sampler plans on the same
#            worlds and the curator labels every state it visits;
#   after each round: the FC and Conv networks trained on the union of the rounds' data so far;
#   then every sampler benchmarked on Greedy and Explore with the last round's models.
# Usage: scripts/reproduce-learning.sh [--quick] [OUT_DIR]   (default build-reproduce; round r's data and models go
# to OUT_DIR/round<r>, the last round's models to OUT_DIR/models: copy them to models/ to ship them). --quick runs
# the same steps on 4 worlds, 2 epochs and a benchmark of 2 runs x 5000 iterations: a check of the pipeline in a few
# minutes, not models to ship.
# Environment: ROUNDS (default 2, as for the shipped models), JOBS (shards and trainings at a time, default 2).
# Needs the training component (libtorch-dev, scripts/install-deps.sh) and GNU parallel for JOBS > 1.
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
if [ "${1:-}" = "--quick" ]; then
    quick=1
    shift
fi
out="${1:-build-reproduce}"
jobs="${JOBS:-2}"
rounds="${ROUNDS:-2}"
# Model format 2's window: 24 x 24 cells of 0.25 m centred 1.5 m ahead (it covers a whole maneuver's reach),
# the heuristic feature capped at 80 s (the diagonal of the 40 m workspace at 0.7 m/s).
maps=(--map-size 24 --map-offset 1.5 --heuristic-cap 80)
worlds=(--worlds 0:348 --seed 1)
epochs=30
bench=(--runs 30 --iterations 50000)
if [ "$quick" -eq 1 ]; then
    worlds=(--worlds 0:4 --seed 1)
    epochs=2
    bench=(--runs 2 --iterations 5000)
fi
start=$(date +%s)

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DOMPL_DIRT_BUILD_TRAINING=ON
cmake --build build -j"$jobs" --target ompl_dirt_collect ompl_dirt_train ompl_dirt_benchmark

data=()
for round in $(seq 0 "$rounds"); do
    dir="$out/round$round"
    learner=()
    if [ "$round" -eq 0 ]; then
        echo "== round 0: collect (DIRT-Curated, M = 1000)"
    else
        learner=(--learner "$out/round$((round - 1))/fc.model")
        echo "== round $round: collect (DAgger: DIRT with round $((round - 1))'s FC-All plans, the curator labels)"
    fi
    scripts/sweep.sh collect --shards "$jobs" --jobs "$jobs" --out "$dir" -- "${worlds[@]}" "${maps[@]}" \
        "${learner[@]}"
    data+=("$dir/data.ods")

    echo "== round $round: train on ${#data[@]} round(s) of data"
    pids=()
    for arch in fc conv; do
        OPENBLAS_NUM_THREADS=1 build/learning/ompl_dirt_train --data "${data[@]}" --arch "$arch" \
            --out "$dir/$arch.model" --seed 1 --epochs "$epochs" > "$dir/train_$arch.log" &
        pids+=($!)
        [ "$jobs" -gt 1 ] || wait "${pids[-1]}"
    done
    for pid in "${pids[@]}"; do
        wait "$pid"
    done
    grep -h "^samples\|^wrote" "$dir"/train_fc.log "$dir"/train_conv.log
done
mkdir -p "$out/models"
cp "$out/round$rounds/fc.model" "$out/round$rounds/conv.model" "$out/models/"

echo "== benchmark"
build/benchmarks/ompl_dirt_benchmark "${bench[@]}" --seed 1 --integrator euler \
    --sampler random,curated,fc-exploit,fc-all,conv-exploit,conv-all --planners dirt \
    --models "$out/models" --log "$out/learned.log"
ompl_benchmark_statistics -d "$out/learned.db" "$out"/learned.*.log > /dev/null
build/benchmarks/ompl_dirt_report "$out/learned.db" --markdown "$out/learned.md"
source scripts/lib/report-plots.sh
"$ompl_dirt_python" "$ompl_dirt_report_plots" "$out/learned.db" --plots "$out/plots" --markdown "$out/learned.md" \
    > /dev/null
echo "total wall time: $(( $(date +%s) - start )) s"

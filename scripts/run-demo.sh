#!/usr/bin/env bash
# The main job: builds ompl_dirt (Release) and its Python module, benchmarks DIRT with each maneuver sampler against
# SST and OMPL's RRT on the embedded Greedy and Explore worlds, prints the paper's table and writes plots and plan
# pictures to results/, and plans on the depot map from the command line and from Python. Usage: scripts/run-demo.sh [--runs N] [--iterations N]   (defaults 10 runs, 20000 iterations)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-2}"
runs=10
iterations=20000
while [ $# -gt 0 ]; do
    case "$1" in
        --runs) runs="$2"; shift 2 ;;
        --iterations) iterations="$2"; shift 2 ;;
        *) echo "run-demo.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
samplers="${SAMPLERS:-random,curated,fc-exploit,fc-all,conv-exploit,conv-all}"

source scripts/lib/builds.sh
source scripts/lib/report-plots.sh
configure_demo_build build
cmake --build build -j"$jobs" --target ompl_dirt_plan ompl_dirt_benchmark ompl_dirt_python
mkdir -p results
rm -f results/demo.*.log results/demo.db

./build/benchmarks/ompl_dirt_benchmark --runs "$runs" --iterations "$iterations" --seed 1 \
    --sampler "$samplers" --planners dirt,sst,rrt --log results/demo.log
ompl_benchmark_statistics -d results/demo.db results/demo.*.log > /dev/null
./build/benchmarks/ompl_dirt_report results/demo.db --markdown results/demo.md
"$ompl_dirt_python" "$ompl_dirt_report_plots" results/demo.db --plots results/plots --markdown results/demo.md \
    > /dev/null

for world in Greedy Explore; do
    ./build/demos/ompl_dirt_plan --world "$world" --planner dirt --sampler fc-all --seed 1 \
        --iterations "$iterations" --quiet --svg "results/${world,,}_dirt.svg" > /dev/null || true
done
# A map from a robot's mapping run (nav2's depot): the command line and the README's Python plan, through the module
# this build made.
./build/demos/ompl_dirt_plan --world maps/depot.yaml --start 2,2,0 --goal 25,9.5,1.5708 --time 3 --seed 1 --quiet \
    --svg results/depot_dirt.svg --trajectory results/depot_path.yaml > /dev/null || true
PYTHONPATH=build/python "$ompl_dirt_python" -c "import ompl_dirt
depot = ompl_dirt.load_world('maps/depot.yaml')
r = ompl_dirt.plan(depot, start=(2, 2, 0), goal=(25, 9.5, 1.5708), tolerance=(0.5, 0.25), time=3)
print('Python, depot map:', r)"
echo
echo "Table: results/demo.md; plots: results/plots/; plans: results/greedy_dirt.svg results/explore_dirt.svg"
echo "Depot map: results/depot_dirt.svg, its trajectory results/depot_path.yaml (nav_msgs/Path)"

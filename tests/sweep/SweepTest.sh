#!/usr/bin/env bash
# A benchmark sweep and a collection sweep of 4 shards through scripts/sweep.sh, checked against the same commands
# unsharded: the merged database must hold DIRT's runs exactly (run seeds, iterations, costs, every counter), the
# merged data file must be the unsharded one byte for byte, and a model must be trained on it.
# Usage: SweepTest.sh slurm|parallel WORK_DIR BUILD_DIR PYTHON
# (slurm: run inside tests/slurm/run-with-private-slurm.sh, which exports SLURM_CONF)
set -euo pipefail

runner=${1:?usage: SweepTest.sh slurm|parallel WORK_DIR BUILD_DIR PYTHON}
work=${2:?work directory}
build=$(cd "${3:?build directory}" && pwd)
python=${4:?python interpreter}
here=$(cd "$(dirname "$0")" && pwd)
sweep="$here/../../scripts/sweep.sh"
compare="$here/compare_benchmark_databases.py"

rm -rf "$work"
mkdir -p "$work/whole"
cd "$work"

fail() {
    echo "SweepTest.sh ($runner): $*" >&2
    exit 1
}

# 3 worlds x 2 runs = 6 cells in 4 shards: [0,1) [1,3) [3,4) [4,6), so shard 2 spans two worlds. SST has a fixed
# budget (a shard does not know the whole's mean DIRT time); its runs are timed, so they are not compared.
# shellcheck disable=SC2054 # commas separate the planners and samplers of one flag
benchmark_flags=(--world Greedy Explore --random-worlds 2:0:1 --planners dirt,sst --budget 0.02 --runs 2
    --iterations 1500 --sampler random,fc-exploit --seed 3)
collect_flags=(--worlds 0:4 --iterations 200 --candidates 100 --seed 1)
runner_flags=(--runner "$runner" --shards 4 --bin "$build")
[ "$runner" != slurm ] || runner_flags+=(--wait --cpus-per-task 1 --time 5)
[ "$runner" != parallel ] || runner_flags+=(--jobs 2)

echo "== the unsharded benchmark and collection"
"$build/benchmarks/ompl_dirt_benchmark" "${benchmark_flags[@]}" --log whole/bench.log > whole/bench.out
ompl_benchmark_statistics -d whole/bench.db whole/bench.*.log > /dev/null
"$build/demos/ompl_dirt_collect" --quiet "${collect_flags[@]}" --out whole/data > /dev/null
"$build/demos/ompl_dirt_collect" --merge whole/data.ods whole/data > /dev/null

echo "== the benchmark sweep"
bash "$sweep" benchmark "${runner_flags[@]}" --out bench -- "${benchmark_flags[@]}"
shard_logs=$(find bench/logs -name 'sweep.*.shard-*-of-4.log' | wc -l)
# 1 + 2 + 1 + 1 worlds x 2 experiments (DIRT's and SST's).
[ "$shard_logs" -eq 10 ] || fail "expected 10 shard logs in bench/logs, found $shard_logs"
"$python" "$compare" whole/bench.db bench/sweep.db || fail "the merged database differs from the unsharded one"
# Greedy's runs are in shards 1 and 2, Explore's in 2 and 3, random_2_0's in 4.
if [ "$(grep -c "Merged from the logs of 2 shards" bench/report.md)" -ne 2 ] ||
    [ "$(grep -c "Merged from the logs of 1 shard " bench/report.md)" -ne 1 ]; then
    fail "bench/report.md does not say which experiments it merged from 2 shards and which from 1"
fi
# The suite table pools each planner's runs of the 3 worlds.
grep -q "^## All 3 experiments$" bench/report.md || fail "bench/report.md has no suite table"
for planner in DIRT-Random DIRT-FC-Exploit SST; do
    grep -Eq "^\| $planner \| 3 \| [0-6]/6 \|" bench/report.md || fail "the suite table has no row of 6 runs for $planner"
done
ls bench/plots/greedy_best_cost.svg bench/plots/explore_best_cost.svg bench/plots/random_2_0_best_cost.svg > /dev/null

echo "== the comparison sees a difference (another seed)"
other_flags=("${benchmark_flags[@]}")
other_flags[-1]=4
"$build/benchmarks/ompl_dirt_benchmark" "${other_flags[@]}" --log whole/other.log > /dev/null
ompl_benchmark_statistics -d whole/other.db whole/other.*.log > /dev/null
if "$python" "$compare" whole/bench.db whole/other.db 2> whole/other.differences; then
    fail "the databases of seeds 3 and 4 compare equal"
fi

echo "== a shard that fails fails the sweep, and nothing is merged"
if bash "$sweep" benchmark "${runner_flags[@]}" --out broken -- --world Greedy no_such.world --planners dirt; then
    fail "a sweep whose shards fail exited 0"
fi
if [ -e broken/sweep.db ] || [ -e broken/jobs/merged ]; then fail "a sweep whose shards failed was merged"; fi

echo "== the collection sweep, and training on its merged data"
train=()
if [ -x "$build/learning/ompl_dirt_train" ]; then
    train=(--train "--arch fc --epochs 1 --out $work/data/fc.model")
else
    echo "(this build has no ompl_dirt_train, OMPL_DIRT_BUILD_TRAINING=OFF: the sweep's training step is not run)"
fi
bash "$sweep" collect "${runner_flags[@]}" --out data "${train[@]}" -- "${collect_flags[@]}"
cmp whole/data.ods data/data.ods || fail "the merged data file differs from the unsharded one"
[ "${#train[@]}" -eq 0 ] || [ -s data/fc.model ] || fail "no model data/fc.model was trained"
echo "SweepTest.sh ($runner): the 4-shard sweeps equal the unsharded runs"

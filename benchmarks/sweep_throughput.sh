#!/usr/bin/env bash
# The throughput of a sweep (scripts/sweep.sh with GNU parallel): a DIRT sweep as N shards on N cores against the
# same sweep in one process, and the merge (ompl_benchmark_statistics and ompl_dirt_report) of a sweep of 10,000
# runs. Prints what it measured and the machine. Usage: benchmarks/sweep_throughput.sh [--quick] [--shards N]
# [--bin BUILD_DIR] [--out DIR]   (--quick: a small sweep and 1,000 runs to merge, for CI)
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
shards=$(nproc) bin="$here/build" out="" quick=false
while [ $# -gt 0 ]; do
    case "$1" in
        --quick) quick=true; shift ;;
        --shards) shards=${2:?}; shift 2 ;;
        --bin) bin=${2:?}; shift 2 ;;
        --out) out=${2:?}; shift 2 ;;
        -h | --help) sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) echo "sweep_throughput.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "sweep_throughput.sh: --shards: '$shards'" >&2; exit 2; }
bin=$(cd "$bin" && pwd)
benchmark="$bin/benchmarks/ompl_dirt_benchmark"
[ -x "$benchmark" ] || { echo "sweep_throughput.sh: no $benchmark (build first, or --bin)" >&2; exit 2; }
out=${out:-$(mktemp -d)}
mkdir -p "$out"
out=$(cd "$out" && pwd)

if [ "$quick" = true ]; then
    sweep_flags=(--random-worlds 1:0:2 --runs 4 --iterations 5000 --planners dirt)
    merge_flags=(--random-worlds 1:0:4 --runs 250 --iterations 20 --planners dirt)
else
    # The paper's budget on 8 worlds; the merge sweep: 20 worlds x 500 runs = 10,000 runs (short ones: the merge
    # reads their logs, the planning does not matter).
    sweep_flags=(--random-worlds 1:0:8 --runs 10 --iterations 50000 --planners dirt)
    merge_flags=(--random-worlds 1:0:20 --runs 500 --iterations 20 --planners dirt)
fi

# A shard needs a (world, run) cell: the sweeps have 8 (--quick) and 80 cells.
cells=$([ "$quick" = true ] && echo 8 || echo 80)
if [ "$shards" -gt "$cells" ]; then
    echo "(using $cells shards, one per (world, run) cell of the sweep, not $shards)"
    shards=$cells
fi

seconds_since() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a / b }'; }
# The wall time of the shards in a GNU parallel joblog: the last end minus the first start.
shard_wall() {
    awk 'NR > 1 { s = $3; e = $3 + $4; if (NR == 2 || s < lo) lo = s; if (e > hi) hi = e }
         END { printf "%.3f", hi - lo }' "$1"
}

# sweep OUT FLAGS...: scripts/sweep.sh with GNU parallel, its output in OUT.txt, shown when it fails.
sweep() {
    local dir=$1
    shift
    rm -rf "$dir"
    bash "$here/scripts/sweep.sh" benchmark --runner parallel --shards "$shards" --jobs "$shards" --bin "$bin" \
        --out "$dir" -- "$@" > "$dir.txt" 2>&1 || { tail -n 20 "$dir.txt" >&2; exit 1; }
}

echo "== sweep: ompl_dirt_benchmark ${sweep_flags[*]}"
rm -rf "$out/one"
mkdir -p "$out/one"
start=$(date +%s.%N)
"$benchmark" "${sweep_flags[@]}" --log "$out/one/sweep.log" > /dev/null
one=$(seconds_since "$start")
start=$(date +%s.%N)
sweep "$out/sharded" "${sweep_flags[@]}"
sharded_total=$(seconds_since "$start")
sharded=$(shard_wall "$out/sharded/jobs/parallel.joblog")

echo "== merge: a sweep of ${merge_flags[*]}"
sweep "$out/merge" "${merge_flags[@]}"
runs=$(sqlite3 "$out/merge/sweep.db" "SELECT COUNT(*) FROM runs")
logs=$(find "$out/merge/logs" -name '*.log' | wc -l)
start=$(date +%s.%N)
ompl_benchmark_statistics -d "$out/merge/timed.db" "$out"/merge/logs/sweep.*.log > /dev/null
statistics=$(seconds_since "$start")
start=$(date +%s.%N)
"$bin/benchmarks/ompl_dirt_report" "$out/merge/timed.db" --markdown "$out/merge/timed.md" > /dev/null
report=$(seconds_since "$start")

echo
echo "| measurement | value |"
echo "|---|---:|"
echo "| one process: wall time | $(printf '%.2f' "$one") s |"
sharded_label="$shards shards at a time (GNU parallel) on $(nproc) cores"
echo "| $sharded_label: wall time of the shards | $(printf '%.2f' "$sharded") s |"
echo "| $shards shards / one process | $(ratio "$sharded" "$one") |"
echo "| $shards shards, all of sweep.sh (shards, merge, report) | $(printf '%.2f' "$sharded_total") s |"
echo "| merge of $runs runs in $logs shard logs: ompl_benchmark_statistics | $(printf '%.2f' "$statistics") s |"
echo "| report of the merged database: ompl_dirt_report | $(printf '%.2f' "$report") s |"
echo
echo "machine: $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1), $(nproc) hardware threads;" \
    "load average before the end: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "work directory: $out"

#!/usr/bin/env bash
# Runs a sweep as N shards and merges them: on Slurm as one job array and a merge job that depends on it, or on
# this machine with GNU parallel (or one shard after another). The shards and the merge are the tools' own steps:
#   benchmark: ompl_dirt_benchmark FLAGS --shard K/N --log OUT/logs/sweep.log  (K = 1 .. N)
#              -> ompl_benchmark_statistics -d OUT/sweep.db OUT/logs/sweep.*.log -> ompl_dirt_report OUT/sweep.db
#   collect:   ompl_dirt_collect FLAGS --shard K/N --out OUT/data -> ompl_dirt_collect --merge OUT/data.ods OUT/data
#              [-> ompl_dirt_train --data OUT/data.ods TRAIN_FLAGS]
# Every shard runs the runs (worlds) it would run in the unsharded command, with the same seeds, so the merged
# result is the unsharded one. The job scripts are written to OUT/jobs/ first. See docs/sweeps.md.
set -euo pipefail

usage() {
    cat <<'EOF'
Usage: scripts/sweep.sh benchmark|collect --shards N --out DIR [options] -- TOOL_FLAGS...

TOOL_FLAGS go to every shard of ompl_dirt_benchmark or ompl_dirt_collect (not --log, --shard, --out, --merge:
the sweep sets those), e.g.
  scripts/sweep.sh benchmark --shards 4 --out sweep -- --random-worlds 2:0:40 --planners dirt --runs 10
  scripts/sweep.sh collect --shards 8 --out data --train "--arch fc --out data/fc.model" -- --worlds 0:400

Options:
  --runner slurm|parallel|serial  where the shards run (default parallel): a Slurm job array (sbatch) and a
                          merge job with --dependency=afterok; GNU parallel on this machine; or one after another
  --shards N              the number of shards (array tasks), 1 or more
  --out DIR               the sweep's directory (created; on Slurm it must be on a file system the nodes share)
  --bin DIR               where the ompl_dirt tools are: a build tree (DIR/benchmarks/..., DIR/demos/...) or a
                          directory holding them (default: this checkout's build/, else PATH)
  --jobs J                parallel: shards at a time (default: the number of cores)
  --train "FLAGS"         collect: then train on the merged data, ompl_dirt_train --data OUT/data.ods FLAGS
  --cpus-per-task C, --mem M, --time T, --partition P, --account A
                          Slurm: each shard's request (sbatch's options of the same names; the merge job gets
                          --time and the partition and account, one CPU)
  --sbatch-arg ARG        Slurm: one more sbatch option for every job (repeatable), e.g. --sbatch-arg=--qos=long
  --wait                  Slurm: wait for the merge job and exit 0 only when it finished its merge
  --dry-run               write the job scripts and print the commands, run nothing
Exit status: 0 done (or submitted); 1 a shard or the merge failed; 2 bad arguments.
EOF
}

fail_usage() {
    echo "sweep.sh: $*" >&2
    exit 2
}

kind=${1:-}
case "$kind" in
    benchmark | collect) shift ;;
    -h | --help) usage; exit 0 ;;
    *) fail_usage "first argument must be benchmark or collect (see --help)" ;;
esac

runner=parallel shards="" out="" bin="" jobs="" train="" wait=false dry_run=false
slurm_args=() merge_slurm_args=()
while [ $# -gt 0 ]; do
    case "$1" in
        --) shift; break ;;
        --runner) runner=${2:-}; shift 2 ;;
        --shards) shards=${2:-}; shift 2 ;;
        --out) out=${2:-}; shift 2 ;;
        --bin) bin=${2:-}; shift 2 ;;
        --jobs) jobs=${2:-}; shift 2 ;;
        --train) train=${2:-}; shift 2 ;;
        --cpus-per-task | --mem) slurm_args+=("$1=${2:-}"); shift 2 ;;
        --time | --partition | --account)
            slurm_args+=("$1=${2:-}"); merge_slurm_args+=("$1=${2:-}"); shift 2 ;;
        --sbatch-arg) slurm_args+=("${2:-}"); merge_slurm_args+=("${2:-}"); shift 2 ;;
        --sbatch-arg=*) slurm_args+=("${1#*=}"); merge_slurm_args+=("${1#*=}"); shift ;;
        --wait) wait=true; shift ;;
        --dry-run) dry_run=true; shift ;;
        -h | --help) usage; exit 0 ;;
        *) fail_usage "unknown option '$1' (tool flags go after --; see --help)" ;;
    esac
done
tool_flags=("$@")

case "$runner" in
    slurm | parallel | serial) ;;
    *) fail_usage "--runner: '$runner' is not slurm, parallel or serial" ;;
esac
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail_usage "--shards: '$shards' is not a whole number of 1 or more"
[ -n "$out" ] || fail_usage "--out DIR is required"
[ -z "$jobs" ] || [[ "$jobs" =~ ^[1-9][0-9]*$ ]] || fail_usage "--jobs: '$jobs' is not a whole number of 1 or more"
[ -z "$train" ] || [ "$kind" = collect ] || fail_usage "--train goes with collect"
if [ "$wait" = true ] && [ "$runner" != slurm ]; then fail_usage "--wait goes with --runner slurm"; fi
for flag in "${tool_flags[@]}"; do
    case "$flag" in
        --shard | --shard=* | --log | --log=* | --out | --out=* | --merge | --merge=*)
            fail_usage "'$flag' is the sweep's to set, not a tool flag" ;;
    esac
done

# The absolute path of tool NAME: in --bin (a build tree or a directory of tools), else in this checkout's build
# tree, else on PATH.
find_tool() {
    local name=$1 dir
    local dirs=("$bin" "$bin/benchmarks" "$bin/demos" "$bin/learning")
    if [ -z "$bin" ]; then
        local here
        here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
        dirs=("$here/build/benchmarks" "$here/build/demos" "$here/build/learning")
    fi
    for dir in "${dirs[@]}"; do
        if [ -f "$dir/$name" ] && [ -x "$dir/$name" ]; then
            echo "$(cd "$dir" && pwd)/$name"
            return
        fi
    done
    [ -n "$bin" ] || command -v "$name" || fail_usage "$name not found (build it, or give --bin DIR)"
    [ -z "$bin" ] || fail_usage "$name not found in --bin $bin"
}

mkdir -p "$out/jobs"
out=$(cd "$out" && pwd)
# The words, each quoted for bash, separated by blanks.
quoted() {
    local words=() word
    for word in "$@"; do words+=("$(printf '%q' "$word")"); done
    echo "${words[*]}"
}

# The shard script takes K as its argument or from Slurm's SLURM_ARRAY_TASK_ID; the merge script runs once.
if [ "$kind" = benchmark ]; then
    benchmark=$(find_tool ompl_dirt_benchmark)
    report=$(find_tool ompl_dirt_report)
    statistics=$(command -v ompl_benchmark_statistics) || fail_usage "ompl_benchmark_statistics not found (ompl-demos)"
    mkdir -p "$out/logs"
    shard_command="$(quoted "$benchmark" "${tool_flags[@]}" --log "$out/logs/sweep.log") --shard \"\$k/$shards\""
    merge_commands="rm -f $(quoted "$out/sweep.db")
$(quoted "$statistics" -d "$out/sweep.db") $(quoted "$out/logs")/sweep.*.log > /dev/null
$(quoted "$report" "$out/sweep.db" --markdown "$out/report.md" --plots "$out/plots")"
else
    collect=$(find_tool ompl_dirt_collect)
    shard_command="$(quoted "$collect" --quiet "${tool_flags[@]}" --out "$out/data") --shard \"\$k/$shards\""
    merge_commands="$(quoted "$collect" --merge "$out/data.ods" "$out/data")"
    if [ -n "$train" ]; then
        read -r -a train_flags <<<"$train"
        merge_commands+="
$(quoted "$(find_tool ompl_dirt_train)" --data "$out/data.ods" "${train_flags[@]}")"
    fi
fi

cat >"$out/jobs/shard.sh" <<EOF
#!/usr/bin/env bash
# Shard K of $shards of a $kind sweep (written by scripts/sweep.sh); K is \$1, or SLURM_ARRAY_TASK_ID in a job array.
set -euo pipefail
k=\${1:-\${SLURM_ARRAY_TASK_ID:?no shard: give K from 1 to $shards, or run as a Slurm array task}}
$shard_command
EOF
cat >"$out/jobs/merge.sh" <<EOF
#!/usr/bin/env bash
# The merge of the $shards shards of a $kind sweep (written by scripts/sweep.sh), after every shard succeeded.
set -euo pipefail
rm -f $(quoted "$out/jobs/merged")
$merge_commands
touch $(quoted "$out/jobs/merged")
EOF
chmod +x "$out/jobs/shard.sh" "$out/jobs/merge.sh"

run() {
    echo "+ $(quoted "$@")" >&2
    [ "$dry_run" = true ] || "$@"
}

case "$runner" in
    serial)
        for k in $(seq 1 "$shards"); do run bash "$out/jobs/shard.sh" "$k"; done
        run bash "$out/jobs/merge.sh"
        ;;
    parallel)
        parallel --version 2>/dev/null | grep -q "GNU parallel" ||
            fail_usage "--runner parallel needs GNU parallel (Debian package parallel; moreutils' parallel is another)"
        export PARALLEL_HOME=${PARALLEL_HOME:-$out/jobs/parallel}
        mkdir -p "$PARALLEL_HOME"
        run parallel --will-cite --halt now,fail=1 --jobs "${jobs:-$(nproc)}" --line-buffer --tagstring "shard {}" \
            --joblog "$out/jobs/parallel.joblog" bash "$out/jobs/shard.sh" {} ::: $(seq 1 "$shards")
        run bash "$out/jobs/merge.sh"
        ;;
    slurm)
        name="ompl_dirt-$kind"
        array_command=(sbatch --parsable --job-name="$name" --array="1-$shards" --chdir="$out"
            --output="$out/jobs/shard-%a.out" "${slurm_args[@]}" "$out/jobs/shard.sh")
        if [ "$dry_run" = true ]; then
            run "${array_command[@]}"
            run sbatch --parsable --job-name="$name-merge" --dependency=afterok:ARRAY_JOB --kill-on-invalid-dep=yes \
                --chdir="$out" --output="$out/jobs/merge.out" "${merge_slurm_args[@]}" "$out/jobs/merge.sh"
            exit 0
        fi
        command -v sbatch >/dev/null || fail_usage "--runner slurm needs sbatch (Debian package slurm-client)"
        array=$(run "${array_command[@]}" | tail -n 1)
        array=${array%%;*}
        merge_command=(sbatch --parsable --job-name="$name-merge" --dependency="afterok:$array"
            --kill-on-invalid-dep=yes --chdir="$out" --output="$out/jobs/merge.out" "${merge_slurm_args[@]}")
        [ "$wait" = false ] || merge_command+=(--wait)
        # sbatch --wait returns 0 also for a merge job cancelled because a shard failed: the marker file decides.
        merge=$(run "${merge_command[@]}" "$out/jobs/merge.sh" | tail -n 1) || true
        merge=${merge%%;*}
        echo "shards: Slurm array job $array ($shards tasks, logs $out/jobs/shard-*.out); merge: job $merge"
        if [ "$wait" = true ]; then
            if [ ! -f "$out/jobs/merged" ]; then
                echo "sweep.sh: the merge job $merge did not finish its merge: a shard failed or the merge failed" \
                    "(see $out/jobs/shard-*.out and $out/jobs/merge.out)" >&2
                exit 1
            fi
        else
            exit 0
        fi
        ;;
esac
[ "$dry_run" = true ] || echo "sweep done: $out ($([ "$kind" = benchmark ] && echo "sweep.db, report.md" ||
    echo "data.ods"))"

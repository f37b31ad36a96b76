#!/usr/bin/env bash
# Runs a sweep as N shards and merges them: on Slurm as one job array and a merge job that depends on it, or on
# this machine with GNU parallel (or one shard after another). The shards and the merge are the tools' own steps:
#   benchmark: ompl_dirt_benchmark FLAGS --log OUT/logs/sweep.log --resume --shard K/N  (K = 1 .. N)
#              -> ompl_benchmark_statistics -d OUT/sweep.db OUT/logs/sweep.*.shard-*-of-N.log -> ompl_dirt_report
#              -> scripts/benchmark_frame.py OUT/sweep.db --plots OUT/plots --markdown OUT/report.md
#   collect:   ompl_dirt_collect FLAGS --out OUT/data --shard K/N -> ompl_dirt_collect --merge OUT/data.ods OUT/data
#              [-> ompl_dirt_train --data OUT/data.ods TRAIN_FLAGS]
# Every shard runs the runs (worlds) it would run in the unsharded command, with the same seeds, so the merged
# result is the unsharded one. The job scripts are written to OUT/jobs/ first. See docs/sweeps.md.
set -euo pipefail

usage() {
    cat <<'EOF'
Usage: scripts/sweep.sh benchmark|collect --shards N --out DIR [options] -- TOOL_FLAGS...

TOOL_FLAGS go to every shard of ompl_dirt_benchmark or ompl_dirt_collect (not --log, --shard, --out, --merge,
--resume: the sweep sets those). Relative paths in them, in --out and in --train are taken from the directory
sweep.sh runs in, on every runner. E.g.
  scripts/sweep.sh benchmark --shards 4 --out sweep -- --random-worlds 2:0:40 --planners dirt --runs 10
  scripts/sweep.sh collect --shards 8 --out data --train "--arch fc --out data/fc.model" -- --worlds 0:400

A benchmark shard always runs with --resume: submitting the same sweep again finishes what is missing (finished
shards are read, interrupted ones continue, requeued tasks resume); remove OUT/logs to start over. A collection
shard skips the worlds whose files exist.

Options:
  --runner slurm|parallel|serial  where the shards run (default parallel): a Slurm job array (sbatch) and a
                          merge job with --dependency=afterok; GNU parallel on this machine; or one after another
  --shards N              the number of shards (array tasks), 1 or more
  --out DIR               the sweep's directory (created; on Slurm it must be on a file system the nodes share)
  --bin DIR               where the ompl_dirt tools are: a build tree (DIR/benchmarks/..., DIR/demos/...) or a
                          directory holding them (default: this checkout's build/, else PATH)
  --train "FLAGS"         collect: then train on the merged data, ompl_dirt_train --data OUT/data.ods FLAGS
                          (FLAGS split at blanks)
  --setup "COMMANDS"      bash commands each job runs first, e.g. "module load gcc" or "source env.sh"
  --jobs J                parallel: shards at a time (default: the number of cores)
  --cpus-per-task C, --mem M, --time T
                          Slurm: each shard's request (sbatch's options of the same names)
  --merge-cpus C, --merge-mem M, --merge-time T
                          Slurm: the merge job's request (default: 1 CPU, the shards' --time)
  --partition P, --account A
                          Slurm: for every job
  --sbatch-arg ARG        Slurm: one more sbatch option for every job (repeatable), e.g. --sbatch-arg=--qos=long
  --wait                  Slurm: wait for the merge job and exit 0 only when it finished its merge
  --dry-run               write the job scripts and print the commands, run nothing
Exit status: 0 done (or submitted); 1 a shard, the merge or a submission failed; 2 bad arguments.
EOF
}

fail_usage() {
    echo "sweep.sh: $*" >&2
    exit 2
}

fail() {
    echo "sweep.sh: $*" >&2
    exit 1
}

kind=${1:-}
case "$kind" in
    benchmark | collect) shift ;;
    -h | --help) usage; exit 0 ;;
    *) fail_usage "first argument must be benchmark or collect (see --help)" ;;
esac

runner=parallel shards="" out="" bin="" jobs="" train="" setup="" wait=false dry_run=false
shard_requests=() merge_requests=() every_job=() merge_time=""
while [ $# -gt 0 ]; do
    option=$1
    case "$option" in
        --) shift; break ;;
        --wait) wait=true; shift; continue ;;
        --dry-run) dry_run=true; shift; continue ;;
        -h | --help) usage; exit 0 ;;
        --sbatch-arg=*) every_job+=("${option#*=}"); shift; continue ;;
        --runner | --shards | --out | --bin | --jobs | --train | --setup | --cpus-per-task | --mem | --time | \
            --merge-cpus | --merge-mem | --merge-time | --partition | --account | --sbatch-arg)
            [ $# -ge 2 ] || fail_usage "$option needs a value" ;;
        *) fail_usage "unknown option '$option' (tool flags go after --; see --help)" ;;
    esac
    value=$2
    shift 2
    case "$option" in
        --runner) runner=$value ;;
        --shards) shards=$value ;;
        --out) out=$value ;;
        --bin) bin=$value ;;
        --jobs) jobs=$value ;;
        --train) train=$value ;;
        --setup) setup=$value ;;
        --cpus-per-task | --mem | --time) shard_requests+=("$option=$value") ;;
        --merge-cpus) merge_requests+=("--cpus-per-task=$value") ;;
        --merge-mem) merge_requests+=("--mem=$value") ;;
        --merge-time) merge_time=$value ;;
        --partition | --account) every_job+=("$option=$value") ;;
        --sbatch-arg) every_job+=("$value") ;;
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
if [ "$runner" != slurm ]; then
    [ "$wait" = false ] || fail_usage "--wait goes with --runner slurm"
    if [ $((${#shard_requests[@]} + ${#merge_requests[@]} + ${#every_job[@]})) -gt 0 ] || [ -n "$merge_time" ]; then
        fail_usage "the Slurm requests (--cpus-per-task, --mem, --time, ...) go with --runner slurm"
    fi
fi
[ "$runner" = parallel ] || [ -z "$jobs" ] || fail_usage "--jobs goes with --runner parallel"
for flag in "${tool_flags[@]}"; do
    case "$flag" in
        --shard | --shard=* | --log | --log=* | --out | --out=* | --merge | --merge=* | --resume)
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

# The words, each quoted for bash, separated by blanks.
quoted() {
    local words=() word
    for word in "$@"; do words+=("$(printf '%q' "$word")"); done
    echo "${words[*]}"
}

submit_dir=$PWD
mkdir -p "$out/jobs"
out=$(cd "$out" && pwd)
marker="$out/jobs/merged"
rm -f "$marker"  # from an earlier submission: only this one's merge may write it

# The shard script takes K as its argument or from Slurm's SLURM_ARRAY_TASK_ID; the merge script runs once.
if [ "$kind" = benchmark ]; then
    benchmark=$(find_tool ompl_dirt_benchmark)
    report=$(find_tool ompl_dirt_report)
    statistics=$(command -v ompl_benchmark_statistics) || fail_usage "ompl_benchmark_statistics not found (ompl-demos)"
    source "$(dirname "${BASH_SOURCE[0]}")/lib/report-plots.sh"
    mkdir -p "$out/logs"
    shard_command="$(quoted "$benchmark" "${tool_flags[@]}" --log "$out/logs/sweep.log" --resume)"
    shard_command+=" --shard \"\$k/$shards\""
    # This sweep's logs only: an earlier sweep into OUT with another N left logs of other names.
    logs="sweep.*.shard-*-of-$shards.log"
    [ "$shards" -gt 1 ] || logs="sweep.*.log"
    merge_commands="rm -f $(quoted "$out/sweep.db")
$(quoted "$statistics" -d "$out/sweep.db") $(quoted "$out/logs")/$logs > /dev/null
$(quoted "$report" "$out/sweep.db" --markdown "$out/report.md")
$(quoted "$ompl_dirt_python" "$ompl_dirt_report_plots" "$out/sweep.db" --plots "$out/plots") \
    --markdown $(quoted "$out/report.md") > /dev/null"
else
    collect=$(find_tool ompl_dirt_collect)
    shard_command="$(quoted "$collect" --quiet "${tool_flags[@]}" --out "$out/data") --shard \"\$k/$shards\""
    merge_commands="$(quoted "$collect" --merge "$out/data.ods" "$out/data")"
    if [ -n "$train" ]; then
        trainer=$(find_tool ompl_dirt_train)
        read -r -a train_flags <<<"$train"
        merge_commands+="
$(quoted "$trainer" --data "$out/data.ods" "${train_flags[@]}")"
    fi
fi

cat >"$out/jobs/shard.sh" <<EOF
#!/usr/bin/env bash
# Shard K of $shards of a $kind sweep (written by scripts/sweep.sh); K is \$1, or SLURM_ARRAY_TASK_ID in a job array.
set -euo pipefail
k=\${1:-\${SLURM_ARRAY_TASK_ID:?no shard: give K from 1 to $shards, or run as a Slurm array task}}
cd $(quoted "$submit_dir")
$setup
$shard_command
EOF
cat >"$out/jobs/merge.sh" <<EOF
#!/usr/bin/env bash
# The merge of the $shards shards of a $kind sweep (written by scripts/sweep.sh), after every shard succeeded.
set -euo pipefail
cd $(quoted "$submit_dir")
$setup
rm -f $(quoted "$marker")
$merge_commands
touch $(quoted "$marker")
EOF
chmod +x "$out/jobs/shard.sh" "$out/jobs/merge.sh"

run() {
    echo "+ $(quoted "$@")" >&2
    [ "$dry_run" = true ] || "$@"
}

# Whether Slurm job $1 (the merge) completed; the marker file where Slurm no longer knows the job.
slurm_job_completed() {
    local state
    state=$(timeout 10 scontrol show job -o "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1) || true
    if [ -n "$state" ]; then
        [ "$state" = JobState=COMPLETED ]
    else
        [ -f "$marker" ]
    fi
}

name="ompl_dirt-$kind-$(basename "$out")"
case "$runner" in
    serial)
        for k in $(seq 1 "$shards"); do
            run bash "$out/jobs/shard.sh" "$k" || fail "shard $k of $shards failed"
        done
        run bash "$out/jobs/merge.sh" || fail "the merge failed"
        ;;
    parallel)
        parallel --version 2>/dev/null | grep -q "GNU parallel" ||
            fail_usage "--runner parallel needs GNU parallel (Debian package parallel; moreutils' parallel is another)"
        export PARALLEL_HOME=${PARALLEL_HOME:-$out/jobs/parallel}
        mkdir -p "$PARALLEL_HOME"
        run parallel --will-cite --halt now,fail=1 --jobs "${jobs:-$(nproc)}" --line-buffer --tagstring "shard {}" \
            --joblog "$out/jobs/parallel.joblog" bash "$out/jobs/shard.sh" {} ::: $(seq 1 "$shards") ||
            fail "a shard failed (see the lines tagged with its number, and $out/jobs/parallel.joblog)"
        run bash "$out/jobs/merge.sh" || fail "the merge failed"
        ;;
    slurm)
        merge_requests+=("--time=${merge_time:-$(printf '%s\n' "${shard_requests[@]}" | sed -n 's/^--time=//p')}")
        [ "${merge_requests[-1]}" != "--time=" ] || unset 'merge_requests[-1]'
        array_command=(sbatch --parsable --job-name="$name" --array="1-$shards" --chdir="$submit_dir"
            --output="$out/jobs/shard-%A_%a.out" "${shard_requests[@]}" "${every_job[@]}" "$out/jobs/shard.sh")
        merge_command=(sbatch --parsable --job-name="$name-merge" --kill-on-invalid-dep=yes --chdir="$submit_dir"
            --output="$out/jobs/merge-%j.out" "${merge_requests[@]}" "${every_job[@]}")
        if [ "$dry_run" = true ]; then
            run "${array_command[@]}"
            run "${merge_command[@]}" --dependency=afterok:ARRAY_JOB "$out/jobs/merge.sh"
            exit 0
        fi
        command -v sbatch >/dev/null || fail_usage "--runner slurm needs sbatch (Debian package slurm-client)"
        array=$(run "${array_command[@]}") || fail "sbatch refused the array job"
        array=${array%%;*}
        [ "$wait" = false ] || merge_command+=(--wait)
        status=0
        merge=$(run "${merge_command[@]}" --dependency="afterok:$array" "$out/jobs/merge.sh") || status=$?
        merge=${merge%%;*}
        if [ -z "$merge" ]; then
            timeout 10 scancel "$array" || true
            fail "sbatch refused the merge job (exit $status): the array job $array was cancelled"
        fi
        echo "shards: Slurm array job $array ($shards tasks, output $out/jobs/shard-${array}_K.out);" \
            "merge: job $merge (output $out/jobs/merge-$merge.out)"
        [ "$wait" = true ] || exit 0
        # sbatch --wait exits 0 also for a merge job cancelled because a shard failed: the job's state decides.
        if [ "$status" -ne 0 ] || ! slurm_job_completed "$merge"; then
            fail "the merge job $merge did not complete: a shard failed or the merge failed (see" \
                "$out/jobs/shard-${array}_*.out and $out/jobs/merge-$merge.out)"
        fi
        ;;
esac
[ "$dry_run" = true ] || echo "sweep done: $out ($([ "$kind" = benchmark ] && echo "sweep.db, report.md" ||
    echo "data.ods"))"

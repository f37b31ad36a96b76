#!/usr/bin/env bash
# scripts/sweep.sh's usage errors (exit 2 and a message naming the problem, nothing run) and its --dry-run (the job
# scripts and the sbatch commands, without Slurm). Usage: SweepUsageTest.sh WORK_DIR BUILD_DIR
set -euo pipefail

work=${1:?usage: SweepUsageTest.sh WORK_DIR BUILD_DIR}
build=$(cd "${2:?build directory}" && pwd)
sweep="$(cd "$(dirname "$0")/../../scripts" && pwd)/sweep.sh"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
failures=0

# expect_usage_error REGEX ARGS...: sweep.sh ARGS exits 2 with REGEX on stderr.
expect_usage_error() {
    local regex=$1 status=0
    shift
    bash "$sweep" "$@" > out.txt 2> err.txt || status=$?
    if [ "$status" -ne 2 ] || ! grep -Eq -- "$regex" err.txt; then
        echo "FAIL: sweep.sh $* exited $status, stderr: $(cat err.txt) (expected 2 and /$regex/)" >&2
        failures=$((failures + 1))
    fi
}

expect_usage_error "first argument must be benchmark or collect" --shards 2 --out o
expect_usage_error "--shards: '0' is not a whole number" benchmark --shards 0 --out o
expect_usage_error "--shards: 'x'" benchmark --shards x --out o
expect_usage_error "--out DIR is required" benchmark --shards 2
expect_usage_error "--runner: 'pbs' is not slurm, parallel or serial" benchmark --runner pbs --shards 2 --out o
expect_usage_error "'--log' is the sweep's to set" benchmark --shards 2 --out o -- --runs 3 --log x.log
expect_usage_error "'--shard=1/2' is the sweep's to set" benchmark --shards 2 --out o -- --shard=1/2
expect_usage_error "'--out' is the sweep's to set" collect --shards 2 --out o -- --worlds 0:4 --out d
expect_usage_error "--train goes with collect" benchmark --shards 2 --out o --train "--arch fc"
expect_usage_error "--wait goes with --runner slurm" benchmark --shards 2 --out o --wait
expect_usage_error "--jobs: '0'" benchmark --shards 2 --out o --jobs 0
expect_usage_error "unknown option '--runs'" benchmark --shards 2 --out o --runs 3
expect_usage_error "ompl_dirt_benchmark not found in --bin $work" benchmark --shards 2 --out o --bin "$work"
expect_usage_error "'--resume' is the sweep's to set" benchmark --shards 2 --out o -- --resume
expect_usage_error "--shards needs a value" benchmark --out o --shards
expect_usage_error "the Slurm requests .* go with --runner slurm" benchmark --shards 2 --out o --mem 4G
expect_usage_error "the Slurm requests .* go with --runner slurm" benchmark --runner serial --shards 2 --out o \
    --sbatch-arg=--qos=long
expect_usage_error "--jobs goes with --runner parallel" benchmark --runner slurm --shards 2 --out o --jobs 2
mkdir collect_only
ln -s "$build/demos/ompl_dirt_collect" collect_only/
expect_usage_error "ompl_dirt_train not found in --bin" collect --shards 2 --out o --bin collect_only \
    --train "--arch fc"

# --dry-run on Slurm: the job scripts and both sbatch commands, with the resource requests, and no job run.
bash "$sweep" benchmark --runner slurm --shards 3 --out dry --bin "$build" --dry-run --cpus-per-task 2 --mem 4G \
    --time 1:00:00 --partition batch -- --planners dirt --runs 6 > dry.out 2> dry.err
array_request="--array=1-3 .*shard-%A_%a.out --cpus-per-task=2 --mem=4G --time=1:00:00 --partition=batch .*shard.sh"
merge_request="--kill-on-invalid-dep=yes .*--time=1:00:00 --partition=batch --dependency=afterok:ARRAY_JOB "
for expected in "sbatch --parsable --job-name=ompl_dirt-benchmark-dry $array_request" \
    "sbatch --parsable --job-name=ompl_dirt-benchmark-dry-merge $merge_request.*dry/jobs/merge.sh"; do
    grep -Eq -- "$expected" dry.err ||
        { echo "FAIL: --dry-run printed no /$expected/: $(cat dry.err)" >&2; failures=$((failures + 1)); }
done
# shellcheck disable=SC2016 # the job script's own "$k", literally
grep -q -- '--runs 6 --log .*/dry/logs/sweep.log --resume --shard "$k/3"' dry/jobs/shard.sh ||
    { echo "FAIL: dry/jobs/shard.sh: $(cat dry/jobs/shard.sh)" >&2; failures=$((failures + 1)); }
[ -z "$(ls -A dry/logs)" ] || { echo "FAIL: --dry-run ran a shard: $(ls dry/logs)" >&2; failures=$((failures + 1)); }
# The shard script outside an array, without K, says what it needs.
status=0
env -u SLURM_ARRAY_TASK_ID bash dry/jobs/shard.sh 2> shard.err || status=$?
if [ "$status" -eq 0 ] || ! grep -q "no shard: give K from 1 to 3" shard.err; then
    echo "FAIL: shard.sh without K exited $status: $(cat shard.err)" >&2
    failures=$((failures + 1))
fi

[ "$failures" -eq 0 ] || exit 1
echo "sweep.sh: usage errors and --dry-run as expected"

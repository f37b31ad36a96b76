#!/usr/bin/env bash
# ompl_dirt_benchmark --shard with --resume, as a resubmitted or requeued sweep runs it: a shard that never started
# starts (there is nothing to resume, and that is no error for a shard), a finished shard is read, not run again, and
# a shard stopped by SIGTERM (a Slurm time limit) continues from its partial log to the runs, seeds and results of
# an uninterrupted shard.
# Usage: ShardResumeTest.sh WORK_DIR BENCHMARK KILL_WHEN PYTHON
set -euo pipefail

work=${1:?usage: ShardResumeTest.sh WORK_DIR BENCHMARK}
benchmark=${2:?benchmark tool}
kill_when=${3:?tests/cli/KillWhen.sh}
python=${4:?python interpreter}
compare="$(cd "$(dirname "$0")" && pwd)/compare_benchmark_databases.py"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
flags=(--world Greedy --planners dirt --runs 4 --iterations 300 --log sweep.log --shard 2/2 --resume)

"$benchmark" "${flags[@]}" > first.out
[ -f sweep.greedy.dirt.shard-2-of-2.log ] || { echo "FAIL: the shard that never started wrote no log" >&2; exit 1; }
grep -q "runs 2 to 3 (shard 2/2)" first.out || { echo "FAIL: first.out: $(cat first.out)" >&2; exit 1; }
cp sweep.greedy.dirt.shard-2-of-2.log first.log

"$benchmark" "${flags[@]}" > second.out
grep -q "resumed from sweep.greedy.dirt.shard-2-of-2.log: 2 of 2 runs finished" second.out ||
    { echo "FAIL: the finished shard was not read: $(cat second.out)" >&2; exit 1; }
cmp first.log sweep.greedy.dirt.shard-2-of-2.log || { echo "FAIL: resuming a finished shard rewrote it" >&2; exit 1; }

# Another shard count names other logs: shard 2/3 starts anew beside those of 2/2.
status=0
"$benchmark" "${flags[@]/2\/2/2\/3}" > /dev/null 2> third.err || status=$?
[ "$status" -eq 0 ] || { echo "FAIL: shard 2/3 exited $status: $(cat third.err)" >&2; exit 1; }
[ -f sweep.greedy.dirt.shard-2-of-3.log ] || { echo "FAIL: shard 2/3 wrote no log of its own" >&2; exit 1; }
# SIGTERM after the first finished run of shard 2/2 (runs 3 to 5), then the same command again.
long=(--world Explore --planners dirt --runs 6 --iterations 20000 --shard 2/2 --resume)
"$benchmark" "${long[@]}" --log clean.log > /dev/null
bash "$kill_when" TERM 'killed.explore.dirt.shard-2-of-2.log.partial' '' -- \
    "$benchmark" "${long[@]}" --log killed.log > kill.out
grep -q "signalled: exit code 130" kill.out || { echo "FAIL: the killed shard: $(cat kill.out)" >&2; exit 1; }
[ ! -e killed.explore.dirt.shard-2-of-2.log ] || { echo "FAIL: the killed shard finished its log" >&2; exit 1; }
"$benchmark" "${long[@]}" --log killed.log > resumed.out
grep -q "resumed from killed.explore.dirt.shard-2-of-2.log.partial" resumed.out ||
    { echo "FAIL: the killed shard did not resume: $(cat resumed.out)" >&2; exit 1; }
ompl_benchmark_statistics -d clean.db clean.*.log > /dev/null
ompl_benchmark_statistics -d killed.db killed.*.log > /dev/null
"$python" "$compare" clean.db killed.db || { echo "FAIL: the resumed shard differs from the clean one" >&2; exit 1; }
echo "ShardResumeTest.sh: shards resume as a resubmitted sweep needs"

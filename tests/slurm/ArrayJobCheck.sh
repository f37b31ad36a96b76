#!/usr/bin/env bash
# Self-test of the private Slurm cluster (run by run-with-private-slurm.sh): a 4-task array job writes one file
# per task, a job that depends on it concatenates them, and the result must hold the task ids 1 2 3 4.
# Usage: ArrayJobCheck.sh OUT_DIR (emptied first; holds the jobs' files and logs)
set -euo pipefail

out=${1:?usage: ArrayJobCheck.sh OUT_DIR}
rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)

# shellcheck disable=SC2016 # the job, not this script, expands SLURM_ARRAY_TASK_ID
array=$(timeout 10 sbatch --parsable --array=1-4 --chdir="$out" --output="$out/array_%a.log" \
    --wrap 'echo $SLURM_ARRAY_TASK_ID > task_$SLURM_ARRAY_TASK_ID')
array=${array%%;*}
echo "array job $array submitted"

# --wait returns when the gathering job ends; when a task fails, the job is cancelled and writes nothing.
gather=$(timeout 60 sbatch --parsable --wait --dependency="afterok:$array" --kill-on-invalid-dep=yes \
    --chdir="$out" --output="$out/gather.log" --wrap 'cat task_1 task_2 task_3 task_4 > all') || {
    echo "ArrayJobCheck.sh: the gathering job failed, was cancelled or did not end within 60 s" >&2
    exit 1
}
echo "gathering job ${gather%%;*} done"

if [ ! -f "$out/all" ]; then
    echo "ArrayJobCheck.sh: no $out/all: a task of array job $array failed (see $out/array_*.log)" >&2
    exit 1
fi
got=$(paste -sd ' ' "$out/all")
if [ "$got" != "1 2 3 4" ]; then
    echo "ArrayJobCheck.sh: $out/all holds '$got', expected '1 2 3 4'" >&2
    exit 1
fi
echo "array job $array and its dependent job: ok"

#!/usr/bin/env bash
# ompl_dirt_worlds end to end: three hard worlds and three passable scattered ones of seed 2 are written with the
# comments that say how they were made, the same command writes the same files, and ompl_dirt_plan reads and plans
# on one of each. Usage: WorldsRun.sh WORK_DIR WORLDS_TOOL PLAN_TOOL
set -euo pipefail

work=${1:?usage: WorldsRun.sh WORK_DIR WORLDS_TOOL PLAN_TOOL}
worlds=${2:?ompl_dirt_worlds}
plan=${3:?ompl_dirt_plan}
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() {
    echo "WorldsRun.sh: $*" >&2
    exit 1
}

"$worlds" --out hard --worlds 0:3 --seed 2 --family hard > hard.out
"$worlds" --out scattered --worlds 0:3 --seed 2 --passable --quiet > scattered.out
grep -q "^3 worlds in hard" hard.out || fail "hard.out: $(cat hard.out)"
[ "$(grep -c "passable: a way of" hard.out)" -eq 3 ] || fail "not one passage per hard world: $(cat hard.out)"
for file in hard/hard_2_0.world hard/hard_2_1.world hard/hard_2_2.world scattered/solvable_2_0.world \
    scattered/solvable_2_1.world scattered/solvable_2_2.world; do
    [ -f "$file" ] || fail "no $file"
    head -n 4 "$file" | grep -q "^# generated: family .*, seed 2, index [0-2], attempt [0-9]*$" ||
        fail "$file does not say how it was made"
    grep -q "^# coverage 0\.3[0-9]* of the workspace$" "$file" || fail "$file records no coverage"
    grep -q "^# passage check: passable: a way of" "$file" || fail "$file records no passage check"
done
# Into a new directory, so that a tool that wrote nothing there cannot pass.
"$worlds" --out again --worlds 0:3 --seed 2 --family hard --quiet > /dev/null
[ "$(find again -name '*.world' | wc -l)" -eq 3 ] || fail "the second run did not write 3 worlds into again/"
diff -r hard again > /dev/null || fail "the same command wrote other hard worlds"

for file in hard/hard_2_1.world scattered/solvable_2_1.world; do
    # 0 an exact solution, 1 none within the budget; 2 would be a file it cannot read.
    status=0
    "$plan" --world "$file" --iterations 3000 --seed 1 --quiet > plan.out 2> plan.err || status=$?
    [ "$status" -le 1 ] || fail "ompl_dirt_plan on $file exited $status: $(cat plan.err)"
    grep -q "^world: *[a-z_0-9]* ($file)" plan.out || fail "ompl_dirt_plan did not read $file: $(cat plan.out)"
done
echo "WorldsRun.sh: hard and passable worlds written, reproducible and planned on"

#!/usr/bin/env python3
"""Checks that two ompl_benchmark_statistics databases hold the same deterministic runs.

Usage: compare_benchmark_databases.py WHOLE.db MERGED.db [--planner-prefix control_DIRT]

WHOLE.db is made from the logs of an unsharded benchmark, MERGED.db from the logs of its shards. For every planner
whose name starts with the prefix (DIRT's rows: with an iteration budget and a run seed they are reproducible), the
runs are matched by (experiment name, planner name, run seed) and every column is compared, except the wall-clock
and memory ones (their names hold "time" or "memory") and the table's own ids. The other planners' runs (SST and
RRT stop on wall time) must be the same runs, matched the same way, but their values are not compared. Exits 1,
listing the first differences, when a run is missing, extra or different; 2 on bad arguments.
"""

import argparse
import sqlite3
import sys


def runs_of(path, prefix):
    """{(experiment, planner, run seed): {column: value}} of the planners named prefix..., the column names, and the
    (experiment, planner, run seed) keys of the other planners' runs."""
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    columns = [row[1] for row in db.execute("PRAGMA table_info(runs)")]
    compared = [c for c in columns
                if c not in ("id", "experimentid", "plannerid") and "time" not in c and "memory" not in c]
    if "run_seed" not in columns and "run seed" not in columns:
        sys.exit(f"{path}: the runs table has no run seed column")
    seed = "run_seed" if "run_seed" in columns else "run seed"
    query = ("SELECT experiments.name, plannerConfigs.name, " + ", ".join(f'runs."{c}"' for c in compared) +
             " FROM runs JOIN experiments ON runs.experimentid = experiments.id"
             " JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id")
    runs, others = {}, set()
    for row in db.execute(query):
        experiment, planner, values = row[0], row[1], dict(zip(compared, row[2:]))
        key = (experiment, planner, values[seed])
        if not planner.startswith(prefix):
            if key in others:
                sys.exit(f"{path}: run {key} appears twice")
            others.add(key)
            continue
        if key in runs:
            sys.exit(f"{path}: run {key} appears twice")
        runs[key] = values
    return runs, compared, others


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("whole")
    parser.add_argument("merged")
    parser.add_argument("--planner-prefix", default="control_DIRT")
    args = parser.parse_args()
    whole, whole_columns, whole_others = runs_of(args.whole, args.planner_prefix)
    merged, merged_columns, merged_others = runs_of(args.merged, args.planner_prefix)
    problems = []
    for key in sorted(whole_others ^ merged_others):
        problems.append(f"{'missing in' if key in whole_others else 'extra in'} {args.merged}: {key}")
    if whole_columns != merged_columns:
        problems.append(f"columns differ: {sorted(set(whole_columns) ^ set(merged_columns))}")
    for key in sorted(set(whole) - set(merged)):
        problems.append(f"missing in {args.merged}: {key}")
    for key in sorted(set(merged) - set(whole)):
        problems.append(f"extra in {args.merged}: {key}")
    for key in sorted(set(whole) & set(merged)):
        for column, value in whole[key].items():
            if merged[key].get(column) != value:
                problems.append(f"{key} {column}: {value!r} against {merged[key].get(column)!r}")
    if not whole:
        problems.append(f"{args.whole} has no run of a planner named {args.planner_prefix}...")
    if problems:
        print(f"{len(problems)} differences between {args.whole} and {args.merged}:", file=sys.stderr)
        for problem in problems[:20]:
            print("  " + problem, file=sys.stderr)
        return 1
    planners = sorted({key[:2] for key in whole})
    print(f"{len(whole)} runs of {len(planners)} (experiment, planner) pairs equal in "
          f"{len(whole_columns) - 1} columns each; the same {len(whole_others)} runs of the other planners")
    return 0


if __name__ == "__main__":
    sys.exit(main())

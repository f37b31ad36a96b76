#!/usr/bin/env python3
"""A benchmark database (ompl_benchmark_statistics -d DB LOGS) as a table of numpy columns, without pandas.

    python3 scripts/benchmark_frame.py DB [--plot OUT.png] [--csv OUT.csv]

prints one line per (experiment, planner): runs, solved runs, the median time and iterations to a first solution
(an unsolved run counting as never, as ompl_dirt_report does) and the mean final cost of the solved runs; --plot
draws the median best cost over time of every planner, one panel per experiment; --csv writes every run.

As a module: read_frame(db) gives every column of the runs table, joined with the experiment's and planner's names,
as numpy arrays (NULL -> nan); summarize(frame) the table above; read_progress(db) the cost-over-time samples.
"""
import argparse
import csv
import math
import os
import pathlib
import sqlite3
import sys

import numpy as np


def _connect(db):
    """Read-only, so that a missing file is an error and not a new empty database."""
    if not os.path.isfile(db):
        raise ValueError("no such file")
    return sqlite3.connect(pathlib.Path(db).resolve().as_uri() + "?mode=ro", uri=True)


def _columns(connection, table):
    return [row[1] for row in connection.execute(f"PRAGMA table_info({table})")]


def _numeric(values):
    return np.array([math.nan if v is None else float(v) for v in values], dtype=float)


def read_frame(db):
    """Every run: {'experiment': names, 'planner': names, <runs column>: float array, ...}, one entry per run."""
    with _connect(db) as connection:
        tables = {row[0] for row in connection.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        if not {"runs", "experiments", "plannerConfigs"} <= tables:
            raise ValueError(f"{db}: not a benchmark database (no runs, experiments and plannerConfigs tables)")
        run_columns = [c for c in _columns(connection, "runs") if c not in ("experimentid", "plannerid")]
        rows = connection.execute(
            "SELECT experiments.name, plannerConfigs.name, " + ", ".join(f"runs.\"{c}\"" for c in run_columns) +
            " FROM runs JOIN experiments ON runs.experimentid = experiments.id"
            " JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id ORDER BY runs.id").fetchall()
    frame = {
        "experiment": np.array([r[0] for r in rows], dtype=object),
        # OMPL prefixes control planners with "control_".
        "planner": np.array([r[1][len("control_"):] if r[1].startswith("control_") else r[1] for r in rows],
                            dtype=object),
    }
    for i, column in enumerate(run_columns):
        frame[column] = _numeric([r[2 + i] for r in rows])
    return frame


def _column(frame, name):
    n = len(frame["experiment"])
    return frame.get(name, np.full(n, math.nan))


def summarize(frame):
    """One dict per (experiment, planner), in order of appearance."""
    keys = list(dict.fromkeys(zip(frame["experiment"], frame["planner"])))
    solved = _column(frame, "solved") == 1
    first_time = np.where(solved, _column(frame, "first_solution_time"), math.inf)
    first_iterations = np.where(solved, _column(frame, "first_solution_iterations"), math.inf)
    final_cost = _column(frame, "best_cost")
    rows = []
    for experiment, planner in keys:
        mine = (frame["experiment"] == experiment) & (frame["planner"] == planner)
        solved_mine = mine & solved
        rows.append({
            "experiment": experiment,
            "planner": planner,
            "runs": int(mine.sum()),
            "solved": int(solved_mine.sum()),
            "median_first_solution_time": float(np.median(first_time[mine])),
            "median_first_solution_iterations": float(np.median(first_iterations[mine])),
            "mean_final_cost": float(np.mean(final_cost[solved_mine])) if solved_mine.any() else math.nan,
        })
    return rows


def read_progress(db):
    """{(experiment, planner): [(times, best costs) per run]} from the progress table (empty without one)."""
    with _connect(db) as connection:
        tables = {row[0] for row in connection.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        if "progress" not in tables or "best_cost" not in _columns(connection, "progress"):
            return {}
        rows = connection.execute(
            "SELECT experiments.name, plannerConfigs.name, progress.runid, progress.time, progress.best_cost"
            " FROM progress JOIN runs ON progress.runid = runs.id"
            " JOIN experiments ON runs.experimentid = experiments.id"
            " JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id ORDER BY progress.runid, progress.time"
        ).fetchall()
    runs = {}
    for experiment, planner, run, time, cost in rows:
        planner = planner[len("control_"):] if planner.startswith("control_") else planner
        runs.setdefault((experiment, planner), {}).setdefault(run, []).append(
            (time, math.inf if cost is None else cost))
    return {key: [(np.array([t for t, _ in s]), np.array([c for _, c in s])) for s in by_run.values()]
            for key, by_run in runs.items()}


def median_cost_over_time(series, times):
    """The median over runs of the best cost held at each of `times` (inf before a run's first solution)."""
    held = []
    for run_times, costs in series:
        index = np.searchsorted(run_times, times, side="right") - 1
        held.append(np.where(index >= 0, costs[np.maximum(index, 0)], math.inf))
    return np.median(np.array(held), axis=0)


def plot(progress, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    experiments = list(dict.fromkeys(e for e, _ in progress))
    fig, axes = plt.subplots(1, max(1, len(experiments)), figsize=(6 * max(1, len(experiments)), 4.5),
                             squeeze=False)
    for ax, experiment in zip(axes[0], experiments):
        for (e, planner), series in progress.items():
            if e != experiment:
                continue
            end = max(t[-1] for t, _ in series if len(t))
            times = np.linspace(0, end, 200)
            median = median_cost_over_time(series, times)
            finite = np.isfinite(median)
            ax.plot(times[finite], median[finite], label=planner)
        ax.set_title(experiment)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("median best cost (s)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("db", help="a database of ompl_benchmark_statistics")
    parser.add_argument("--plot", metavar="OUT.png", help="draw the median best cost over time")
    parser.add_argument("--csv", metavar="OUT.csv", help="write every run with every column")
    args = parser.parse_args(argv)
    try:
        frame = read_frame(args.db)
    except (sqlite3.Error, ValueError) as error:
        print(f"benchmark_frame.py: error: {args.db}: {error}", file=sys.stderr)
        return 2
    print(f"{'experiment':<16} {'planner':<28} {'runs':>5} {'solved':>6} {'median t first (s)':>19} "
          f"{'median it first':>15} {'mean final cost':>15}")
    for row in summarize(frame):
        print(f"{row['experiment']:<16} {row['planner']:<28} {row['runs']:>5} {row['solved']:>6} "
              f"{row['median_first_solution_time']:>19.4g} {row['median_first_solution_iterations']:>15.6g} "
              f"{row['mean_final_cost']:>15.2f}")
    if args.csv:
        names = list(frame)
        with open(args.csv, "w", newline="") as out:
            writer = csv.writer(out)
            writer.writerow(names)
            for i in range(len(frame["experiment"])):
                writer.writerow([frame[n][i] for n in names])
        print(f"runs: {args.csv}")
    if args.plot:
        plot(read_progress(args.db), args.plot)
        print(f"plot: {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""A benchmark database (ompl_benchmark_statistics -d DB LOGS) as a table of numpy columns, without pandas, and the
report's plots.

    python3 scripts/benchmark_frame.py DB [--plots DIR [--markdown REPORT.md]] [--plot OUT.png] [--csv OUT.csv]

prints one line per (experiment, planner): runs, solved runs, the median time and iterations to a first solution
(an unsolved run counting as never) and the mean final cost of the solved runs, as ompl_dirt_report
(benchmark_report.py) prints them.
--plots writes the report's two SVG plots per experiment (world) into DIR: <world>_best_cost.svg, the median over
runs of the duration of the solution each run holds over time, with a band from the runs' 25 % to 75 % quantile (a
run without a solution counting as infinite), and <world>_success.svg, the fraction of runs with a solution by time
t; with --markdown they are linked at the end of the report ompl_dirt_report wrote there. --plot draws the best-cost
panels of every experiment side by side into one picture; --csv writes every run. The plots need matplotlib
(python3-matplotlib).

As a module: read_frame(db) gives every column of the runs table, joined with the experiment's and planner's names,
as numpy arrays (NULL -> nan); read_progress(db) the cost-over-time samples; experiments(frame, progress) the
runs of each experiment and planner that the report and the plots read; planner_summary(runs) the run statistics
of one planner's runs, the one summary of the report's tables; summarize(frame) that summary per experiment and
planner; cost_over_time(run, times) the solution a run holds at given times.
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


def read_run_progress(db):
    """{run id: (times, best costs)} from the progress table, by time (empty without one; a NULL cost is inf)."""
    with _connect(db) as connection:
        tables = {row[0] for row in connection.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        if "progress" not in tables or "best_cost" not in _columns(connection, "progress"):
            return {}
        rows = connection.execute("SELECT runid, time, best_cost FROM progress WHERE runid IS NOT NULL AND time IS"
                                  " NOT NULL ORDER BY runid, time").fetchall()
    samples = {}
    for run, time, cost in rows:
        samples.setdefault(int(run), []).append((time, math.inf if cost is None else cost))
    return {run: (np.array([t for t, _ in s], dtype=float), np.array([c for _, c in s], dtype=float))
            for run, s in samples.items()}


def read_progress(db):
    """{(experiment, planner): [(times, best costs) per run]} from the progress table (empty without one)."""
    frame, by_run = read_frame(db), read_run_progress(db)
    progress = {}
    for i, run in enumerate(frame["id"]):
        if int(run) in by_run:
            progress.setdefault((frame["experiment"][i], frame["planner"][i]), []).append(by_run[int(run)])
    return progress


EDGE_KINDS = ("informed", "random")
EDGE_OUTCOMES = ("accepted", "collision", "pruned", "branch_and_bound")


RUN_NUMBERS = ("solved", "time", "iterations", "propagations", "first_solution_iterations", "first_solution_time",
               "first_solution_cost", "best_solution_iterations", "best_solution_time", "best_solution_cost",
               "solution_duration") + tuple(f"{k}_edges_{o}" for k in EDGE_KINDS for o in EDGE_OUTCOMES)


def experiments(frame, progress):
    """{experiment: {planner: [run]}} in order of appearance, `progress` as read_run_progress() gives it. A run is a
    dict of the numbers the report and the plots read: solved, time, iterations, propagations, first/best
    (time, cost) and iterations, duration (inf when unsolved or missing), its progress (times, costs) and DIRT's
    edge outcomes per kind, {outcome: count} (None for other planners, which lack them)."""
    none = (np.array([]), np.array([]))
    columns = {name: _column(frame, name).tolist() for name in RUN_NUMBERS}
    grouped = {}
    for i, run_id in enumerate(frame["id"].tolist()):
        value = {name: column[i] for name, column in columns.items()}
        edges = {kind: [value[f"{kind}_edges_{o}"] for o in EDGE_OUTCOMES] for kind in EDGE_KINDS}
        run = {"solved": value["solved"] == 1, "time": value["time"],
               "iterations": value["iterations"], "propagations": value["propagations"],
               "first": (value["first_solution_time"], value["first_solution_cost"]),
               "best": (value["best_solution_time"], value["best_solution_cost"]),
               "first_iterations": value["first_solution_iterations"],
               "best_iterations": value["best_solution_iterations"],
               "duration": math.inf if math.isnan(value["solution_duration"]) else value["solution_duration"],
               "progress": progress.get(int(run_id), none),
               "edges": {kind: None if any(math.isnan(c) for c in counts) else
                         dict(zip(EDGE_OUTCOMES, map(int, counts))) for kind, counts in edges.items()}}
        grouped.setdefault(frame["experiment"][i], {}).setdefault(frame["planner"][i], []).append(run)
    return grouped


def _first_solution(run, index):
    """The planner's record of its first exact solution (index 0: time, 1: cost), else the first progress sample
    with a finite cost; inf when the run did not solve, nan when a solved run says nothing about it."""
    if not run["solved"]:
        return math.inf
    if math.isfinite(run["first"][index]):
        return run["first"][index]
    times, costs = run["progress"]
    finite = np.flatnonzero(np.isfinite(costs))
    return float((times, costs)[index][finite[0]]) if len(finite) else math.nan


def first_solution_time(run):
    """The time of a run's first exact solution (_first_solution())."""
    return _first_solution(run, 0)


def first_solution_cost(run):
    """The cost (duration, s) of a run's first exact solution, found as first_solution_time() finds its time."""
    return _first_solution(run, 1)


def median(values):
    """The median; nan when `values` is empty or holds a nan (inf, an unsolved run, counts as the largest)."""
    values = sorted(values)
    if not values or any(math.isnan(v) for v in values):
        return math.nan
    n = len(values)
    return values[n // 2] if n % 2 else 0.5 * (values[n // 2 - 1] + values[n // 2])


def _total(values):
    """The sum in order, one addition at a time (Python 3.12's sum() of floats compensates its rounding), so that
    the statistics are the same numbers in every Python."""
    total = 0.0
    for v in values:
        total += v
    return total


def _mean_over_solved(runs, value):
    """The mean of the finite values of the solved runs; nan when none has one."""
    values = [v for v in (value(run) for run in runs if run["solved"]) if math.isfinite(v)]
    return _total(values) / len(values) if values else math.nan


def _median_over_runs(runs, value):
    """The median over all runs, an unsolved run counting as inf; nan when a solved run lacks the value."""
    return median([value(run) if run["solved"] else math.inf for run in runs])


def _rate_per_second(runs, count):
    """A count over all run time: its total over the runs that have it and a time, divided by their total time."""
    counted = [(run[count], run["time"]) for run in runs if math.isfinite(run[count]) and math.isfinite(run["time"])]
    seconds = _total(t for _, t in counted)
    return _total(c for c, _ in counted) / seconds if seconds > 0 else math.nan


def planner_summary(runs):
    """The run statistics of one planner's runs, the numbers of the report's tables: the paper's means over the
    solved runs, medians over all runs (an unsolved run counting as never), the rates over all run time, and
    DIRT's edge outcomes summed per kind (None when no run has them)."""
    first_iterations = lambda run: run["first_iterations"] if run["first_iterations"] > 0 else math.nan
    final_iterations = lambda run: run["best_iterations"] if run["best_iterations"] > 0 else math.nan
    final_cost = lambda run: run["duration"]
    edges = {}
    for kind in EDGE_KINDS:
        reported = [run["edges"][kind] for run in runs if run["edges"][kind] is not None]
        edges[kind] = {o: sum(r[o] for r in reported) for o in EDGE_OUTCOMES} if reported else None
    return {"runs": len(runs), "solved": sum(1 for run in runs if run["solved"]),
            "mean_first_solution_iterations": _mean_over_solved(runs, first_iterations),
            "mean_first_solution_cost": _mean_over_solved(runs, first_solution_cost),
            "mean_final_solution_iterations": _mean_over_solved(runs, final_iterations),
            "mean_final_cost": _mean_over_solved(runs, final_cost),
            "median_first_solution_time": _median_over_runs(runs, first_solution_time),
            "median_first_solution_iterations": _median_over_runs(runs, first_iterations),
            "median_first_solution_cost": _median_over_runs(runs, first_solution_cost),
            "median_final_cost": _median_over_runs(runs, final_cost),
            "iterations_per_second": _rate_per_second(runs, "iterations"),
            "propagations_per_second": _rate_per_second(runs, "propagations"),
            "edges": edges}


def summarize(frame, progress=None):
    """planner_summary() of every (experiment, planner), in order of appearance, with the experiment and planner
    names; `progress` (read_run_progress()) gives the first solutions of runs that did not record theirs."""
    return [{"experiment": experiment, "planner": planner, **planner_summary(runs)}
            for experiment, planners in experiments(frame, progress or {}).items()
            for planner, runs in planners.items()]


def cost_over_time(run, times):
    """The duration of the solution a run holds at each of `times` (inf before its first), as ompl_dirt_report's
    best cost over time: its progress samples and its exactly timed first and final solutions, the last at or before
    t; from the end of the run on, the solution it ended with."""
    events = list(zip(*run["progress"]))
    if run["solved"]:
        for time, cost in (run["first"], run["best"], (run["time"], run["duration"])):
            if math.isfinite(time) and math.isfinite(cost):
                events.append((time, cost))
    # Stable, so that of events at one time the end of the run, added last, wins.
    events.sort(key=lambda event: event[0])
    event_times = np.array([t for t, _ in events], dtype=float)
    event_costs = np.array([c for _, c in events] + [math.inf], dtype=float)
    index = np.searchsorted(event_times, times, side="right") - 1
    return event_costs[index]  # index -1 (before every event) reads the appended inf


def quantile(values, q):
    """The q-quantile interpolated between neighbouring order statistics; inf when it falls among unsolved (inf)
    runs, where numpy's interpolation would give nan."""
    values = np.sort(np.asarray(values, dtype=float))
    position = q * (len(values) - 1)
    below = int(math.floor(position))
    fraction = position - below
    if below + 1 >= len(values) or fraction == 0 or math.isinf(values[below + 1]):
        return values[below] if fraction == 0 or below + 1 >= len(values) else values[below + 1]
    return values[below] + fraction * (values[below + 1] - values[below])


def time_grid(planners, points=200):
    """The times the plots are drawn at: log-spaced from a little before the earliest first solution to the longest
    run."""
    earliest, latest = math.inf, 0.0
    for runs in planners.values():
        for run in runs:
            if math.isfinite(run["time"]):
                latest = max(latest, run["time"])
            first = first_solution_time(run)
            if math.isfinite(first) and first > 0:
                earliest = min(earliest, first)
            times = run["progress"][0]
            if len(times):
                latest = max(latest, float(times.max()))
                if (times > 0).any():
                    earliest = min(earliest, float(times[times > 0].min()))
    latest = latest if latest > 0 else 1.0
    start = 10 ** math.floor(math.log10(earliest)) if math.isfinite(earliest) else latest / 1000
    start = min(max(start, latest * 1e-5), latest / 10)
    return np.geomspace(start, latest, points)


def _pyplot():
    """matplotlib's pyplot without a display, text in SVGs as text; SystemExit with a clear message without it."""
    try:
        import matplotlib
    except ImportError as error:
        raise SystemExit(f"benchmark_frame.py: error: the plots need matplotlib (Debian: python3-matplotlib): {error}")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"svg.fonttype": "none", "svg.hashsalt": "ompl_dirt"})
    return plt


def _log_time_axis(ax, grid):
    """A log time axis over `grid`, labelled at 1, 2 and 5 times the powers of ten, in plain numbers (its range set
    here, so that a plot without a finite value still has one)."""
    from matplotlib import ticker

    ax.set_xscale("log")
    ax.set_xlim(grid[0], grid[-1])
    ax.xaxis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda x, _: f"{x:g}"))
    ax.xaxis.set_minor_formatter(ticker.NullFormatter())
    ax.set_xlabel("time (s, log scale)")


def draw_best_cost(ax, experiment, planners, grid):
    """Per planner the median over runs of cost_over_time() as a line, and behind it a faint band from the 25 % to
    the 75 % quantile over all runs, an unsolved run counting as infinite (the band reaches the top of the plot while
    fewer than three quarters of the runs are solved)."""
    curves = []
    for planner, runs in planners.items():
        held = np.array([cost_over_time(run, grid) for run in runs])
        curves.append((planner, np.median(held, axis=0), [quantile(held[:, i], 0.25) for i in range(len(grid))],
                       [quantile(held[:, i], 0.75) for i in range(len(grid))]))
    finite = [v for _, *values in curves for series in values for v in series if math.isfinite(v)]
    top = max(finite) * 1.05 if finite else 1.0
    bottom = min(finite) * 0.95 if finite else 0.0
    for planner, median, low, high in curves:
        line, = ax.plot(grid, np.where(np.isfinite(median), median, np.nan), label=planner, lw=2,
                        gid=f"median-{planner}")
        low, high = np.array(low), np.array(high)
        ax.fill_between(grid, low, np.minimum(high, top), where=np.isfinite(low), color=line.get_color(),
                        alpha=0.15, lw=0, gid=f"band-{planner}")
    ax.set_ylim(bottom, top)
    _log_time_axis(ax, grid)
    ax.set_title(f"{experiment}: best solution duration over time (median over runs)", fontsize=10)
    ax.set_ylabel("solution duration (s)")
    ax.legend(fontsize=7, loc="best")
    ax.text(0.02, 0.02, "line: median of the runs\nband: 25-75 % of the runs\n(a run without a solution\nyet counts "
            "as infinite)", transform=ax.transAxes, fontsize=7, color="#555555", va="bottom")


def draw_success(ax, experiment, planners, grid):
    """Per planner the fraction of runs with a solution by time t."""
    for planner, runs in planners.items():
        firsts = np.array([first_solution_time(run) for run in runs])
        ax.plot(grid, [(firsts <= t).mean() for t in grid], label=planner, lw=2, gid=f"solved-{planner}")
    ax.set_ylim(0, 1)
    _log_time_axis(ax, grid)
    ax.set_title(f"{experiment}: runs with a solution", fontsize=10)
    ax.set_ylabel("fraction of runs solved")
    ax.legend(fontsize=7, loc="lower right")


def slug(name, used):
    """`name` as a file name: letters and digits lower-cased, the rest '_'; made unique among `used` with -2, -3."""
    base = "".join(c.lower() if c.isascii() and c.isalnum() else "_" for c in name) or "experiment"
    name, k = base, 2
    while name in used:
        name, k = f"{base}-{k}", k + 1
    used.add(name)
    return name


def write_report_plots(grouped, directory, markdown=None):
    """The two SVG plots of every experiment into `directory` (created); links to them appended to the Markdown file
    `markdown`, relative to its folder. Returns the files written."""
    plt = _pyplot()
    os.makedirs(directory, exist_ok=True)
    written, used = [], set()
    for experiment, planners in grouped.items():
        name, grid = slug(experiment, used), time_grid(planners)
        for kind, draw in (("best_cost", draw_best_cost), ("success", draw_success)):
            fig, ax = plt.subplots(figsize=(7.2, 4.5))
            draw(ax, experiment, planners, grid)
            ax.grid(True, color="#e0e0e0")
            fig.tight_layout()
            path = os.path.join(directory, f"{name}_{kind}.svg")
            fig.savefig(path, metadata={"Date": None})
            plt.close(fig)
            written.append((experiment, kind, path))
    if markdown:
        base = os.path.dirname(os.path.abspath(markdown))
        what = {"best_cost": "best cost over time", "success": "success over time"}
        escaped = lambda text: "".join("\\" + c if c in "|*_`" else c for c in text.replace("\n", " "))
        with open(markdown, "a") as out:
            out.write("\n## Plots\n\n")
            for experiment, kind, path in written:
                link = os.path.relpath(os.path.abspath(path), base).replace(os.sep, "/")
                out.write(f"![{escaped(experiment)}: {what[kind]}]({link})\n")
    return [path for _, _, path in written]


def plot(grouped, out):
    """The best-cost panels of every experiment side by side in one picture (PNG, or what `out`'s suffix says)."""
    plt = _pyplot()
    count = max(1, len(grouped))
    fig, axes = plt.subplots(1, count, figsize=(6 * count, 4.5), squeeze=False)
    for ax, (experiment, planners) in zip(axes[0], grouped.items()):
        draw_best_cost(ax, experiment, planners, time_grid(planners))
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("db", help="a database of ompl_benchmark_statistics")
    parser.add_argument("--plots", metavar="DIR", help="write the report's SVG plots, two per experiment, into DIR")
    parser.add_argument("--markdown", metavar="REPORT.md", help="with --plots: append links to them to REPORT.md")
    parser.add_argument("--plot", metavar="OUT.png", help="draw the best-cost panels of every experiment")
    parser.add_argument("--csv", metavar="OUT.csv", help="write every run with every column")
    args = parser.parse_args(argv)
    if args.markdown and not args.plots:
        parser.error("--markdown needs --plots")
    try:
        frame = read_frame(args.db)
        if (args.plots or args.plot) and len(frame["experiment"]) == 0:
            raise ValueError("holds no benchmark runs")
        grouped = experiments(frame, read_run_progress(args.db))
    except (sqlite3.Error, ValueError) as error:
        print(f"benchmark_frame.py: error: {args.db}: {error}", file=sys.stderr)
        return 2
    print(f"{'experiment':<16} {'planner':<28} {'runs':>5} {'solved':>6} {'median t first (s)':>19} "
          f"{'median it first':>15} {'mean final cost':>15}")
    for row in (dict(planner_summary(runs), experiment=experiment, planner=planner)
                for experiment, planners in grouped.items() for planner, runs in planners.items()):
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
    if args.plots:
        for path in write_report_plots(grouped, args.plots, args.markdown):
            print(f"plot: {path}")
    if args.plot:
        plot(grouped, args.plot)
        print(f"plot: {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""ompl_dirt_report: the DIRT paper's comparison table, as Markdown, from the SQLite database that
`ompl_benchmark_statistics -d DB LOG...` makes of ompl_dirt_benchmark's logs. Run with --help for the usage.

The path of one report: main() -> parse_command_line() -> read_report_database() (checks the tables and columns
OMPL always writes, then benchmark_frame.read_frame() and experiments(): runs grouped by experiment name, i.e.
world, then planner) -> markdown() with benchmark_frame.planner_summary() per planner -> printed, and written to
--markdown. The statistics are benchmark_frame.py's; its --plots draws the plots.
"""
import math
import os
import sqlite3
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchmark_frame as frame  # noqa: E402

PROGRAM = "ompl_dirt_report"
HELP = f"""Usage: {PROGRAM} DB [--markdown OUT.md]

Reads DB, made by `ompl_benchmark_statistics -d DB LOG...` from ompl_dirt_benchmark's logs, and
prints per experiment (world) the DIRT paper's table as Markdown: NumSolns, FirstSolnIters,
FirstSolnCost, FinalSolnIters, FinalSolnCost, the median time to a first solution and the
iterations per second of each planner (and propagation steps per second, when the runs log
"propagations"); the best cost over time: per planner and time t of 0.01, 0.03, 0.1, ... s up to
the longest run, the mean / median (solved/runs) of the solution durations the runs hold at t; and
for DIRT the maneuver outcomes: how many of its informed and random candidate edges were accepted,
collided, were pruned or cut by branch and bound, summed over the runs (a note under each table says
which statistic each is). Columns are read by name; a column OMPL always writes that DB lacks is an
error, a run property a log lacks is left out of the tables. The plots (best cost and success over
time per world, as SVG) are matplotlib's: scripts/benchmark_frame.py DB --plots DIR --markdown OUT.md
writes them and links them at the end of OUT.md.

Options:
  --markdown OUT.md     also write the Markdown to OUT.md
  -h [ --help ]         print this help and exit

Exit status: 0 report written; 1 an output file could not be written;
             2 bad command line, or DB missing or not such a database (one line on stderr).
"""
EXIT_FAILURE, EXIT_USAGE = 1, 2
TABLE_TIMES = (0.01, 0.03, 0.1, 0.3, 1, 3, 10, 30, 100)
NONE = "—"


class UsageError(Exception):
    """A command line or database the user has to fix: exit status 2."""


def parse_command_line(argv):
    """{'help', 'database', 'markdown'} of the arguments `argv` (without the program); UsageError for a bad one."""
    line, databases, args = {"help": False, "markdown": None}, [], list(argv)
    while args:
        arg = args.pop(0)
        if arg in ("-h", "--help"):
            line["help"] = True
        elif arg == "--markdown" or arg.startswith("--markdown="):
            if arg == "--markdown" and not args:
                raise UsageError("the required argument for option '--markdown' is missing (see --help)")
            line["markdown"] = arg.split("=", 1)[1] if "=" in arg else args.pop(0)
        elif arg == "--":
            databases += args
            args = []
        elif arg.startswith("-") and arg != "-":
            raise UsageError(f"unrecognised option '{arg}' (see --help)")
        else:
            databases.append(arg)
    if line["help"]:
        return line
    if line["markdown"] == "":
        raise UsageError("--markdown: empty path")
    if not databases:
        raise UsageError(f"no database given (usage: {PROGRAM} DB [--markdown OUT.md])")
    if len(databases) > 1:
        raise UsageError(f"more than one database: '{databases[0]}' and '{databases[1]}'")
    line["database"] = databases[0]
    parent = os.path.dirname(line["markdown"] or "")
    if parent and not os.path.isdir(parent):
        raise UsageError(f"--markdown: directory '{parent}' does not exist")
    return line


# ---- The database ------------------------------------------------------------------------------------------------

def _not_a_benchmark_database(path, what):
    return UsageError(f"'{path}' is not an ompl_benchmark_statistics database ({what})")


def _check_tables(connection, path, progress=False):
    """The tables and columns OMPL always writes (with `progress`, those of the progress samples when it has its
    best cost); UsageError naming the first one `path` lacks."""
    tables = {row[0] for row in connection.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    for table in ("experiments", "plannerConfigs", "runs"):
        if table not in tables:
            raise _not_a_benchmark_database(path, f"no table '{table}'")
    required = {"runs": ("solved", "time", "id", "experimentid", "plannerid"), "experiments": ("id", "name"),
                "plannerConfigs": ("id", "name")}
    if progress:
        has_costs = "progress" in tables and "best_cost" in frame._columns(connection, "progress")
        required = {"progress": ("runid", "time")} if has_costs else {}
    for table, columns in required.items():
        present = frame._columns(connection, table)
        for column in columns:
            if column not in present:
                raise _not_a_benchmark_database(path, f"no column {table}.{column}")


def _experiment_rows(connection):
    """{name: [row]} of the experiments table, in the order of each name's first row; a row maps every column but
    the long "setup" to its text as SQLite writes it ("" for NULL)."""
    columns = [c for c in frame._columns(connection, "experiments") if c != "setup"]
    select = ", ".join(f'CAST("{c}" AS TEXT)' for c in columns)
    rows = {}
    for values in connection.execute(f"SELECT {select} FROM experiments ORDER BY id"):
        row = {c: "" if v is None else v for c, v in zip(columns, values)}
        rows.setdefault(row["name"], []).append(row)
    return rows


def read_report_database(path):
    """[(name, experiment rows, {planner: [run]})] of the database at `path`, the experiments in the order of their
    first row, without those that have no runs. UsageError for a file that is not such a database."""
    if not os.path.exists(path):
        raise UsageError(f"no database '{path}'")
    if os.path.isdir(path):
        raise UsageError(f"'{path}' is a directory, not a database")
    try:
        with frame._connect(path) as connection:
            _check_tables(connection, path)
            rows = _experiment_rows(connection)
        runs = frame.read_frame(path)
        if len(runs["experiment"]) == 0:
            raise UsageError(f"'{path}' holds no benchmark runs")
        with frame._connect(path) as connection:
            _check_tables(connection, path, progress=True)
        grouped = frame.experiments(runs, frame.read_run_progress(path))
    except (sqlite3.DatabaseError, ValueError) as error:
        raise _not_a_benchmark_database(path, str(error)) from None
    return [(name, rows[name], grouped[name]) for name in rows if name in grouped]


# ---- Formatting --------------------------------------------------------------------------------------------------

def fixed(value, decimals):
    """`value` with `decimals` digits after the point; N/A for nan, ∞ for an infinity."""
    if math.isnan(value):
        return "N/A"
    return "∞" if math.isinf(value) else f"{value:.{decimals}f}"


def significant(value):
    """Three significant digits, never in exponent notation."""
    if not math.isfinite(value) or value == 0:
        return fixed(value, 0)
    return fixed(value, max(0, 2 - math.floor(math.log10(abs(value)))))


def text(value):
    """`value` as Markdown text: |, *, _ and ` escaped, line breaks as blanks."""
    return "".join("\\" + c if c in "|*_`" else c for c in value.replace("\n", " "))


def _value(rows, column):
    """A column of an experiment's rows: the first non-empty value."""
    return next((row[column] for row in rows if row.get(column, "") != ""), "")


def _join(items):
    return ", ".join(items)


# ---- The tables --------------------------------------------------------------------------------------------------

def _collision_fraction(edges):
    tried = sum(edges.values()) if edges else 0
    return edges["collision"] / tried if tried else math.nan


def main_table(planners, summaries):
    # Databases from before the planners logged "propagations" (or of planners that do not) keep the table they
    # always had.
    propagations = any(math.isfinite(s["propagations_per_second"]) for s in summaries)
    md = ("| Planner | NumSolns | FirstSolnIters | FirstSolnCost | FinalSolnIters | FinalSolnCost | median time to "
          "first solution (s) | iterations/s |" + (" propagation steps/s |" if propagations else "") + "\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|" + ("---:|" if propagations else "") + "\n")
    for planner, s in zip(planners, summaries):
        md += (f"| {text(planner)} | {s['solved']}/{s['runs']} | {fixed(s['mean_first_solution_iterations'], 0)} | "
               f"{fixed(s['mean_first_solution_cost'], 2)} | {fixed(s['mean_final_solution_iterations'], 0)} | "
               f"{fixed(s['mean_final_cost'], 2)} | {significant(s['median_first_solution_time'])} | "
               f"{fixed(s['iterations_per_second'], 0)} |")
        md += f" {fixed(s['propagations_per_second'], 0)} |\n" if propagations else "\n"
    md += ("\nNumSolns: runs that ended with an exact solution, of all runs. FirstSolnIters, FirstSolnCost, "
           "FinalSolnIters, FinalSolnCost: means over those runs (as in the DIRT paper); costs are solution durations "
           "in s; \"first\" is the run's first exact solution, \"final\" the one it ended with (FinalSolnIters: the "
           "iteration that found it). Median time to first solution: over all runs, a run without a solution "
           "counting as never (∞ when fewer than half solved). Iterations/s: all iterations over all run time.")
    if propagations:
        md += (" Propagation steps/s: all propagation steps integrated (the run property \"propagations\") over all "
               "run time, as for iterations/s.")
    md += (" RRT stops at its first solution, so its first and final solutions are one; SST ranks solutions by a "
           "lower bound of the duration, so its final duration can exceed its first. N/A: not reported by the "
           "planner.\n")
    md += ("\nMedians over all runs (a run without a solution counts as ∞):\n\n"
           "| Planner | FirstSolnIters | FirstSolnCost | FinalSolnCost |\n|---|---:|---:|---:|\n")
    for planner, s in zip(planners, summaries):
        md += (f"| {text(planner)} | {fixed(s['median_first_solution_iterations'], 0)} | "
               f"{fixed(s['median_first_solution_cost'], 2)} | {fixed(s['median_final_cost'], 2)} |\n")
    return md


def _longest_run_time(planners):
    """The longest wall time of the experiment's runs (s); 0 when no run has one."""
    return max([run["time"] for runs in planners.values() for run in runs if math.isfinite(run["time"])], default=0)


def cost_over_time_table(planners):
    """Per planner and time t, the cost of the solutions the runs hold at t as "mean / median (solved/runs)"; the
    times 1-3-10 steps up to the longest run (a little beyond, as a 10 s budget gives runs of 10.00x s)."""
    longest = _longest_run_time(planners)
    times = [t for i, t in enumerate(TABLE_TIMES) if i == 0 or t <= longest * 1.01]
    md = ("\nBest cost over time: the duration (s) of the solution each run holds at time t, as mean / median "
          "(solved/runs):\n\n| Planner |" + "".join(f" {t:g} s |" for t in times) + "\n|---|" +
          "---:|" * len(times) + "\n")
    for planner, runs in planners.items():
        held = [frame.cost_over_time(run, times) for run in runs]
        md += f"| {text(planner)} |"
        for i in range(len(times)):
            at_t = [float(costs[i]) for costs in held]
            solved = [c for c in at_t if math.isfinite(c)]
            median = frame.median(at_t)
            mean = fixed(frame._total(solved) / len(solved), 2) if solved else NONE
            md += f" {mean} / {fixed(median, 2) if math.isfinite(median) else NONE} ({len(solved)}/{len(at_t)}) |"
        md += "\n"
    md += ("\nMean: over the runs with an exact solution by t. Median: over all runs, a run without one counting as ∞ "
           "(— unless more than half have one). Solved: the runs with a solution by t, of all runs. A run's best cost "
           "at t is the duration of the solution it holds at t, from its progress samples (every 0.01 s unless "
           "`ompl_dirt_benchmark --progress-interval` set another period) and its exactly timed first and final "
           "solutions; a run that stopped before t counts with the solution it ended with, the one FinalSolnCost "
           "averages.")
    if longest > 0:
        md += f" Times up to the longest run ({significant(longest)} s)."
    return md + "\n"


def maneuver_outcomes_table(planners, summaries):
    """Per DIRT planner and edge kind, what became of the candidate edges over all runs; "" without any."""
    rows = ""
    for planner, s in zip(planners, summaries):
        for kind, edges in s["edges"].items():
            if edges is not None:
                rows += (f"| {text(planner)} | {kind} | {edges['accepted']} | {edges['collision']} | "
                         f"{edges['pruned']} | {edges['branch_and_bound']} | "
                         f"{fixed(_collision_fraction(edges), 3)} |\n")
    if not rows:
        return ""
    return ("\nManeuver outcomes (DIRT's candidate edges, summed over the runs):\n\n"
            "| Planner | Edges | Accepted | Collision | Pruned | Branch and bound | Collision fraction |\n"
            "|---|---|---:|---:|---:|---:|---:|\n" + rows +
            "\nInformed edges are the informed members of a node's maneuver set (curated and learned samplers), "
            "random edges uniform random maneuvers (the random sampler's sets, a set's random members, and the random "
            "tail once a set is used up). Accepted: added to the tree; collision: a propagation step was invalid or "
            "the end state left the state space's bounds; pruned: a dominating region swallowed the new one; branch "
            "and bound: it could not beat the best solution any more. Collision fraction: the fraction of the tried "
            "edges (all four) that collided; N/A when none was tried.\n")


def _cpu_model(cpu_info):
    """The "Model name:" of lscpu's output, which OMPL's Benchmark logs as "cpuinfo"; "" without one."""
    for line in cpu_info.split("\n"):
        if line.startswith("Model name:"):
            return line[len("Model name:"):].lstrip(" \t")
    return ""


def describe_experiment(rows, planners):
    """The setup line: runs per planner, shards, budgets, seeds, the vehicle's integration, machine and date."""
    counts = [len(runs) for runs in planners.values()]
    runs = str(max(counts)) if min(counts) == max(counts) else f"{min(counts)}–{max(counts)}"
    out = f"Runs per planner: {runs}."
    # The rows' run count would be one shard's when the database was made from ompl_dirt_benchmark --shard's logs.
    shards = len({row["shard"] for row in rows if row.get("shard", "") != ""})
    if shards:
        out += f" Merged from the logs of {shards} shard{'' if shards == 1 else 's'} (ompl_dirt_benchmark --shard)."
    dirt = [p for p in planners if p.startswith("DIRT")]
    timed = [p for p in planners if not p.startswith("DIRT")]
    iterations, budget = _value(rows, "iterationbudget"), _value(rows, "walltimebudget")
    factor, mean = _value(rows, "timefactor"), _value(rows, "meandirttime")
    if dirt and iterations:
        out += f" {_join(dirt)}: {iterations} iterations per run."
    if timed and budget:
        out += f" {_join(timed)}: {significant(float(budget))} s of wall time per run"
        # With --budget the log holds a factor and a mean DIRT time too, but the budget is not their product.
        if factor and mean and math.isfinite(float(mean)) and \
                abs(float(budget) - float(factor) * float(mean)) <= 1e-5 * float(budget):
            out += f" ({factor} × the mean DIRT planning time)"
        elif factor:
            out += " (fixed)"
        out += "."
    if _value(rows, "baseseed"):
        out += f" Seeds {_value(rows, 'baseseed')}×1000+k for run k."
    if _value(rows, "integrator"):
        out += (f" Integrator {_value(rows, 'integrator')}, maneuvers of {_value(rows, 'minsteps')}–"
                f"{_value(rows, 'maxsteps')} steps of {_value(rows, 'propagationstep')} s.")
    hosts = list(dict.fromkeys(row["hostname"] for row in rows if "hostname" in row))
    cpu = _cpu_model(_value(rows, "cpuinfo"))
    if len(hosts) > 1:
        out += f" Hosts {_join(hosts)}"
    else:
        out += f" Host {_value(rows, 'hostname')}" + (f" ({cpu})" if cpu else "")
    ompl = _value(rows, "omplversion")
    out += ", " + (f"OMPL {ompl}" if ompl else _value(rows, "version"))
    if _value(rows, "buildtype"):
        out += f", {_value(rows, 'buildtype')} build"
    return text(out + f", {_value(rows, 'date')}.")


def suite_table(experiments):
    """With more than one experiment (a suite of worlds): each planner's runs of all experiments pooled."""
    pooled, count = {}, {}
    for _, _, planners in experiments:
        for planner, runs in planners.items():
            pooled.setdefault(planner, []).extend(runs)
            count[planner] = count.get(planner, 0) + 1
    md = (f"\n## All {len(experiments)} experiments\n\n| Planner | experiments | NumSolns | FirstSolnIters | "
          "FirstSolnCost | FinalSolnCost | median time to first solution (s) | median iterations to first solution | "
          "informed collision fraction | random collision fraction |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n")
    for planner, runs in pooled.items():
        s = frame.planner_summary(runs)
        md += (f"| {text(planner)} | {count[planner]} | {s['solved']}/{s['runs']} | "
               f"{fixed(s['mean_first_solution_iterations'], 0)} | {fixed(s['mean_first_solution_cost'], 2)} | "
               f"{fixed(s['mean_final_cost'], 2)} | {significant(s['median_first_solution_time'])} | "
               f"{fixed(s['median_first_solution_iterations'], 0)} | "
               f"{fixed(_collision_fraction(s['edges']['informed']), 3)} | "
               f"{fixed(_collision_fraction(s['edges']['random']), 3)} |\n")
    return md + ("\nEvery planner's runs of all experiments together: NumSolns of all runs; FirstSolnIters, "
                 "FirstSolnCost and FinalSolnCost means over the solved runs (of different worlds, so they weigh the "
                 "worlds each planner solved); the medians over all runs, an unsolved run counting as ∞; the "
                 "collision fractions of the informed and the random candidate edges, as in the maneuver outcomes "
                 "below (N/A when none was tried).\n")


def markdown(experiments):
    """The report: a title, the suite table (more than one experiment), then per experiment (world) the paper's
    table with the medians, the best cost over time, DIRT's maneuver outcomes and a line on the setup."""
    md = "# DIRT benchmark report\n" + (suite_table(experiments) if len(experiments) > 1 else "")
    for name, rows, planners in experiments:
        summaries = [frame.planner_summary(runs) for runs in planners.values()]
        md += f"\n## {text(name)}\n\n" + main_table(list(planners), summaries) + cost_over_time_table(planners)
        md += maneuver_outcomes_table(list(planners), summaries) + "\n" + describe_experiment(rows, planners) + "\n"
    return md


def main(argv=None):
    try:
        line = parse_command_line(sys.argv[1:] if argv is None else argv)
        if line["help"]:
            print(HELP, end="")
            return 0
        report = markdown(read_report_database(line["database"]))
        sys.stdout.buffer.write(report.encode())
        sys.stdout.flush()
        if line["markdown"]:
            try:
                with open(line["markdown"], "w", encoding="utf-8") as out:
                    out.write(report)
            except OSError:
                print(f"{PROGRAM}: error: cannot write '{line['markdown']}'", file=sys.stderr)
                return EXIT_FAILURE
    except UsageError as error:
        sys.stdout.flush()
        print(f"{PROGRAM}: error: {' '.join(str(error).splitlines())}", file=sys.stderr)
        return EXIT_USAGE
    return 0


if __name__ == "__main__":
    sys.exit(main())

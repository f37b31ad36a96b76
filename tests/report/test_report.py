"""ompl_dirt_report (scripts/benchmark_report.py), run as a user runs it: the build tree's command.

The Markdown of the shipped databases (tests/cli/data) is compared byte for byte with data/*.md, the output of the
C++ report this one replaced; bad input ends with exit status 2 (1 for an output that cannot be written), nothing
on stdout and one line on stderr.
"""
import os
import re
import shutil
import sqlite3
import subprocess

import pytest

SOURCE = os.environ.get("OMPL_DIRT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("OMPL_DIRT_BUILD_DIR", os.path.join(SOURCE, "build"))
REPORT = os.path.join(BUILD, "benchmarks", "ompl_dirt_report")
DATABASES = os.path.join(SOURCE, "tests", "cli", "data")
EXPECTED = os.path.join(os.path.dirname(__file__), "data")


def report(*args, cwd=None):
    assert os.access(REPORT, os.X_OK), f"{REPORT} is not configured"
    return subprocess.run([REPORT, *args], capture_output=True, cwd=cwd)


def without_runs_of_rrt(db):
    """RRT's runs without first and best solutions, and no run with "propagations"."""
    with sqlite3.connect(db) as c:
        c.execute("UPDATE runs SET propagations = NULL")
        c.execute("UPDATE runs SET first_solution_time = NULL, first_solution_cost = NULL, best_solution_time = NULL,"
                  " best_solution_cost = NULL WHERE plannerid = (SELECT id FROM plannerConfigs WHERE name = "
                  "'control_RRT')")


@pytest.mark.parametrize("database, expected, change", [
    ("report_near_equal_costs.db", "report_near_equal_costs.md", None),  # no column runs.propagations
    ("report_propagations.db", "report_propagations.md", None),
    ("report_propagations.db", "report_propagations_stripped.md", without_runs_of_rrt),
])
def test_markdown_of_shipped_databases(tmp_path, database, expected, change):
    db = tmp_path / database
    shutil.copy(os.path.join(DATABASES, database), db)
    if change:
        change(db)
    done = report(str(db), "--markdown", str(tmp_path / "out.md"), cwd=tmp_path)
    assert done.returncode == 0 and done.stderr == b"", done.stderr
    with open(os.path.join(EXPECTED, expected), "rb") as f:
        markdown = f.read()
    assert done.stdout == markdown
    assert (tmp_path / "out.md").read_bytes() == markdown


def test_help():
    done = report("--help")
    assert done.returncode == 0 and done.stdout.startswith(b"Usage: ompl_dirt_report DB [--markdown OUT.md]\n")


def drop_column(db, column):
    """A copy of the shipped database without `column` (table.column); OMPL's views go first, as they read it."""
    shutil.copy(os.path.join(DATABASES, "report_propagations.db"), db)
    table, name = column.split(".")
    with sqlite3.connect(db) as c:
        for (view,) in c.execute("SELECT name FROM sqlite_master WHERE type = 'view'").fetchall():
            c.execute(f"DROP VIEW {view}")
        c.execute(f"ALTER TABLE {table} DROP COLUMN {name}")


def make_input(kind, work):
    if kind == "empty":
        (work / "input.db").write_bytes(b"")
    elif kind == "text":
        (work / "input.db").write_text("Experiment Greedy\nnot a database, not a data file\n")
    elif kind == "directory":
        (work / "input.db").mkdir()
    elif kind == "no runs":
        shutil.copy(os.path.join(DATABASES, "report_propagations.db"), work / "input.db")
        with sqlite3.connect(work / "input.db") as c:
            c.execute("DELETE FROM runs")
    elif kind:
        drop_column(work / "input.db", kind)


USAGE_ERRORS = [
    ([], None, r"no database given \(usage: ompl_dirt_report DB \[--markdown OUT\.md\]\)"),
    (["missing.db"], None, r"no database 'missing\.db'"),
    (["input.db"], "empty", r"'input\.db' is not an ompl_benchmark_statistics database \(no table 'experiments'\)"),
    (["input.db"], "text", r"'input\.db' is not an ompl_benchmark_statistics database \(file is not a database\)"),
    (["input.db"], "directory", r"'input\.db' is a directory, not a database"),
    (["input.db"], "no runs", r"'input\.db' holds no benchmark runs"),
    (["a.db", "b.db"], None, r"more than one database: 'a\.db' and 'b\.db'"),
    (["--markdown", "out.md"], None, r"no database given .*"),
    (["input.db", "--markdown"], "empty", r"the required argument for option '--markdown' is missing \(see --help\)"),
    (["input.db", "--markdown="], "empty", r"--markdown: empty path"),
    (["input.db", "--markdown", "no_such_dir/out.md"], "empty", r"--markdown: directory 'no_such_dir' does not exist"),
    (["input.db", "--plots", "plots"], "empty", r"unrecognised option '--plots' \(see --help\)"),
] + [
    # Columns are read by name: a column OMPL always writes is required (a run property a log lacks, e.g.
    # runs.propagations, is not: report_near_equal_costs.db).
    (["input.db"], column, rf"'input\.db' is not an ompl_benchmark_statistics database \(no column {column}\)")
    for column in ("runs.time", "runs.solved", "experiments.name", "plannerConfigs.name")
]


@pytest.mark.parametrize("args, kind, error", USAGE_ERRORS)
def test_usage_errors(tmp_path, args, kind, error):
    make_input(kind, tmp_path)
    done = report(*args, cwd=tmp_path)
    assert done.returncode == 2, done
    assert done.stdout == b""
    assert re.fullmatch(rf"ompl_dirt_report: error: {error}\n", done.stderr.decode()), done.stderr
    assert not (tmp_path / "out.md").exists()


def test_unwritable_markdown_is_a_failure(tmp_path):
    (tmp_path / "out.md").mkdir()
    done = report(os.path.join(DATABASES, "report_propagations.db"), "--markdown", "out.md", cwd=tmp_path)
    assert done.returncode == 1
    assert done.stderr == b"ompl_dirt_report: error: cannot write 'out.md'\n"

"""demos/python/plan_and_plot.py and scripts/benchmark_frame.py, run as a user runs them."""
import math
import os
import sqlite3
import subprocess
import sys

import numpy as np
import pytest

SOURCE = os.environ.get("OMPL_DIRT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("OMPL_DIRT_BUILD_DIR", os.path.join(SOURCE, "build"))
sys.path.insert(0, os.path.join(SOURCE, "scripts"))

import benchmark_frame  # noqa: E402

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def run_script(*args):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, env=os.environ)


def test_plan_and_plot_draws_the_tree_and_path(tmp_path):
    out = tmp_path / "explore.png"
    done = run_script(os.path.join(SOURCE, "demos", "python", "plan_and_plot.py"), "--out", str(out),
                      "--iterations", "20000")
    assert done.returncode == 0, done.stderr
    assert "Explore: DIRT-Random EXACT_SOLUTION" in done.stdout
    assert out.read_bytes()[:8] == PNG_MAGIC
    python = run_script(os.path.join(SOURCE, "demos", "python", "plan_and_plot.py"), "--out",
                        str(tmp_path / "python.png"), "--world", "Greedy", "--sampler", "python")
    assert python.returncode == 0, python.stderr
    assert "DIRT-Python" in python.stdout
    missing = run_script(os.path.join(SOURCE, "demos", "python", "plan_and_plot.py"), "--world", "no/such.world")
    assert missing.returncode == 2 and "no/such.world" in missing.stderr


@pytest.fixture(scope="module")
def database(tmp_path_factory):
    tool = os.path.join(BUILD, "benchmarks", "ompl_dirt_benchmark")
    assert os.path.exists(tool), f"{tool} is not built"
    work = tmp_path_factory.mktemp("benchmark")
    subprocess.run([tool, "--planners", "dirt", "--sampler", "random,fc-all", "--runs", "3", "--iterations",
                    "3000", "--seed", "1", "--log", str(work / "b.log")], check=True, capture_output=True)
    logs = sorted(str(p) for p in work.glob("b.*.log"))
    db = work / "b.db"
    subprocess.run(["ompl_benchmark_statistics", "-d", str(db), *logs], check=True, capture_output=True)
    return db


def test_frame_has_every_run_and_column(database):
    frame = benchmark_frame.read_frame(str(database))
    with sqlite3.connect(database) as c:
        runs = c.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
        solved = c.execute("SELECT COUNT(*) FROM runs WHERE solved = 1").fetchone()[0]
        costs = [r[0] for r in c.execute("SELECT best_cost FROM runs ORDER BY id")]
    assert runs == 12  # Greedy and Explore x 2 planners x 3 runs
    assert len(frame["experiment"]) == runs
    assert set(frame["planner"]) == {"DIRT-Random", "DIRT-FC-All"}
    assert set(frame["experiment"]) == {"Greedy", "Explore"}
    assert int(np.sum(frame["solved"] == 1)) == solved
    assert np.allclose(frame["best_cost"], [math.nan if v is None else v for v in costs], equal_nan=True)


def test_summary_and_plot(database, tmp_path):
    frame = benchmark_frame.read_frame(str(database))
    rows = benchmark_frame.summarize(frame)
    assert len(rows) == 4 and all(r["runs"] == 3 for r in rows)
    greedy_random = next(r for r in rows if r["experiment"] == "Greedy" and r["planner"] == "DIRT-Random")
    mine = (frame["experiment"] == "Greedy") & (frame["planner"] == "DIRT-Random")
    times = np.where(frame["solved"][mine] == 1, frame["first_solution_time"][mine], math.inf)
    assert greedy_random["median_first_solution_time"] == np.median(times)
    progress = benchmark_frame.read_progress(str(database))
    assert set(progress) == {(r["experiment"], r["planner"]) for r in rows}
    out = tmp_path / "cost.png"
    done = run_script(os.path.join(SOURCE, "scripts", "benchmark_frame.py"), str(database), "--plot", str(out),
                      "--csv", str(tmp_path / "runs.csv"))
    assert done.returncode == 0, done.stderr
    assert "DIRT-FC-All" in done.stdout
    assert out.read_bytes()[:8] == PNG_MAGIC
    assert len((tmp_path / "runs.csv").read_text().splitlines()) == 13


def test_frame_errors(tmp_path):
    junk = tmp_path / "junk.db"
    sqlite3.connect(junk).execute("CREATE TABLE other (x)").connection.commit()
    done = run_script(os.path.join(SOURCE, "scripts", "benchmark_frame.py"), str(junk))
    assert done.returncode == 2 and "not a benchmark database" in done.stderr
    missing = run_script(os.path.join(SOURCE, "scripts", "benchmark_frame.py"), str(tmp_path / "none.db"))
    assert missing.returncode == 2 and "none.db" in missing.stderr

"""The Python module ompl_dirt: worlds, plan(), data and model files, Python maneuver samplers, errors."""
import math
import os
import subprocess
import threading

import numpy as np
import pytest

import ompl_dirt

SOURCE = os.environ.get("OMPL_DIRT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("OMPL_DIRT_BUILD_DIR", os.path.join(SOURCE, "build"))
A_MAX = 0.2  # the treaded vehicle's tread acceleration bound (m/s^2)


def tried(stats, kind):
    """The candidate edges of `kind` ("informed" or "random") that DIRT tried, from the plan's statistics."""
    return sum(stats[f"{kind}_edges_{outcome}"] for outcome in ("accepted", "collision", "pruned", "branch_and_bound"))


# ---- Worlds ------------------------------------------------------------------------------------------------------

def test_embedded_worlds_as_plain_values():
    greedy = ompl_dirt.load_world("Greedy")
    assert greedy.name == "Greedy"
    assert greedy.bounds == (-10.0, -10.0, 30.0, 30.0)
    assert greedy.start == (0.0, 0.0, 0.0, 0.0, 0.0)
    assert greedy.goal == (20.0, 20.0, 0.5)
    assert greedy.boxes == [(10.0, 10.0, 3.0, 3.0, 0.0)]
    assert sorted(ompl_dirt.world_names()) == ["Explore", "Greedy"]
    assert ompl_dirt.load_world("explore").name == "Explore"  # names are case-insensitive


def test_world_files_and_random_worlds(tmp_path):
    world = ompl_dirt.random_world(1, 0)
    assert world.boxes == ompl_dirt.random_world(1, 0).boxes
    assert world.boxes != ompl_dirt.random_world(1, 1).boxes
    path = tmp_path / "one_box.world"
    path.write_text("format ompl_dirt_world 1\nname OneBox\nbounds -10 -10 30 30\nstart 0 0 0 0 0\n"
                    "goal 20 20 0.5\nbox 10 10 2 2\n")
    loaded = ompl_dirt.load_world(str(path))
    assert loaded.name == "OneBox"
    assert loaded.boxes == [(10.0, 10.0, 2.0, 2.0, 0.0)]


def test_world_errors(tmp_path):
    with pytest.raises(FileNotFoundError, match="missing.world"):
        ompl_dirt.load_world(str(tmp_path / "missing.world"))
    with pytest.raises(ValueError, match="Nowhere"):
        ompl_dirt.load_world("Nowhere")
    bad = tmp_path / "bad.world"
    bad.write_text("format ompl_dirt_world 1\nbounds -10 -10 30\n")
    with pytest.raises(ValueError, match="bad.world"):
        ompl_dirt.load_world(str(bad))


# ---- plan() ------------------------------------------------------------------------------------------------------

def test_plan_greedy_returns_path_controls_tree_and_stats():
    r = ompl_dirt.plan(ompl_dirt.load_world("Greedy"), iterations=20000, seed=1)
    assert r.solved and r.exact and r.status == "EXACT_SOLUTION"
    assert r.planner == "DIRT-Random"
    assert math.isfinite(r.cost) and r.cost > 0
    n = r.path.shape[0]
    assert r.path.shape == (n, 5) and n >= 2
    assert r.controls.shape == (n - 1, 2)
    assert r.durations.shape == (n - 1,)
    assert r.durations.sum() == pytest.approx(r.cost)
    assert np.all(np.abs(r.controls) <= A_MAX + 1e-12)
    assert np.allclose(r.path[0], (0, 0, 0, 0, 0))
    assert math.hypot(r.path[-1, 0] - 20, r.path[-1, 1] - 20) <= 0.5 + 1e-9
    assert r.stats["iterations"] == 20000
    assert r.stats["best_solution_cost"] == pytest.approx(r.cost)
    assert tried(r.stats, "random") > 0
    states, parents = r.tree.states, r.tree.parents
    assert states.shape[1] == 5 and parents.shape == (states.shape[0],)
    assert parents.dtype == np.int64
    assert np.count_nonzero(parents == -1) == 1  # one root, the start
    assert parents[0] == -1 and np.allclose(states[0], (0, 0, 0, 0, 0))
    children = np.arange(1, states.shape[0])
    assert np.all(parents[1:] >= 0) and np.all(parents[1:] < states.shape[0]) and np.all(parents[1:] != children)


def test_plan_matches_ompl_dirt_plan(tmp_path):
    tool = os.path.join(BUILD, "demos", "ompl_dirt_plan")
    assert os.path.exists(tool), f"{tool} is not built"
    path_file = tmp_path / "path.txt"
    out = subprocess.run([tool, "--world", "Greedy", "--iterations", "20000", "--seed", "1", "--quiet",
                          "--path", str(path_file)], capture_output=True, text=True, check=True).stdout
    duration = float(next(line for line in out.splitlines() if line.startswith("duration:")).split()[1])
    r = ompl_dirt.plan(ompl_dirt.load_world("Greedy"), iterations=20000, seed=1)
    assert round(r.cost, 2) == duration
    tool_path = np.loadtxt(path_file, comments="#", ndmin=2)
    assert tool_path[:, :5] == pytest.approx(r.path, abs=1e-9)


def test_same_seed_same_plan_other_seed_other_plan():
    world = ompl_dirt.load_world("Explore")
    a = ompl_dirt.plan(world, iterations=5000, seed=3)
    b = ompl_dirt.plan(world, iterations=5000, seed=3)
    c = ompl_dirt.plan(world, iterations=5000, seed=4)
    assert a.cost == b.cost and np.array_equal(a.path, b.path)
    assert np.array_equal(a.tree.states, b.tree.states)
    assert not np.array_equal(a.tree.states, c.tree.states)


def test_dirt_on_two_threads_shares_the_budget_and_repeats():
    world = ompl_dirt.load_world("Greedy")
    a = ompl_dirt.plan(world, iterations=6000, seed=2, params={"threads": 2})
    b = ompl_dirt.plan(world, iterations=6000, seed=2, params={"threads": 2})
    assert a.exact and a.stats["iterations"] == 6000
    assert a.cost == b.cost and np.array_equal(a.path, b.path)
    assert np.array_equal(a.tree.states, b.tree.states)


def test_stats_are_the_benchmark_database_columns(tmp_path):
    """One schema: plan()'s stats keys are the columns ompl_benchmark_statistics makes of DIRT's runs, integers
    where the database has integers."""
    import sqlite3
    benchmark = os.path.join(BUILD, "benchmarks", "ompl_dirt_benchmark")
    if not os.path.exists(benchmark):
        pytest.skip("ompl_dirt_benchmark is not built")
    log = tmp_path / "schema"
    subprocess.run([benchmark, "--world", "Greedy", "--planners", "dirt", "--iterations", "3000", "--runs", "1",
                    "--seed", "3", "--log", str(log), "--quiet"], check=True, capture_output=True)
    database = tmp_path / "schema.db"
    subprocess.run(["ompl_benchmark_statistics", "-d", str(database), str(log) + ".greedy.dirt.log"], check=True,
                   capture_output=True)
    connection = sqlite3.connect(database)
    cursor = connection.execute("SELECT * FROM runs")
    columns = [d[0] for d in cursor.description]
    run = dict(zip(columns, cursor.fetchone()))
    r = ompl_dirt.plan(ompl_dirt.load_world("Greedy"), iterations=3000, seed=3)
    dirt_columns = {c for c in columns if c in r.stats}
    assert set(r.stats) == dirt_columns, set(r.stats) ^ dirt_columns
    assert len(r.stats) >= 25  # the solution statistics, the tree, the maneuvers, refinement, memory and edges
    for key, value in r.stats.items():
        assert isinstance(value, int) == isinstance(run[key], int), key


def test_plans_on_a_map_and_on_a_numpy_grid():
    depot = ompl_dirt.load_world(os.path.join(SOURCE, "maps", "depot.yaml"))
    assert depot.has_grid and not depot.has_start and not depot.has_goal
    assert depot.bounds == pytest.approx((0.0, 0.0, 604 * 0.05, 307 * 0.05))
    with pytest.raises(ValueError, match="no start"):
        ompl_dirt.plan(depot, iterations=10)
    r = ompl_dirt.plan(depot, start=(2, 2, 0), goal=(25, 9.5, 1.5708), tolerance=(0.5, 0.25), iterations=30000,
                       seed=1)
    assert r.exact and math.hypot(r.path[-1, 0] - 25, r.path[-1, 1] - 9.5) <= 0.5 + 1e-9
    # A 20 m x 10 m room of 0.1 m cells with a wall across it and a gap at its top; row 0 is the lowest.
    cells = np.zeros((100, 200), dtype=np.uint8)
    cells[:, 0] = cells[:, -1] = cells[0, :] = cells[-1, :] = 1
    cells[:70, 100:103] = 1
    room = ompl_dirt.grid_world(cells, 0.1, origin=(-1.0, -2.0), name="room")
    assert room.bounds == pytest.approx((-1.0, -2.0, 19.0, 8.0))
    r = ompl_dirt.plan(room, start=(3, 0, 0), goal=(15, 0), iterations=40000, seed=2)
    assert r.exact
    assert r.path[:, 1].max() > 5.0  # through the gap above the wall
    with pytest.raises(ValueError, match="start pose"):
        ompl_dirt.plan(room, start=(9.1, 0, 0), goal=(15, 0), iterations=10)
    with pytest.raises(ValueError, match="not 0 \\(free\\), 1"):
        ompl_dirt.grid_world(cells * 3, 0.1)
    with pytest.raises(ValueError, match="integer array"):
        ompl_dirt.grid_world(cells.astype(float), 0.1)
    with pytest.raises(ValueError, match="2-D"):
        ompl_dirt.grid_world(cells[0], 0.1)


def test_unknown_cells_of_a_map_are_obstacles_unless_asked(tmp_path):
    # A 10 m x 10 m map of 0.1 m cells: free, with an unknown (205) square around (2.5, 2.5) and a wall row on top.
    pixels = np.full((100, 100), 254, dtype=np.uint8)
    pixels[70:80, 20:30] = 205  # image rows from the top: y from 2 m to 3 m
    pixels[0, :] = 0
    (tmp_path / "room.pgm").write_bytes(b"P5\n100 100\n255\n" + pixels.tobytes())
    (tmp_path / "room.yaml").write_text("image: room.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                                        "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")
    path = str(tmp_path / "room.yaml")
    with pytest.raises(ValueError, match="blocked cell"):
        ompl_dirt.plan(ompl_dirt.load_world(path), start=(2.5, 2.5, 0), goal=(8, 8), iterations=10)
    r = ompl_dirt.plan(ompl_dirt.load_world(path, unknown_is_free=True), start=(2.5, 2.5, 0), goal=(8, 8),
                       iterations=20000, seed=1)
    assert r.exact


def test_pose_goal_vehicle_progress_and_trajectory(tmp_path):
    greedy = ompl_dirt.load_world("Greedy")
    calls = []

    def progress(seconds, best_cost):
        calls.append((seconds, best_cost))

    r = ompl_dirt.plan(greedy, iterations=20000, seed=1, start=(0, 0, 0.5), goal=(20, 20, math.pi / 2),
                       tolerance=(1.0, 0.3), vehicle=os.path.join(SOURCE, "vehicles", "paper.yaml"),
                       progress=progress, period=0.5)
    assert r.exact
    assert r.path[0, 2] == pytest.approx(0.5)
    x, y, theta = r.path[-1, :3]
    assert math.hypot(x - 20, y - 20) <= 1.0 + 1e-9
    assert abs(math.remainder(theta - math.pi / 2, 2 * math.pi)) <= 0.3 + 1e-9
    # The trajectory: every 0.5 s from 0 to the path's duration, ending at its last state.
    assert r.trajectory.shape[1] == 6
    assert np.allclose(np.diff(r.trajectory[:-1, 0]), 0.5)
    assert r.trajectory[-1, 0] == pytest.approx(r.cost)
    assert np.allclose(r.trajectory[-1, 1:], r.path[-1])
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]))
    # A progress callback that says stop ends planning early; one that raises raises from plan().
    stopped = ompl_dirt.plan(greedy, time=30, seed=1, progress=lambda seconds, cost: seconds < 0.2)
    assert stopped.stats["planning_time"] < 5

    def broken(seconds, cost):
        raise KeyError("progress broke")

    with pytest.raises(KeyError, match="progress broke"):
        ompl_dirt.plan(greedy, time=30, seed=1, progress=broken)
    with pytest.raises(ValueError, match="start"):
        ompl_dirt.plan(greedy, iterations=10, start=(1, 2))
    with pytest.raises(ValueError, match="heading tolerance needs a goal heading"):
        ompl_dirt.plan(greedy, iterations=10, tolerance=(0.5, 0.2))
    bad = tmp_path / "bad.yaml"
    bad.write_text("footprint: {length: 0.9, width: 0.6}\ntrack_width: -1\n")
    with pytest.raises(ValueError, match="track_width"):
        ompl_dirt.plan(greedy, iterations=10, vehicle=str(bad))


def test_planners_samplers_parameters_and_integrators():
    greedy = ompl_dirt.load_world("Greedy")
    assert set(ompl_dirt.planners) >= {"dirt", "rrt", "sst"}
    assert "fc-all" in ompl_dirt.samplers
    r = ompl_dirt.plan(greedy, sampler="fc-all", iterations=3000, seed=1, params={"blossom_number": 5},
                       integrator="euler")
    assert r.planner == "DIRT-FC-All" and r.exact
    # Both spellings of a parameter reach the planner.
    qualified = ompl_dirt.plan(greedy, iterations=2000, seed=1, params={"dirt.blossom_number": 2})
    bare = ompl_dirt.plan(greedy, iterations=2000, seed=1, params={"blossom_number": 2})
    default = ompl_dirt.plan(greedy, iterations=2000, seed=1)
    assert qualified.cost == bare.cost and np.array_equal(qualified.tree.states, bare.tree.states)
    assert not np.array_equal(bare.tree.states, default.tree.states)
    sst = ompl_dirt.plan(greedy, planner="sst", iterations=3000, seed=1)
    assert sst.planner == "SST" and sst.stats == {}
    assert sst.tree.states.shape[0] > 0
    unsolved = ompl_dirt.plan(ompl_dirt.load_world("Explore"), iterations=1, seed=1)
    assert not unsolved.exact


def test_plan_errors():
    greedy = ompl_dirt.load_world("Greedy")
    with pytest.raises(ValueError, match="iterations or time"):
        ompl_dirt.plan(greedy, iterations=10, time=1.0)
    with pytest.raises(ValueError, match="integrator"):
        ompl_dirt.plan(greedy, iterations=10, integrator="leapfrog")
    with pytest.raises(ValueError, match="planner"):
        ompl_dirt.plan(greedy, planner="prm", iterations=10)
    with pytest.raises(ValueError, match="sampler"):
        ompl_dirt.plan(greedy, sampler="clever", iterations=10)
    with pytest.raises(ValueError, match="no_such_parameter"):
        ompl_dirt.plan(greedy, iterations=10, params={"no_such_parameter": 1})
    with pytest.raises(ValueError, match="maneuver_sampler"):
        ompl_dirt.plan(greedy, iterations=10, params={"maneuver_sampler": "curated"})
    with pytest.raises(ValueError, match="blossom_number"):
        ompl_dirt.plan(greedy, iterations=10, params={"blossom_number": "many"})
    with pytest.raises(TypeError):
        ompl_dirt.plan(greedy, sampler=42, iterations=10)
    with pytest.raises(ValueError):
        ompl_dirt.plan(greedy, iterations=0)
    with pytest.raises(ValueError, match="time"):
        ompl_dirt.plan(greedy, time=1e12)
    with pytest.raises(ValueError, match="seed"):
        ompl_dirt.plan(greedy, iterations=10, seed=0)
    # What a planner would ignore is refused: another planner's parameter, a sampler for SST.
    with pytest.raises(ValueError, match="sst"):
        ompl_dirt.plan(greedy, iterations=10, params={"sst.pruning_radius": 1.0})
    with pytest.raises(ValueError, match="plain controls"):
        ompl_dirt.plan(greedy, planner="sst", sampler="curated", iterations=10)
    with pytest.raises(ValueError, match="plain controls"):
        ompl_dirt.plan(greedy, planner="sst", sampler=lambda s: [], iterations=10)


def test_gil_is_released_while_planning():
    greedy = ompl_dirt.load_world("Greedy")
    counter = [0]
    during = []

    def planning():
        before = counter[0]
        ompl_dirt.plan(greedy, iterations=100000, seed=1)
        during.append(counter[0] - before)

    thread = threading.Thread(target=planning)
    thread.start()
    while thread.is_alive():
        counter[0] += 1
    thread.join()
    # The main thread counted while plan() ran in the other one: with the GIL held through solve(), it could not
    # have run between the two reads of the counter.
    assert during[0] > 1000


def test_plans_from_threads_keep_their_seeds():
    world = ompl_dirt.load_world("Explore")
    alone = {seed: ompl_dirt.plan(world, iterations=3000, seed=seed).tree.states for seed in (5, 6)}
    together = {}

    def planning(seed):
        together[seed] = ompl_dirt.plan(world, iterations=3000, seed=seed).tree.states

    threads = [threading.Thread(target=planning, args=(seed,)) for seed in (5, 6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for seed in (5, 6):
        assert np.array_equal(alone[seed], together[seed])


# ---- Python maneuver samplers ------------------------------------------------------------------------------------

class RandomManeuvers:
    """Five uniform random maneuvers per call, from its own seeded generator."""

    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)
        self.calls = 0
        self.states = []

    def __call__(self, state):
        self.calls += 1
        if len(self.states) < 3:
            self.states.append(state.copy())
        return [((self.rng.uniform(-A_MAX, A_MAX), self.rng.uniform(-A_MAX, A_MAX)), int(self.rng.integers(1, 51)))
                for _ in range(5)]


def test_python_random_sampler_solves_greedy():
    sampler = RandomManeuvers(1)
    r = ompl_dirt.plan(ompl_dirt.load_world("Greedy"), sampler=sampler, iterations=20000, seed=1)
    assert r.exact and r.planner == "DIRT-Python"
    assert sampler.calls == r.stats["maneuver_sets"] > 0
    assert tried(r.stats, "informed") > 0
    assert sampler.states[0].shape == (5,) and sampler.states[0].dtype == np.float64
    assert np.allclose(sampler.states[0], (0, 0, 0, 0, 0))  # the root is expanded first


def test_python_sampler_serves_rrt():
    sampler = RandomManeuvers(2)
    r = ompl_dirt.plan(ompl_dirt.load_world("Greedy"), planner="rrt", sampler=sampler, iterations=20000, seed=1)
    assert r.planner == "RRT"
    assert sampler.calls == r.stats["python_calls"] > 0
    assert r.exact


def test_python_sampler_errors():
    greedy = ompl_dirt.load_world("Greedy")

    def raising(state):
        raise RuntimeError("sampler broke")

    with pytest.raises(RuntimeError, match="sampler broke"):
        ompl_dirt.plan(greedy, sampler=raising, iterations=100)
    with pytest.raises(ValueError, match="outside"):
        ompl_dirt.plan(greedy, sampler=lambda s: [((1.0, 0.0), 5)], iterations=100)
    with pytest.raises(ValueError, match="steps"):
        ompl_dirt.plan(greedy, sampler=lambda s: [((0.0, 0.0), 500)], iterations=100)
    with pytest.raises(ValueError, match="control values"):
        ompl_dirt.plan(greedy, sampler=lambda s: [((0.0,), 5)], iterations=100)
    with pytest.raises(ValueError, match="list of"):
        ompl_dirt.plan(greedy, sampler=lambda s: 7, iterations=100)
    with pytest.raises(ValueError, match="pair"):
        ompl_dirt.plan(greedy, sampler=lambda s: [(0.0, 0.0, 5)], iterations=100)
    with pytest.raises(ValueError, match="outside"):
        ompl_dirt.plan(greedy, sampler=lambda s: [((float("nan"), 0.0), 5)], iterations=100)
    with pytest.raises(ValueError, match="not an integer"):
        ompl_dirt.plan(greedy, sampler=lambda s: [((0.0, 0.0), True)], iterations=100)
    with pytest.raises(ValueError, match="outside"):
        ompl_dirt.plan(greedy, sampler=lambda s: [((0.0, 0.0), 2 ** 70)], iterations=100)

    def recursive(state):
        ompl_dirt.plan(greedy, iterations=10)

    with pytest.raises(RuntimeError, match="called from a sampler"):
        ompl_dirt.plan(greedy, sampler=recursive, iterations=100)
    # Fewer maneuvers than slots, or none, are allowed: DIRT falls back on random ones.
    r = ompl_dirt.plan(greedy, sampler=lambda s: [], iterations=2000, seed=1)
    assert tried(r.stats, "informed") == 0 and tried(r.stats, "random") > 0


# ---- Data and model files ----------------------------------------------------------------------------------------

def test_read_dataset():
    path = os.path.join(SOURCE, "tests", "fuzz", "corpus", "dataset", "tiny.ods")
    d = ompl_dirt.read_dataset(path)
    h = d["header"]
    k, n = h["samples"], h["maps"]["size"]
    assert k > 0
    assert d["states"].shape == (k, h["state_features"])
    assert d["occupancy"].shape == (k, n, n) and d["heuristic"].shape == (k, n, n)
    assert d["maneuvers"].shape == (k, h["set_size"], 3)
    assert d["states"].dtype == np.float32
    assert np.all(np.abs(d["maneuvers"][:, :, :2]) <= 1) and np.all(d["maneuvers"][:, :, 2] >= 0)


def test_read_model():
    m = ompl_dirt.read_model(os.path.join(SOURCE, "models", "fc.model"))
    c = m["config"]
    assert c["architecture"] == "FC" and c["set_size"] == 5
    n = c["maps"]["size"]
    assert m["tensors"]["occupancy.weight"].shape == (c["map_encoder_width"], n * n)
    assert m["tensors"]["state.weight"].shape == (c["state_encoder_width"], c["state_features"])
    assert sum(t.size for name, t in m["tensors"].items() if not name.startswith(("input.", "output."))) \
        == c["parameters"]


def test_data_and_model_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        ompl_dirt.read_dataset(str(tmp_path / "missing.ods"))
    with pytest.raises(FileNotFoundError):
        ompl_dirt.read_model(str(tmp_path / "missing.model"))
    junk = tmp_path / "junk.ods"
    junk.write_bytes(b"not a data file at all")
    with pytest.raises(ValueError, match="junk.ods"):
        ompl_dirt.read_dataset(str(junk))
    with pytest.raises(ValueError, match="junk.ods"):
        ompl_dirt.read_model(str(junk))

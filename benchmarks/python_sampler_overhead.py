#!/usr/bin/env python3
"""What a maneuver sampler written in Python costs DIRT per call.

    PYTHONPATH=build/python python3 benchmarks/python_sampler_overhead.py [--quick] [--runs 5] [--iterations 20000]

Plans Greedy and Explore with DIRT, the same seeds and iteration budgets, with three samplers: the C++ random
sampler ('random'), a Python random sampler (numpy's generator, five maneuvers per call) and a Python sampler that
returns the same five fixed maneuvers every call (the cost of crossing into Python and converting the result,
without the sampler's own work). Prints, per world and sampler, the median planning time, maneuver sets (calls)
and time per iteration; the time of one call as the sampler measures it around the call (from before the GIL is
taken to the converted result: stats['python_seconds'] / stats['python_calls']); and the end-to-end overhead per
call against the C++ random sampler, (planning time - C++ planning time) / calls, which also holds the effect of
other maneuvers on the tree. Medians over the runs. The machine it ran on is printed first.
"""
import argparse
import os
import platform
import statistics
import sys

import numpy as np

import ompl_dirt

A_MAX = 0.2


def python_random(seed):
    rng = np.random.default_rng(seed)

    def sample(state):
        return [((rng.uniform(-A_MAX, A_MAX), rng.uniform(-A_MAX, A_MAX)), int(rng.integers(1, 51)))
                for _ in range(5)]

    return sample


FIXED = [((0.1, 0.1), 10), ((-0.1, 0.1), 10), ((0.1, -0.1), 10), ((0.2, 0.2), 30), ((0.0, 0.0), 5)]


def fixed(seed):
    return lambda state: FIXED


def machine():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{model}, {os.cpu_count()} cores; Python {platform.python_version()}, numpy {np.__version__}"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=5, help="runs per world and sampler (default 5)")
    parser.add_argument("--iterations", type=int, default=20000, help="DIRT iterations per run (default 20000)")
    parser.add_argument("--quick", action="store_true", help="2 runs of 2000 iterations (for CI)")
    args = parser.parse_args(argv)
    if args.quick:
        args.runs, args.iterations = 2, 2000
    if args.runs < 1 or args.iterations < 1:
        print("python_sampler_overhead.py: error: --runs and --iterations must be at least 1", file=sys.stderr)
        return 2
    print(f"machine: {machine()}")
    print(f"settings: DIRT, {args.runs} runs x {args.iterations} iterations, seeds 1..{args.runs}, RK4\n")
    samplers = [("C++ random", lambda seed: "random"), ("Python random", python_random), ("Python fixed", fixed)]
    print(f"{'world':<8} {'sampler':<14} {'solved':>6} {'median time (s)':>16} {'median calls':>13} "
          f"{'µs / iteration':>15} {'µs / call':>10} {'end-to-end µs / call':>21}")
    for world_name in ("Greedy", "Explore"):
        world = ompl_dirt.load_world(world_name)
        baseline = None
        for label, make in samplers:
            times, calls, per_call, solved = [], [], [], 0
            for seed in range(1, args.runs + 1):
                r = ompl_dirt.plan(world, sampler=make(seed), iterations=args.iterations, seed=seed)
                times.append(r.stats["planning_time"])
                calls.append(r.stats["maneuver_sets"])
                if "python_calls" in r.stats and r.stats["python_calls"] > 0:
                    per_call.append(r.stats["python_seconds"] / r.stats["python_calls"] * 1e6)
                solved += r.exact
            median_time, median_calls = statistics.median(times), statistics.median(calls)
            if baseline is None:
                baseline = median_time
                overhead = "—"
            else:
                overhead = f"{(median_time - baseline) / median_calls * 1e6:.1f}"
            call = f"{statistics.median(per_call):.1f}" if per_call else "—"
            print(f"{world_name:<8} {label:<14} {solved:>3}/{args.runs:<2} {median_time:>16.4f} {median_calls:>13.0f} "
                  f"{median_time / args.iterations * 1e6:>15.2f} {call:>10} {overhead:>21}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

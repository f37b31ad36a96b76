#!/usr/bin/env python3
"""Plans the Explore world with DIRT from Python and draws the tree and the path into a PNG.

    PYTHONPATH=build/python python3 demos/python/plan_and_plot.py [--out explore.png] [--world Explore]
        [--sampler random] [--iterations 20000] [--seed 1]

The sampler is any name of ompl_dirt.samplers, or "python" for a uniform random sampler written here in Python
(the way to try a sampler without C++).
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

import ompl_dirt  # noqa: E402

A_MAX = 0.2  # tread acceleration bound of the treaded vehicle (m/s^2)


def python_random_sampler(seed):
    """A maneuver sampler in Python: five uniform random (tread accelerations, steps) per state."""
    rng = np.random.default_rng(seed)

    def sample(state):
        return [((rng.uniform(-A_MAX, A_MAX), rng.uniform(-A_MAX, A_MAX)), int(rng.integers(1, 51)))
                for _ in range(5)]

    return sample


def draw(world, result, out):
    fig, ax = plt.subplots(figsize=(7, 7))
    x_min, y_min, x_max, y_max = world.bounds
    ax.set_xlim(x_min, x_max)
    ax.set_ylim(y_min, y_max)
    ax.set_aspect("equal")
    for cx, cy, sx, sy, yaw in world.boxes:
        corner = np.array([cx, cy]) - np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]]) @ \
            np.array([sx / 2, sy / 2])
        ax.add_patch(patches.Rectangle(corner, sx, sy, angle=np.degrees(yaw), color="0.35"))
    states, parents = result.tree.states, result.tree.parents
    children = np.nonzero(parents >= 0)[0]
    segments = np.stack([states[parents[children], :2], states[children, :2]], axis=1)
    ax.add_collection(LineCollection(segments, colors="tab:blue", linewidths=0.3, alpha=0.5))
    if result.path.shape[0] > 0:
        ax.plot(result.path[:, 0], result.path[:, 1], color="tab:red", linewidth=2, label="path")
    gx, gy, radius = world.goal
    ax.add_patch(patches.Circle((gx, gy), radius, color="tab:green"))
    ax.plot(world.start[0], world.start[1], "ko")
    ax.set_title(f"{world.name}: {result.planner}, {result.status}, cost {result.cost:.1f} s, "
                 f"{states.shape[0]} nodes", fontsize=9)
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default="explore.png", help="the PNG to write (default explore.png)")
    parser.add_argument("--world", default="Explore", help="a world file or embedded name (default Explore)")
    parser.add_argument("--sampler", default="random", help="a sampler name, or 'python' (default random)")
    parser.add_argument("--iterations", type=int, default=20000, help="DIRT iterations (default 20000)")
    parser.add_argument("--seed", type=int, default=1, help="the seed (default 1)")
    args = parser.parse_args(argv)
    try:
        world = ompl_dirt.load_world(args.world)
        sampler = python_random_sampler(args.seed) if args.sampler == "python" else args.sampler
        result = ompl_dirt.plan(world, sampler=sampler, iterations=args.iterations, seed=args.seed)
    except (OSError, ValueError) as error:
        print(f"plan_and_plot.py: error: {error}", file=sys.stderr)
        return 2
    draw(world, result, args.out)
    print(f"{world.name}: {result.planner} {result.status}, cost {result.cost:.2f} s, path {result.path.shape[0]} "
          f"states, tree {result.tree.states.shape[0]} nodes -> {args.out}")
    return 0 if result.exact else 1


if __name__ == "__main__":
    sys.exit(main())

"""A parameter sweep in one process: the diffusion experiment for several swarm sizes and seeds,
each run a reset of one loaded simulation (no file read, no library loaded again).

    scripts/python experiments/python/sweep.py [--sizes 10 20 40] [--seeds 3] [--ticks 200]

For each size it loads experiments/diffusion.xml once with that many distributed foot-bots,
then for each seed resets, runs and measures how far the robots spread (the mean distance to
the nearest other robot, m). Prints a table (a pandas DataFrame when pandas is installed). The
same sweep as separate processes, resumable, is sw.batch (the command line's batch runner).
"""
import argparse
import os

import numpy as np

import swarmanoid as sw

HERE = os.path.dirname(os.path.abspath(__file__))


def nearest_neighbour(poses):
    robots = poses[poses["type"] == "foot-bot"]
    xy = np.stack([robots["x"], robots["y"]], axis=1)
    d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(d, np.inf)
    return float(d.min(axis=1).mean())


def sweep(sizes, seeds, ticks, out=None):
    rows = []
    for n in sizes:
        sim = sw.Simulation(os.path.join(HERE, "..", "diffusion.xml"), ticks=ticks, out=out,
                            set={"arena/distribute/entity/@quantity": n, "visualization/text/@period": ticks})
        for seed in range(1, seeds + 1):
            sim.reset(seed=seed)
            before = nearest_neighbour(sim.poses())
            sim.step(ticks)
            rows.append({"robots": n + 1, "seed": seed, "nearest_before_m": before,
                         "nearest_after_m": nearest_neighbour(sim.poses())})
        sim.close()
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10, 20, 40])
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--ticks", type=int, default=200)
    args = parser.parse_args(argv)
    rows = sweep(args.sizes, args.seeds, args.ticks, out=os.environ.get("SWARMANOID_EXAMPLE_OUT"))
    try:
        import pandas
        print(pandas.DataFrame(rows).groupby("robots").mean(numeric_only=True))
    except ImportError:
        print("robots  seed  nearest before (m)  nearest after (m)")
        for r in rows:
            print(f"{r['robots']:6d}  {r['seed']:4d}  {r['nearest_before_m']:18.3f}  {r['nearest_after_m']:17.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

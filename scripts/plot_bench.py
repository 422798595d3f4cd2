#!/usr/bin/python3
"""Plots scripts/bench's CSV: cost per robot-step (microseconds, wall time) against N.

    /usr/bin/python3 scripts/plot_bench.py output/bench/bench.csv --out output/bench/bench.png

One line per (variant, threads); N on a log axis. A flat line is linear scaling (the total
cost grows with N at a constant cost per robot-step). Needs Debian's python3-matplotlib.
"""
import argparse
import csv
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_python import ensure_matplotlib  # noqa: E402

LABELS = {
    "base": "monolithic diffusion",
    "bt": "behavior controller",
    "full": "every foot-bot sensor",
}


def main():
    ensure_matplotlib()
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", help="bench.csv written by scripts/bench")
    parser.add_argument("--out", default="bench.png", help="PNG to write (default: bench.png)")
    parser.add_argument("--title", default="diffusion benchmark: cost per robot-step")
    args = parser.parse_args()

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_bench.py: matplotlib is missing (apt install python3-matplotlib; run with /usr/bin/python3)")

    series = defaultdict(list)
    try:
        with open(args.csv, newline="") as f:
            for row in csv.DictReader(f):
                try:
                    key = (row["variant"], int(row["threads"]))
                    series[key].append((int(row["n"]), float(row["us_per_robot_step"])))
                except (KeyError, ValueError) as e:
                    sys.exit(f"plot_bench.py: {args.csv}: bad row {row}: {e}")
    except OSError as e:
        sys.exit(f"plot_bench.py: {e}")
    if not series:
        sys.exit(f"plot_bench.py: {args.csv} has no rows")

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    for (variant, threads), points in sorted(series.items()):
        points.sort()
        ax.plot([p[0] for p in points], [p[1] for p in points], marker="o",
                linestyle="-" if threads == 1 else "--",
                label=f"{LABELS.get(variant, variant)}, {threads} thread{'s' if threads > 1 else ''}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("foot-bots (N)")
    ax.set_ylabel("µs per robot-step (wall time)")
    ax.set_title(args.title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"plot_bench.py: {args.out}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Swarm-level view of a batch: the population of each FSM state over time, averaged over runs.

    scripts/plot_states.py OUT/ --file assembly_states.csv \
        --states explore approach gripped --out assembly_states.png
    scripts/plot_states.py OUT/ --file phatbot_push_states.csv \
        --states phototaxis avoid induced --out push_states.png

OUT is a `swarmanoid batch` output folder: every OUT/runs/run_NNNNN/FILE is one run's
populations, as phatbot_loop_functions writes them (a header `tick,<state>,...`, then one row per
tick with how many robots are in each state). Several folders, or CSV files directly, may be
given. `induced` is the sum of avoid_induced_left and avoid_induced_right. A run that ended
early (its loop functions stopped it: assembled, or at the goal) keeps its last row until the
longest run ends, so the mean is always over every run (the robots stay in their last states:
the absorbing end of the swarm-level machine); --no-pad averages only the runs still going.

Prints, for every state, its mean population at a few ticks; plots the mean and the 10-90 %
band of each state. Uses Debian's python3-matplotlib with the Agg backend: run it with
/usr/bin/python3.
"""
import argparse
import csv
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_python import ensure_matplotlib  # noqa: E402


def read_run(path, states):
    """{state: [population at tick 0, 1, ...]} for one run."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    series = {}
    for s in states:
        if s == "induced":
            keys = ["avoid_induced_left", "avoid_induced_right"]
        else:
            keys = [s]
        for k in keys:
            if k not in rows[0]:
                sys.exit(f"plot_states: {path} has no column '{k}' (columns: {', '.join(rows[0].keys())})")
        series[s] = [sum(float(r[k]) for k in keys) for r in rows]
    return series


def find_files(inputs, name):
    files = []
    for item in inputs:
        if os.path.isdir(item):
            found = sorted(glob.glob(os.path.join(item, "runs", "run_*", name)))
            if not found:
                found = sorted(glob.glob(os.path.join(item, "**", name), recursive=True))
            if not found:
                sys.exit(f"plot_states: no {name} under {item}")
            files += found
        else:
            files.append(item)
    return files


def percentile(sorted_values, p):
    if not sorted_values:
        return float("nan")
    k = (len(sorted_values) - 1) * p
    lo, hi = int(k), min(int(k) + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (sorted_values[hi] - sorted_values[lo]) * (k - lo)


def main():
    ensure_matplotlib()
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("inputs", nargs="+", help="batch output folders or CSV files")
    parser.add_argument("--file", default="", help="the populations file's name inside each run folder")
    parser.add_argument("--states", nargs="+", required=True)
    parser.add_argument("--ticks-per-second", type=float, default=10.0)
    parser.add_argument("--no-pad", action="store_true")
    parser.add_argument("--title", default="")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    if any(os.path.isdir(i) for i in args.inputs) and not args.file:
        sys.exit("plot_states: give --file with batch folders")

    runs = [r for r in (read_run(p, args.states) for p in find_files(args.inputs, args.file)) if r]
    if not runs:
        sys.exit("plot_states: no data")
    length = max(len(r[args.states[0]]) for r in runs)
    mean, low, high = {}, {}, {}
    for s in args.states:
        mean[s], low[s], high[s] = [], [], []
        for t in range(length):
            values = []
            for r in runs:
                col = r[s]
                if t < len(col):
                    values.append(col[t])
                elif not args.no_pad:
                    values.append(col[-1])
            values.sort()
            mean[s].append(sum(values) / len(values) if values else float("nan"))
            low[s].append(percentile(values, 0.1))
            high[s].append(percentile(values, 0.9))

    print(f"{len(runs)} runs, {length} ticks")
    marks = sorted({0, length // 8, length // 4, length // 2, length - 1})
    print("| tick | " + " | ".join(args.states) + " |")
    print("|---:|" + "---:|" * len(args.states))
    for t in marks:
        print(f"| {t} | " + " | ".join(f"{mean[s][t]:.2f}" for s in args.states) + " |")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    seconds = [t / args.ticks_per_second for t in range(length)]
    fig, ax = plt.subplots(figsize=(7, 4))
    for s in args.states:
        line, = ax.plot(seconds, mean[s], label=s)
        ax.fill_between(seconds, low[s], high[s], color=line.get_color(), alpha=0.15, linewidth=0)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"robots (mean of {len(runs)} runs; band 10-90 %)")
    if args.title:
        ax.set_title(args.title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"plot in {args.out}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Box-and-whisker plot of batch summaries, with a table and a Mann-Whitney U test.

    scripts/plot_box.py OUT1/summary.csv OUT2/summary.csv [...] --labels push pull \
        [--metric ticks] [--timeout-metric timed_out] --out box.png
    scripts/plot_box.py RACE/summary.csv RACE/summary.csv --labels push pull \
        --metrics push_ticks pull_ticks --timeout-metrics push_timed_out pull_timed_out \
        [--include-timeouts] --out box.png

For each summary: median, quartiles, whiskers (1.5 IQR), outliers and time-outs (runs whose
status is not ok, or whose --timeout-metric is non-zero). --metrics and --timeout-metrics give
one column per summary instead (the same summary may be given twice: a race's two strategies).
Time-outs are left out of the box, unless --include-timeouts keeps them at their value (the
run's last tick: a lower bound), where they count as data and usually as outliers; the rank test
is then still exact in order, since a time-out is longer than every run that finished. With
exactly two summaries, the two-sided Mann-Whitney U test (normal approximation with tie
correction) says whether the difference of the metric is significant at 5 %. Prints a Markdown
table. Uses Debian's python3-matplotlib: run it with /usr/bin/python3.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_python import ensure_matplotlib  # noqa: E402


def quartiles(values):
    v = sorted(values)
    def q(p):
        if not v:
            return float("nan")
        k = (len(v) - 1) * p
        lo, hi = math.floor(k), math.ceil(k)
        return v[lo] + (v[hi] - v[lo]) * (k - lo)
    return q(0.25), q(0.5), q(0.75)


def mann_whitney_u(a, b):
    """Two-sided Mann-Whitney U: (U of a, z, p) with the normal approximation and ties."""
    n1, n2 = len(a), len(b)
    if n1 == 0 or n2 == 0:
        return float("nan"), float("nan"), float("nan")
    pooled = sorted([(x, 0) for x in a] + [(x, 1) for x in b])
    ranks = [0.0] * len(pooled)
    ties = 0.0
    i = 0
    while i < len(pooled):
        j = i
        while j + 1 < len(pooled) and pooled[j + 1][0] == pooled[i][0]:
            j += 1
        rank = (i + j) / 2.0 + 1.0
        for k in range(i, j + 1):
            ranks[k] = rank
        t = j - i + 1
        ties += t ** 3 - t
        i = j + 1
    r1 = sum(r for r, (_, g) in zip(ranks, pooled) if g == 0)
    u1 = r1 - n1 * (n1 + 1) / 2.0
    n = n1 + n2
    mean = n1 * n2 / 2.0
    var = n1 * n2 / 12.0 * ((n + 1) - ties / (n * (n - 1))) if n > 1 else 0.0
    if var <= 0:
        return u1, 0.0, 1.0
    z = (u1 - mean - math.copysign(0.5, u1 - mean)) / math.sqrt(var)  # continuity correction
    p = math.erfc(abs(z) / math.sqrt(2.0))
    return u1, z, p


def load(path, metric, timeout_metric, include_timeouts=False):
    values, timeouts, runs = [], 0, 0
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            runs += 1
            failed = row.get("status") != "ok" or row.get(metric) in (None, "")
            timed_out = failed or (timeout_metric and float(row.get(timeout_metric) or 0) != 0)
            if timed_out:
                timeouts += 1
                if failed or not include_timeouts:
                    continue
            values.append(float(row[metric]))
    return values, timeouts, runs


def main():
    ensure_matplotlib()
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("summaries", nargs="+")
    parser.add_argument("--labels", nargs="+")
    parser.add_argument("--metric", default="ticks")
    parser.add_argument("--timeout-metric", default="")
    parser.add_argument("--metrics", nargs="+", help="one metric per summary (instead of --metric)")
    parser.add_argument("--timeout-metrics", nargs="+", help="one time-out metric per summary")
    parser.add_argument("--include-timeouts", action="store_true",
                        help="keep time-outs in the data at their value (a lower bound)")
    parser.add_argument("--ylabel", default="")
    parser.add_argument("--title", default="")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    labels = args.labels or args.summaries
    if len(labels) != len(args.summaries):
        sys.exit("plot_box: give one label per summary")

    metrics = args.metrics or [args.metric] * len(args.summaries)
    timeout_metrics = args.timeout_metrics or [args.timeout_metric] * len(args.summaries)
    if len(metrics) != len(args.summaries) or len(timeout_metrics) != len(args.summaries):
        sys.exit("plot_box: give one --metrics and one --timeout-metrics entry per summary")
    data = [load(p, m, t, args.include_timeouts) for p, m, t in zip(args.summaries, metrics, timeout_metrics)]
    print(f"| | runs | median | Q1 | Q3 | outliers | time-outs |")
    print(f"|---|---|---|---|---|---|---|")
    for label, (values, timeouts, runs) in zip(labels, data):
        q1, med, q3 = quartiles(values)
        iqr = q3 - q1
        outliers = [v for v in values if v < q1 - 1.5 * iqr or v > q3 + 1.5 * iqr]
        print(f"| {label} | {runs} | {med:g} | {q1:g} | {q3:g} | {len(outliers)} | {timeouts} |")
    if len(data) == 2:
        u, z, p = mann_whitney_u(data[0][0], data[1][0])
        verdict = "significant" if p < 0.05 else "not significant"
        print(f"\nMann-Whitney U = {u:g}, z = {z:.3f}, two-sided p = {p:.3g}: the difference is {verdict} at 5 %.")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(4 + len(data), 4.5))
    kept = "included" if args.include_timeouts else "left out"
    ax.boxplot([d[0] for d in data],
               labels=[f"{l}\n({d[1]} time-outs, {kept})" if d[1] else l for l, d in zip(labels, data)],
               whis=1.5, showfliers=True)
    ax.set_ylabel(args.ylabel or metrics[0])
    if args.title:
        ax.set_title(args.title)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"\nplot in {args.out}")


if __name__ == "__main__":
    main()

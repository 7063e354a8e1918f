#!/usr/bin/env python3
"""Compare the SPHERIC Test 10 Sensor-1 impacts of two groups of runs, each a few replicates.

At the coarse spacing a single run's impact peak moves by tens of per cent with round-off
(docs/validation.md), so one run against one run cannot say whether two settings differ. Each
group's impacts are the median over its replicates; the spread (smallest and largest replicate
against that median) says how far a single run can be trusted. The runs must have been through
`scripts/validate.py RUN` (which writes RUN/validation.json).

  scripts/compare_impacts.py RUN_A1 RUN_A2 ... --against RUN_B1 RUN_B2 ... [--names A B]
"""
import argparse
import json
import os
import statistics

FIGURES = (("peak_Pa", "peak", "Pa"), ("impulse_Pa_s", "impulse", "Pa s"), ("max_5ms_mean_Pa", "5 ms max", "Pa"))


def read_impacts(run):
    """The impacts of RUN/validation.json, keyed by the measured impact time."""
    with open(os.path.join(run, "validation.json")) as f:
        sensor = json.load(f)["metrics"]["Sensor1"]
    return {round(i["reference_time_s"], 3): i for i in sensor["reference"]["impacts"]}


def group_figures(impacts_per_run, key):
    """Per impact time: (median, smallest, largest) of figure `key` over the runs that reach it."""
    times = sorted(set().union(*impacts_per_run))
    out = {}
    for t in times:
        values = [run[t][key] for run in impacts_per_run if t in run]
        out[t] = (statistics.median(values), min(values), max(values))
    return out


def spread_percent(figure):
    median, low, high = figure
    return 100 * (low / median - 1), 100 * (high / median - 1)


def comparison_rows(group_a, group_b):
    """Rows (impact, figure, median A, spread A, median B, spread B, A / B - 1 in %)."""
    rows = []
    for key, name, unit in FIGURES:
        a, b = group_figures(group_a, key), group_figures(group_b, key)
        for n, t in enumerate(sorted(set(a) & set(b)), 1):
            rows.append((n, t, name, unit, a[t], b[t], 100 * (a[t][0] / b[t][0] - 1)))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="the first group's run folders")
    parser.add_argument("--against", nargs="+", required=True, help="the second group's run folders")
    parser.add_argument("--names", nargs=2, default=("A", "B"), help="the two groups' names")
    args = parser.parse_args()
    group_a = [read_impacts(r) for r in args.runs]
    group_b = [read_impacts(r) for r in args.against]
    a, b = args.names
    print(f"{a}: {len(group_a)} runs; {b}: {len(group_b)} runs; median (spread of the replicates)")
    print(f"| impact | figure | {a} | {b} | {a} / {b} |")
    print("|---|---|---|---|---|")
    for n, t, name, unit, fa, fb, ratio in comparison_rows(group_a, group_b):
        sa, sb = spread_percent(fa), spread_percent(fb)
        print(f"| {n} ({t:.3f} s) | {name} ({unit}) | {fa[0]:.1f} ({sa[0]:+.0f}, {sa[1]:+.0f} %) | "
              f"{fb[0]:.1f} ({sb[0]:+.0f}, {sb[1]:+.0f} %) | {ratio:+.1f} % |")


if __name__ == "__main__":
    main()

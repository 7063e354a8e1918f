#!/usr/bin/env python3
"""Compare the SPHERIC Test 10 Sensor-1 impacts of two groups of runs, each a few replicates.

At the coarse spacing a single run's impact peak moves by tens of per cent with round-off
(docs/validation.md), so one run against one run cannot say whether two settings differ. Each
group's impacts are the median over its replicates; the spread (smallest and largest replicate
against that median) says how far a single run can be trusted. With --bootstrap N the ratio of
the medians gets an interval: both groups are resampled with replacement N times and the central
90 % of the resampled ratios is printed, so a criterion such as "within 10 %" can be read against
what the replicates allow. The runs must have been through `scripts/validate.py RUN` (which
writes RUN/validation.json).

With --experiment each group's medians against the measured impacts follow (validate.py's
errors per impact: peak, time, impulse raw and against the experiment less its dry offset,
onset), so both groups are also judged against the reference.

  scripts/compare_impacts.py RUN_A1 RUN_A2 ... --against RUN_B1 RUN_B2 ... [--names A B] [--bootstrap 2000]
                             [--experiment]
"""
import argparse
import json
import os
import random
import statistics

FIGURES = (("peak_Pa", "peak", "Pa"), ("impulse_Pa_s", "impulse", "Pa s"), ("max_5ms_mean_Pa", "5 ms max", "Pa"))


def read_impacts(run):
    """The impacts of RUN/validation.json, keyed by the measured impact time."""
    with open(os.path.join(run, "validation.json")) as f:
        sensor = json.load(f)["metrics"]["Sensor1"]
    return {round(i["reference_time_s"], 3): i for i in sensor["reference"]["impacts"]}


def impact_values(impacts_per_run, key, t):
    """Figure `key` of the impact at time t, for each run that reaches it."""
    return [run[t][key] for run in impacts_per_run if t in run]


def group_figures(impacts_per_run, key):
    """Per impact time: (median, smallest, largest) of figure `key` over the runs that reach it."""
    times = sorted(set().union(*impacts_per_run))
    out = {}
    for t in times:
        values = impact_values(impacts_per_run, key, t)
        out[t] = (statistics.median(values), min(values), max(values))
    return out


def spread_percent(figure):
    median, low, high = figure
    return 100 * (low / median - 1), 100 * (high / median - 1)


def bootstrap_ratio_interval(values_a, values_b, draws, level=0.9, seed=1):
    """The central `level` share of median(A*) / median(B*) - 1, in %, over `draws` resamplings
    with replacement of each group (a fixed seed: the same runs give the same interval)."""
    rng = random.Random(seed)
    ratios = sorted(statistics.median(rng.choices(values_a, k=len(values_a))) /
                    statistics.median(rng.choices(values_b, k=len(values_b))) - 1 for _ in range(draws))
    tail = (1 - level) / 2
    return 100 * ratios[int(tail * (draws - 1))], 100 * ratios[int(round((1 - tail) * (draws - 1)))]


# validate.py's per-impact errors against the experiment: (key, name, scale, format)
ERRORS = (("peak_error_rel", "peaks", 100, "{:+.0f} %"), ("time_error_s", "times", 1, "{:+.3f} s"),
          ("impulse_error_rel", "impulses raw", 100, "{:+.0f} %"),
          ("impulse_error_rel_offset_corrected", "impulses against the experiment less its dry offset", 100, "{:+.0f} %"),
          ("onset_s", "onsets (5 ms mean > 500 Pa, less the measured peak's time)", 1000, "{:+.0f} ms"))


def experiment_lines(name, impacts_per_run):
    """One line per error of ERRORS: the medians over the runs, impact by impact, and for the
    relative ones the mean of their magnitudes."""
    times = sorted(set().union(*impacts_per_run))
    lines = []
    for key, label, scale, fmt in ERRORS:
        # an onset is None where the load never passes the threshold, an older validation.json lacks a key
        values = [[v for v in impact_values([r for r in impacts_per_run if key in r.get(t, {})], key, t) if v is not None]
                  for t in times]
        medians = [scale * statistics.median(v) if v else None for v in values]
        known = [abs(m) for m in medians if m is not None]
        mean = f" (mean of magnitudes {statistics.fmean(known):.1f} %)" if scale == 100 and known else ""
        lines.append(f"{name}, {label}: " + ", ".join("-" if m is None else fmt.format(m) for m in medians) + mean)
    return lines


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
    parser.add_argument("--experiment", action="store_true",
                        help="also each group's medians of the errors against the measured impacts")
    parser.add_argument("--bootstrap", type=int, default=0, metavar="N",
                        help="add the 90 %% interval of the ratio of medians over N resamplings")
    args = parser.parse_args()
    group_a = [read_impacts(r) for r in args.runs]
    group_b = [read_impacts(r) for r in args.against]
    a, b = args.names
    print(f"{a}: {len(group_a)} runs; {b}: {len(group_b)} runs; median (spread of the replicates)")
    interval = f" | 90 % interval ({args.bootstrap} resamplings)" if args.bootstrap else ""
    print(f"| impact | figure | {a} | {b} | {a} / {b}{interval} |")
    print("|---|---|---|---|---|" + ("---|" if args.bootstrap else ""))
    keys = {name: key for key, name, _ in FIGURES}
    for n, t, name, unit, fa, fb, ratio in comparison_rows(group_a, group_b):
        sa, sb = spread_percent(fa), spread_percent(fb)
        cell = ""
        if args.bootstrap:
            low, high = bootstrap_ratio_interval(impact_values(group_a, keys[name], t),
                                                 impact_values(group_b, keys[name], t), args.bootstrap)
            cell = f" | {low:+.0f} to {high:+.0f} %"
        print(f"| {n} ({t:.3f} s) | {name} ({unit}) | {fa[0]:.1f} ({sa[0]:+.0f}, {sa[1]:+.0f} %) | "
              f"{fb[0]:.1f} ({sb[0]:+.0f}, {sb[1]:+.0f} %) | {ratio:+.1f} %{cell} |")
    if args.experiment:
        print(f"against the experiment, medians over the runs, impacts 1-{len(set().union(*group_a, *group_b))}:")
        for line in experiment_lines(a, group_a) + experiment_lines(b, group_b):
            print("  " + line)


if __name__ == "__main__":
    main()

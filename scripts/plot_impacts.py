#!/usr/bin/python3
"""SPHERIC Test 10's four Sensor-1 impacts, one panel each: several runs against the experiment.

  scripts/plot_impacts.py RUN [RUN ...] --png FILE [--labels A,B,...] [--mean-ms 5] [--group]
                          [--offset-corrected]

Each panel spans [t - 0.1, t + 0.2] s about a measured impact t (2.375, 4.067, 5.672, 7.303 s).
The runs' Sensor 1 is drawn as its running mean over --mean-ms milliseconds (0: the samples as
they are; the experiment's file is a 5 ms envelope, so 5 ms compares like with like), the
experiment as the band between its 5 ms lower and upper envelopes. With --group, the runs are
replicates of up to two settings given as labels per run (--labels fixed,fixed,courant,...):
one colour per label. With --offset-corrected the experiment is drawn less its reading while
dry before the impact, over [t - 0.6, t - 0.15] s (the sensor's offset: metrics.offset_before,
as scripts/validate.py reads it). Uses Debian's /usr/bin/python3 with numpy and matplotlib.
"""
import argparse
import os
import sys

import numpy as np

from mpslosh_py import readers
from mpslosh_py.metrics import gridded_running_mean, offset_before
from mpslosh_py.plots import pyplot

COLOURS = ("tab:blue", "tab:red", "tab:green", "tab:purple", "tab:brown", "tab:olive")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--png", required=True)
    parser.add_argument("--labels", default=None, help="comma-separated, one per run (default: the folder names)")
    parser.add_argument("--mean-ms", type=float, default=5.0)
    parser.add_argument("--group", action="store_true", help="one colour per distinct label (replicates)")
    parser.add_argument("--reference-dir", default=readers.VALIDATION_DIR)
    parser.add_argument("--title", default="SPHERIC Test 10, Sensor 1")
    parser.add_argument("--offset-corrected", action="store_true",
                        help="draw the experiment less its dry reading before each impact")
    args = parser.parse_args()
    labels = args.labels.split(",") if args.labels else [os.path.basename(os.path.normpath(r)) for r in args.runs]
    if len(labels) != len(args.runs):
        sys.exit(f"plot_impacts.py: {len(args.runs)} runs but {len(labels)} labels")
    colour_of = {label: COLOURS[k % len(COLOURS)] for k, label in enumerate(dict.fromkeys(labels))}
    ref = readers.spheric_reference(args.reference_dir)
    upper, lower, midline = ref["upper"], ref["lower"], ref["midline"]
    series = []
    for run in args.runs:
        data = readers.probe_table(run)
        series.append((np.asarray(data["time"]), np.asarray(data["Sensor1"])))
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(12, 7))
    for ax, (at, _) in zip(axes.flat, readers.SPHERIC_IMPACTS):
        start, end = at - 0.1, at + 0.2
        mu, ml = (upper[:, 0] >= start) & (upper[:, 0] <= end), (lower[:, 0] >= start) & (lower[:, 0] <= end)
        grid = upper[mu, 0]
        offset = offset_before(midline[:, 0], midline[:, 1], at) if args.offset_corrected else 0.0
        ax.fill_between(grid, np.interp(grid, lower[ml, 0], lower[ml, 1]) - offset, upper[mu, 1] - offset, color="0.75",
                        label="experiment (5 ms envelopes)" + (f" less its dry reading {offset:+.0f} Pa"
                                                               if args.offset_corrected else ""))
        drawn = set()
        for (t, p), label in zip(series, labels):
            if t[-1] < end:
                continue
            g, v = gridded_running_mean(t, p, start, end, args.mean_ms / 1000)
            first = label not in drawn
            ax.plot(g, v, color=colour_of[label], lw=0.8, alpha=0.75 if args.group else 1.0,
                    label=label if first else None)
            drawn.add(label)
        ax.axvline(at, color="k", lw=0.5, ls=":")
        ax.set_title(f"impact at {at} s", fontsize=9)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("pressure (Pa)" + (f", {args.mean_ms:g} ms running mean" if args.mean_ms > 0 else ""))
        ax.legend(fontsize=7)
    fig.suptitle(args.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.png, dpi=100)
    print(f"plot_impacts.py: wrote {args.png}")


if __name__ == "__main__":
    main()

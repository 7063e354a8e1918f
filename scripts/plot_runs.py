#!/usr/bin/python3
"""Probe histories of several runs, one panel each, on one time axis (for case comparisons).

usage: scripts/plot_runs.py RUN_DIR [RUN_DIR ...] --png FILE [--probe P] [--title TEXT] [--until T]
                             [--overlay [--reference FILE] [--offset M] [--ylabel TEXT]]

Each panel is labelled with the run folder's name, its mean period peak (peaks of
[k T, (k+1) T) for k >= 1, T from --omega, default 4.49 rad/s) and its pressure amplitude: half
the peak-to-peak range of each such period of the 0.05 s running mean (so that particle noise
does not set the extremes), averaged over the periods. The amplitudes and their ratios to the
first run's are also printed, with the high-frequency RMS (P minus its 0.1 s running mean, from
the second period on). With --overlay the runs share one panel instead, each labelled with its
spacing l0, over a reference series (FILE: columns t, value; e.g. a digitised measurement);
--offset is subtracted from every run's column (a gauge's still-water depth). Uses Debian's /usr/bin/python3
with numpy and matplotlib.
"""
import argparse
import math
import os

import numpy as np

from mpslosh_py import plots
from mpslosh_py.metrics import high_frequency_rms, mean_half_range, mean_period_peak
from mpslosh_py.readers import probe_table, read_summary


def overlay(args):
    series = []
    for run in args.runs:
        data = probe_table(run)
        t, y = data["time"], data[args.probe] - args.offset
        if args.until is not None:
            t, y = t[t <= args.until + 1e-9], y[t <= args.until + 1e-9]
        series.append((t, y, f"{os.path.basename(os.path.normpath(run))}, l0 = {read_summary(run)['spacing']:.4g} m"))
    reference = None
    if args.reference:
        ref = np.loadtxt(args.reference, comments="#")
        reference = (ref[:, 0], ref[:, 1], os.path.basename(args.reference))
    plots.overlaid_runs(series, reference, args.ylabel or args.probe, args.title, args.png)
    print(f"plot_runs: wrote {args.png}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--png", required=True)
    ap.add_argument("--probe", default="P")
    ap.add_argument("--omega", type=float, default=4.49)
    ap.add_argument("--title", default=None)
    ap.add_argument("--until", type=float, default=None,
                    help="use only t <= UNTIL s, so that runs of different lengths share one window")
    ap.add_argument("--overlay", action="store_true", help="all runs in one panel (spacing studies)")
    ap.add_argument("--reference", default=None, help="with --overlay: a two-column file t, value drawn behind")
    ap.add_argument("--offset", type=float, default=0.0, help="with --overlay: subtracted from each run's column")
    ap.add_argument("--ylabel", default=None)
    args = ap.parse_args()
    if args.overlay:
        overlay(args)
        return
    period = 2 * math.pi / args.omega
    first, panels = None, []
    for run in args.runs:
        data = probe_table(run)
        t, p = data["time"], data[args.probe]
        if args.until is not None:
            kept = t <= args.until + 1e-9
            t, p = t[kept], p[kept]
        label = os.path.basename(os.path.normpath(run))
        peak, amp = mean_period_peak(t, p, period), mean_half_range(t, p, period)
        first = first or amp
        print(f"{label}: mean period peak {peak:.0f} Pa, amplitude {amp:.0f} Pa "
              f"({amp / first:.2f} of the first run's), high-frequency RMS {high_frequency_rms(t, p, period):.1f} Pa")
        panels.append((t, p, f"{label}: mean period peak {peak:.0f} Pa, amplitude {amp:.0f} Pa"))
    plots.stacked_runs(panels, args.title, args.png)
    print(f"plot_runs: wrote {args.png}")


main()

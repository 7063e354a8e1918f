#!/usr/bin/python3
"""Probe histories of several runs, one panel each, on one time axis (for case comparisons).

usage: scripts/plot_runs.py RUN_DIR [RUN_DIR ...] --png FILE [--probe P] [--title TEXT] [--until T]

Each panel is labelled with the run folder's name, its mean period peak (peaks of
[k T, (k+1) T) for k >= 1, T from --omega, default 4.49 rad/s) and its pressure amplitude: half
the peak-to-peak range of each such period of the 0.05 s running mean (so that particle noise
does not set the extremes), averaged over the periods. The amplitudes and their ratios to the
first run's are also printed, with the high-frequency RMS (P minus its 0.1 s running mean, from
the second period on). Uses Debian's /usr/bin/python3
with numpy and matplotlib.
"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def mean_period_peak(t, p, period):
    peaks, k = [], 1
    while (k + 1) * period <= t[-1] + 1e-9:
        m = (t >= k * period) & (t < (k + 1) * period)
        peaks.append(p[m].max())
        k += 1
    return float(np.mean(peaks)) if peaks else float("nan")


def amplitude(t, p, period):
    w = max(1, int(round(0.05 / (t[1] - t[0]))))
    smooth = np.convolve(p, np.ones(w) / w, mode="same")
    amps, k = [], 1
    while (k + 1) * period <= t[-1] - 0.05:
        m = (t >= k * period) & (t < (k + 1) * period)
        amps.append(0.5 * (smooth[m].max() - smooth[m].min()))
        k += 1
    return float(np.mean(amps)) if amps else float("nan")


def high_frequency_rms(t, p, start):
    """RMS of P minus its 0.1 s running mean over [start, end - 0.1 s]: the pressure's roughness."""
    w = max(1, int(round(0.1 / (t[1] - t[0]))))
    smooth = np.convolve(p, np.ones(w) / w, mode="same")
    m = (t >= start) & (t <= t[-1] - 0.1)
    return float(np.sqrt(np.mean((p[m] - smooth[m]) ** 2)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--png", required=True)
    ap.add_argument("--probe", default="P")
    ap.add_argument("--omega", type=float, default=4.49)
    ap.add_argument("--title", default=None)
    ap.add_argument("--until", type=float, default=None,
                    help="use only t <= UNTIL s, so that runs of different lengths share one window")
    args = ap.parse_args()
    period = 2 * math.pi / args.omega
    fig, axes = plt.subplots(len(args.runs), 1, figsize=(10, 1.9 * len(args.runs)), sharex=True, sharey=True)
    first = None
    for ax, run in zip(np.atleast_1d(axes), args.runs):
        with open(os.path.join(run, "probes.csv")) as f:
            names = f.readline().strip().split(",")
        data = np.loadtxt(os.path.join(run, "probes.csv"), delimiter=",", skiprows=1)
        if args.until is not None:
            data = data[data[:, 0] <= args.until + 1e-9]
        t, p = data[:, 0], data[:, names.index(args.probe)]
        label = os.path.basename(os.path.normpath(run))
        ax.plot(t, p, lw=0.7)
        amp = amplitude(t, p, period)
        first = first or amp
        print(f"{label}: mean period peak {mean_period_peak(t, p, period):.0f} Pa, amplitude {amp:.0f} Pa "
              f"({amp / first:.2f} of the first run's), high-frequency RMS {high_frequency_rms(t, p, period):.1f} Pa")
        ax.set_title(f"{label}: mean period peak {mean_period_peak(t, p, period):.0f} Pa, amplitude {amp:.0f} Pa",
                     fontsize=9, loc="left")
        ax.set_ylabel("P (Pa)")
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[-1].set_xlabel("time (s)")
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)
    print(f"plot_runs: wrote {args.png}")


main()

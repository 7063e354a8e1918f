#!/usr/bin/python3
"""Plot a run's probe pressure history and list the peak pressure of every excitation period.

usage: scripts/plot_probes.py OUTPUT_DIR [--probe P] [--omega 4.49] [--png FILE] [--title TEXT]

Reads OUTPUT_DIR/probes.csv (time,<probe>,... in s and Pa); writes a PNG (default
OUTPUT_DIR/probe_<name>.png) and prints one line per period: start time, peak time, peak (Pa).
Uses Debian's /usr/bin/python3 with python3-numpy and python3-matplotlib (scripts/install-deps.sh).
"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def period_peaks(t, p, period):
    peaks = []
    start = 0.0
    while start + period <= t[-1] + 1e-9:
        m = (t >= start) & (t < start + period)
        if m.any():
            k = np.argmax(p[m])
            peaks.append((start, t[m][k], p[m][k]))
        start += period
    return peaks


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--probe", default="P")
    ap.add_argument("--omega", type=float, default=None, help="excitation rad/s: list peaks per period")
    ap.add_argument("--png", default=None)
    ap.add_argument("--title", default=None)
    args = ap.parse_args()
    data = np.genfromtxt(os.path.join(args.run, "probes.csv"), delimiter=",", names=True)
    t, p = data["time"], data[args.probe]
    fig, ax = plt.subplots(figsize=(9, 3.6), dpi=110)
    ax.plot(t, p, lw=0.8, color="tab:blue", label=f"probe {args.probe}")
    if args.omega:
        period = 2 * math.pi / args.omega
        peaks = period_peaks(t, p, period)
        ax.plot([pk[1] for pk in peaks], [pk[2] for pk in peaks], "v", color="tab:red", ms=5, label="period peak")
        print(f"period {period:.4f} s; peaks per period:")
        for start, tp, value in peaks:
            print(f"  [{start:6.3f}, {start + period:6.3f}) s  peak {value:8.1f} Pa at t = {tp:.3f} s")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("pressure (Pa)")
    ax.set_title(args.title or f"{os.path.basename(os.path.normpath(args.run))}: probe {args.probe}")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    png = args.png or os.path.join(args.run, f"probe_{args.probe}.png")
    fig.savefig(png)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()

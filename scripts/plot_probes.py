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

from mpslosh_py import plots
from mpslosh_py.metrics import period_maxima
from mpslosh_py.readers import probe_table


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--probe", default="P")
    ap.add_argument("--omega", type=float, default=None, help="excitation rad/s: list peaks per period")
    ap.add_argument("--png", default=None)
    ap.add_argument("--title", default=None)
    args = ap.parse_args()
    data = probe_table(args.run)
    t, p = data["time"], data[args.probe]
    maxima = None
    if args.omega:
        period = 2 * math.pi / args.omega
        maxima = period_maxima(t, p, period)
        print(f"period {period:.4f} s; peaks per period:")
        for start, tp, value in maxima:
            print(f"  [{start:6.3f}, {start + period:6.3f}) s  peak {value:8.1f} Pa at t = {tp:.3f} s")
    png = args.png or os.path.join(args.run, f"probe_{args.probe}.png")
    title = args.title or f"{os.path.basename(os.path.normpath(args.run))}: probe {args.probe}"
    plots.probe_history(t, p, args.probe, maxima, title, png)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()

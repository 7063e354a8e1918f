#!/usr/bin/python3
"""Extrema of a probe or gauge history after a running mean, and the periods between them.

usage: scripts/extrema.py RUN_DIR COLUMN [--window 0.2]

A running mean over --window seconds removes the particle noise; an extremum is a sample that is
the largest or smallest within half a window on either side. Prints the maxima and minima and the
time from each to the next of its kind (for a free decay: the natural period, cycle by cycle).
Uses Debian's /usr/bin/python3 with numpy.
"""
import argparse

import numpy as np
from mpslosh_py.metrics import local_extrema, moving_average, window_samples
from mpslosh_py.readers import probe_table


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("column")
    ap.add_argument("--window", type=float, default=0.2)
    args = ap.parse_args()
    data = probe_table(args.run)
    t, y = data["time"], data[args.column]
    w = window_samples(t, args.window, 3)
    s = moving_average(y, w)
    for kind, pick in (("max", np.max), ("min", np.min)):
        times, values = local_extrema(t, s, w, pick)
        periods = np.diff(times)
        print(f"{kind}: " + ", ".join(f"{x:.3f} s ({v:.4g})" for x, v in zip(times, values)))
        print("  periods: " + ", ".join(f"{p:.3f}" for p in periods) + " s")


if __name__ == "__main__":
    main()

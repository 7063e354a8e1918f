#!/usr/bin/python3
"""Extrema of a probe or gauge history after a running mean, and the periods between them.

usage: scripts/extrema.py RUN_DIR COLUMN [--window 0.2]

A running mean over --window seconds removes the particle noise; an extremum is a sample that is
the largest or smallest within half a window on either side. Prints the maxima and minima and the
time from each to the next of its kind (for a free decay: the natural period, cycle by cycle).
Uses Debian's /usr/bin/python3 with numpy.
"""
import argparse
import os

import numpy as np

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("run")
ap.add_argument("column")
ap.add_argument("--window", type=float, default=0.2)
args = ap.parse_args()
path = os.path.join(args.run, "probes.csv")
names = open(path).readline().strip().split(",")
data = np.loadtxt(path, delimiter=",", skiprows=1)
t, y = data[:, 0], data[:, names.index(args.column)]
w = max(3, int(round(args.window / (t[1] - t[0]))))
s = np.convolve(y, np.ones(w) / w, mode="same")
for kind, pick in (("max", np.max), ("min", np.min)):
    times = [t[i] for i in range(w, len(s) - w) if s[i] == pick(s[i - w // 2:i + w // 2 + 1])]
    values = [float(s[np.searchsorted(t, x)]) for x in times]
    periods = np.diff(times)
    print(f"{kind}: " + ", ".join(f"{x:.3f} s ({v:.4g})" for x, v in zip(times, values)))
    print(f"  periods: " + ", ".join(f"{p:.3f}" for p in periods) + " s")

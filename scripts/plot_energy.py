#!/usr/bin/python3
"""Plot and summarise the energy budget of runs made with output.energy_budget: true.

usage: scripts/plot_energy.py RUN [RUN ...] [--label NAME ...] [--png FILE] [--after T]

Reads RUN/energy.csv (solver/energy_budget.hpp defines the columns); writes a PNG (default
RUN/energy.png of the first run) with the change of the fluid's mechanical energy since the start
and the terms that add up to it, and prints for each run the terms booked after time T (default:
the end of the tank's motion is not known here, so 0): where the energy went.
"""
import argparse
import os

from mpslosh_py import plots
from mpslosh_py.readers import probe_table

TERMS = ["body_force_J", "viscosity_J", "collisions_J", "pressure_J", "shifting_J", "wall_clamps_J", "pressure_clamp_J",
         "unbooked_J"]


def booked_after(e, after):
    """Each term's change between the sample nearest `after` and the last (J)."""
    import numpy as np
    k = int(np.argmin(np.abs(e["time"] - after)))
    return {name: float(e[name][-1] - e[name][k]) for name in ["change_J"] + TERMS if name in e}, float(e["time"][k])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--label", nargs="*", default=None)
    ap.add_argument("--png", default=None)
    ap.add_argument("--after", type=float, default=0.0, help="sum the terms from this time on (s)")
    args = ap.parse_args()
    labels = args.label or [os.path.basename(os.path.normpath(r)) for r in args.runs]
    series = []
    for run, label in zip(args.runs, labels):
        e = probe_table(os.path.join(run, "energy.csv"))
        series.append((label, e))
        terms, since = booked_after(e, args.after)
        print(f"{label}: from t = {since:.3f} s to {e['time'][-1]:.3f} s: E changed {terms['change_J']:+.5f} J "
              f"(kinetic at the end {e['kinetic_J'][-1]:.5f} J); " +
              ", ".join(f"{n[:-2]} {terms[n]:+.5f}" for n in TERMS if n in terms))
    png = args.png or os.path.join(args.runs[0], "energy.png")
    plots.energy_budget(series, "energy budget: " + ", ".join(labels), png)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()

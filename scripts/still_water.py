#!/usr/bin/env python3
"""Still-water figures of a run: how close the probe is to hydrostatics, and how still the water is.

For each run folder (made with output.energy_budget for the speed):
  - the probe's mean over the window against rho g (z_surface - z), with z_surface the top of
    the fluid box (case_resolved.yaml);
  - its RMS fluctuation over its mean, and its step-to-step alternation
    (RMS of P_n - (P_{n-1} + P_{n+1}) / 2);
  - the fluid's RMS speed sqrt(2 KE / M) from energy.csv, its mean and largest over the window,
    also as a share of sqrt(g d) (issue 12's still-water target: under 1 %).

usage: scripts/still_water.py RUN [RUN ...] [--window 1 2] [--probe P]
"""
import argparse
import math
import os

from mpslosh_py import metrics, readers
from mpslosh_py.theory import hydrostatic_pressure


def still_water(run, t0, t1, probe):
    import numpy as np
    probes, summary, config = readers.read_run(run)
    rho = config["fluid"]["density"]
    g = config["gravity"]
    box = config["fluid"]["box"]
    depth = box[5] - box[2]
    expected = hydrostatic_pressure(config, probe)
    t, p = probes["time"], probes[probe]
    inside = (t > t0) & (t <= t1 + 1e-9)
    q = p[inside]
    figures = {"first": p[0] / expected - 1, "mean": q.mean() / expected - 1, "rms_over_mean": q.std() / q.mean(),
               "alternation_pa": metrics.step_alternation_rms(q)}
    energy_file = os.path.join(run, "energy.csv")
    if os.path.exists(energy_file):
        energy = readers.probe_table(energy_file)
        # a particle's mass is rho l0^D (a 2D run's energies are per metre of breadth)
        mass = summary["fluid_particles"] * rho * summary["spacing"] ** summary.get("dimensions", 3)
        speed = metrics.rms_speed(energy["kinetic_J"], mass)[(energy["time"] > t0) & (energy["time"] <= t1 + 1e-9)]
        figures.update(speed_mean=float(speed.mean()), speed_max=float(speed.max()),
                       speed_share=float(speed.mean()) / math.sqrt(g * depth))
    return figures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--window", nargs=2, type=float, default=[1.0, 2.0], metavar=("T0", "T1"))
    parser.add_argument("--probe", default="P")
    args = parser.parse_args()
    for run in args.runs:
        f = still_water(run, args.window[0], args.window[1], args.probe)
        line = (f"{run}: first step {100 * f['first']:+.2f} %; over {args.window[0]:g}-{args.window[1]:g} s "
                f"mean {100 * f['mean']:+.2f} %, RMS / mean {100 * f['rms_over_mean']:.2f} %, "
                f"alternation {f['alternation_pa']:.1f} Pa")
        if "speed_mean" in f:
            line += (f"; RMS speed {f['speed_mean']:.4f} m/s (largest {f['speed_max']:.4f}), "
                     f"{100 * f['speed_share']:.2f} % of sqrt(g d)")
        print(line)


if __name__ == "__main__":
    main()

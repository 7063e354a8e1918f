#!/usr/bin/env python3
"""The fluid's pressure against hydrostatics in a field output: how much faster it rises with
depth than rho g (the first step's bias of eq. 8's density term, docs/validation.md).

usage: scripts/pressure_profile.py RUN [--output N] [--x 0.3 0.5] [--z 0.03 0.21]

Fits P - rho g (d - z) by a line in z over the fluid particles with x in [x0, x1] and z in
[z0, z1] of field output N (default: the last), d the fluid box's top, rho and g the case's, and
prints the slope as a share of rho g (positive: steeper than hydrostatic) and the deviation at
the middle of the z range.
"""
import argparse
import sys

import numpy as np

from mpslosh_py import readers


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run")
    parser.add_argument("--output", type=int, default=-1, help="the field output's row in fields_index.csv")
    parser.add_argument("--x", type=float, nargs=2, default=[0.3, 0.5])
    parser.add_argument("--z", type=float, nargs=2, default=[0.03, 0.21])
    args = parser.parse_args()
    _, _, config = readers.read_run(args.run)
    fluid = config["fluid"]
    depth = fluid["box"][5] if "box" in fluid else fluid["depth"]
    rho, g = fluid.get("density", 1000.0), config.get("gravity", 9.81)
    row = readers.fields_index(args.run)[args.output]
    x, p = readers.output_fields(args.run, row)[:2]
    keep = (x[:, 0] >= args.x[0]) & (x[:, 0] <= args.x[1]) & (x[:, 2] >= args.z[0]) & (x[:, 2] <= args.z[1])
    if keep.sum() < 2:
        raise SystemExit(f"pressure_profile.py: fewer than 2 fluid particles in x {args.x}, z {args.z}")
    slope, at0 = np.polyfit(x[keep, 2], p[keep] - rho * g * (depth - x[keep, 2]), 1)
    middle = 0.5 * (args.z[0] + args.z[1])
    print(f"{args.run} t = {float(row['time']):.6g} s, {int(keep.sum())} particles: P rises "
          f"{100 * -slope / (rho * g):+.3f} % faster with depth than rho g; {at0 + slope * middle:+.2f} Pa at z = {middle:g} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())

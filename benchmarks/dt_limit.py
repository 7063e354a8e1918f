#!/usr/bin/env python3
"""The largest fixed time step at which still water stays calm (issue 13, docs/stability.md).

  benchmarks/dt_limit.py [--exe build/mpslosh] [--spacing 0.025] [--depth 0.25]
                         [--gradient conservative] [--steps 60] [-- extra mpslosh options]

Runs cases/hydrostatic_coarse.yaml at a fixed dt (time.courant 0) for --steps steps and calls a
dt stable when no step had to be retried (no particle moved more than the halo allows) and the
fastest fluid particle stays below 0.5 sqrt(g d). It brackets the limit by factors of 1.5 from
0.2 l0 sqrt(rho / P_bottom) up, then bisects (geometric mean) five times, and prints the bracket
in seconds, in sqrt(l0 / g) and in l0 sqrt(rho / P_bottom). Not a timing: it may share the machine.
"""
import argparse
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mpslosh_py.launch import mpi_env, mpirun_command  # noqa: E402


def stable(args, dt):
    out = os.path.join(args.out, f"l0_{args.spacing}_d_{args.depth}_{args.gradient}")
    cmd = mpirun_command(args.exe, 1, [
        os.path.join(ROOT, "cases", "hydrostatic_coarse.yaml"), "-particles_spacing", str(args.spacing), "-fluid_depth",
        str(args.depth), "-tank_height", str(2 * args.depth), "-time_dt", str(dt), "-time_courant", "0", "-time_end",
        str(args.steps * dt), "-mps_gradient", args.gradient, "-output_every", "0", "-output_dir", out, "-force"] + args.extra)
    r = subprocess.run(cmd, capture_output=True, text=True, env=mpi_env())
    retries = r.stdout.count("taking the step again")
    try:
        umax = json.load(open(os.path.join(out, "summary.json")))["max_velocity"]
    except (OSError, ValueError, KeyError):
        umax = float("inf")
    ok = r.returncode == 0 and retries == 0 and umax < 0.5 * math.sqrt(9.81 * args.depth)
    print(f"  dt {dt:.5f} s: exit {r.returncode}, {retries} retries, max speed {umax:.3f} m/s: "
          f"{'stable' if ok else 'unstable'}", flush=True)
    return ok


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--exe", default=os.path.join(ROOT, "build", "mpslosh"))
    p.add_argument("--spacing", type=float, default=0.025)
    p.add_argument("--depth", type=float, default=0.25)
    p.add_argument("--gradient", default="conservative")
    p.add_argument("--steps", type=int, default=60)
    p.add_argument("--out", default=os.path.join(ROOT, "runs", "dt_limit"))
    p.add_argument("extra", nargs="*", help="more mpslosh options, after --")
    args = p.parse_args()
    pressure_scale = args.spacing * math.sqrt(1.0 / (9.81 * args.depth))  # l0 sqrt(rho / P_bottom)
    gravity_scale = math.sqrt(args.spacing / 9.81)
    lo, hi = 0.2 * pressure_scale, 0.3 * pressure_scale
    if not stable(args, lo):
        print(f"unstable already at {lo:.5f} s")
        return 1
    while stable(args, hi):
        lo, hi = hi, 1.5 * hi
    for _ in range(5):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if stable(args, mid) else (lo, mid)
    print(f"l0 {args.spacing} m, depth {args.depth} m, gradient {args.gradient}: the limit lies in "
          f"[{lo:.5f}, {hi:.5f}] s = [{lo / gravity_scale:.3f}, {hi / gravity_scale:.3f}] sqrt(l0/g) = "
          f"[{lo / pressure_scale:.3f}, {hi / pressure_scale:.3f}] l0 sqrt(rho/P_bottom)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

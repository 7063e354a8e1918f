#!/usr/bin/python3
"""Make cases/data/surge_pulse.csv, the motion file of cases/free_decay_coarse.yaml: one smooth surge
move of the tank, then rest, so that the water sloshes freely afterwards.

usage: scripts/make_surge_pulse_motion.py [--distance 0.05] [--duration 0.6] [--end 10] [--rate 200] [--out FILE]

x(t) = D s(t / Tp) for t < Tp and D afterwards, with the quintic smoothstep s(u) = 10 u^3 - 15 u^4 + 6 u^5:
velocity and acceleration are 0 at both ends of the move (C2), the peak acceleration is 5.77 D / Tp^2
(0.80 m/s^2 for D = 0.05 m, Tp = 0.6 s). Tp = 0.6 s is about half the first natural period of the
sway tank (2 pi / 5.389 rad/s = 1.166 s), so the move mostly excites the first mode. Samples every
1/rate s up to the end (mpslosh interpolates them by a cubic spline; the constant tail keeps it at rest).
"""
import argparse
import os


def smoothstep(u):
    u = min(max(u, 0.0), 1.0)
    return u * u * u * (10 - 15 * u + 6 * u * u)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--distance", type=float, default=0.05, help="D, m")
    ap.add_argument("--duration", type=float, default=0.6, help="Tp, s")
    ap.add_argument("--end", type=float, default=10.0, help="last time in the file, s")
    ap.add_argument("--rate", type=float, default=200.0, help="samples per second")
    ap.add_argument("--out", default=os.path.join(here, "..", "cases", "data", "surge_pulse.csv"))
    args = ap.parse_args()
    count = int(round(args.end * args.rate)) + 1
    with open(args.out, "w") as f:
        f.write(f"# surge move of {args.distance:g} m in {args.duration:g} s (quintic smoothstep), then rest;\n")
        f.write("# made by scripts/make_surge_pulse_motion.py\n")
        f.write("time,surge\n")
        for k in range(count):
            t = k / args.rate
            f.write(f"{t:.4f},{args.distance * smoothstep(t / args.duration):.9f}\n")
    print(f"wrote {os.path.normpath(args.out)} ({count} rows)")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Make cases/data/spheric10_roll_200Hz.csv, the motion file of cases/roll_spheric10*.yaml, from the
measured SPHERIC Test 10 roll angle (20 kHz).

usage: scripts/make_spheric10_motion.py [--source FILE] [--out FILE] [--rate 200]

Source: roll_angle_lateral_water_1x_20kHz.dat of /work/shared/validation/spheric-test10-roll-sloshing
(header '#Time;Degrees', then time [s] and angle [deg], tab separated, dt = 5e-5 s, 0 ... 8.35 s).

Smoothing, and why: the 20 kHz angle is smooth but printed to about 7 significant digits, and at
dt = 5e-5 s that rounding alone makes the second difference (the angular acceleration, which drives
the fluid) noisy: std 0.45 rad/s^2 against a signal of about 1 rad/s^2. The script therefore averages
the samples over a centred box window of one output interval (5 ms at 200 Hz, 100 samples; the tank
is at rest, angle 0, before t = 0) and keeps one averaged value per interval. The box window damps a
harmonic at omega by sinc(omega w / 2): 1.5e-5 at 3.84 rad/s, i.e. the motion is unchanged, while the
rounding noise in the acceleration falls below 1e-3 rad/s^2 (printed). mpslosh then interpolates the
200 Hz samples by a not-a-knot cubic spline (C2; acceleration error about (omega h)^2 / 12 = 3e-5).

Sign: the column is written as mpslosh's pitch = MINUS the file's angle. In mpslosh's tank frame (x
along the length from the left wall, y the breadth, z up) a positive pitch raises the left wall
(Sensor 1). The reference README says a positive SPHERIC angle raises that wall too, but the measured
pressure says the opposite: Sensor 1 (at the still-water level) reads a quasi-static hump of about
300 Pa over 0.3-1.3 s, while the angle is positive (0.1-1.0 s, peak +3.9 deg at 0.6 s), and about 0
while it is negative; a raised wall would have the water leave it then. Runs of
cases/roll_spheric10_coarse.yaml to 1.5 s: with pitch = +angle the probe lags the measurement by about
half a period (best lag at the 0.8 s search limit, correlation 0.77, RMS difference 246 Pa over
0.5-1.5 s); with pitch = -angle the lag is 0.025 s, correlation 0.89, RMS 69 Pa. --sign +1 writes
the angle unchanged.
"""
import argparse
import os

import numpy as np

DEFAULT_SOURCE = "/work/shared/validation/spheric-test10-roll-sloshing/roll_angle_lateral_water_1x_20kHz.dat"


def box_resample(t, angle, rate):
    """Centred box average over 1/rate around every output time t_k = k / rate (zero before t = 0)."""
    dt = t[1] - t[0]
    per = int(round(1.0 / (rate * dt)))  # source samples per output interval
    half = per // 2
    padded = np.concatenate([np.zeros(half), angle])  # at rest before t = 0
    cumulative = np.concatenate([[0.0], np.cumsum(padded)])
    out_t, out_a = [], []
    k = 0
    while k * per + per + 1 <= len(padded):  # padded[k per : k per + per + 1] is centred on source sample k per
        lo, hi = k * per, k * per + per + 1
        out_t.append(k * per * dt)
        out_a.append((cumulative[hi] - cumulative[lo]) / (hi - lo))
        k += 1
    return np.array(out_t), np.array(out_a)


def acceleration_noise(t, angle_deg):
    """Std of the second difference (rad/s^2) minus its 5-point moving average: the noise part."""
    h = t[1] - t[0]
    acc = np.diff(np.radians(angle_deg), 2) / h**2
    smooth = np.convolve(acc, np.ones(5) / 5, mode="same")
    return float(np.std((acc - smooth)[5:-5]))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--source", default=DEFAULT_SOURCE)
    ap.add_argument("--out", default=os.path.join(here, "..", "cases", "data", "spheric10_roll_200Hz.csv"))
    ap.add_argument("--rate", type=float, default=200.0, help="output samples per second")
    ap.add_argument("--sign", type=float, default=-1.0, help="pitch = sign * angle (see the sign note above)")
    args = ap.parse_args()
    data = np.loadtxt(args.source, comments="#")
    t, angle = data[:, 0], data[:, 1]
    out_t, out_a = box_resample(t, args.sign * angle, args.rate)
    print(f"source: {len(t)} samples, dt = {t[1] - t[0]:.2e} s; acceleration noise {acceleration_noise(t, angle):.3f} rad/s^2")
    print(f"output: {len(out_t)} samples, dt = {1 / args.rate:.4f} s, t = 0 ... {out_t[-1]:.3f} s; "
          f"acceleration noise {acceleration_noise(out_t, out_a):.5f} rad/s^2; angle {out_a.min():.3f} ... {out_a.max():.3f} deg")
    with open(args.out, "w") as f:
        f.write(f"# SPHERIC Test 10 (lateral impact, water, 1X): measured roll angle times {args.sign:+g} as mpslosh pitch (deg)\n")
        f.write("# (a positive pitch raises the left wall, Sensor 1; see the sign note in the script),\n")
        f.write(f"# box-averaged over {1000 / args.rate:g} ms and resampled at {args.rate:g} Hz by scripts/make_spheric10_motion.py\n")
        f.write("# from roll_angle_lateral_water_1x_20kHz.dat (DualSPHysics copy of the SPHERIC data; see its README)\n")
        f.write("time,pitch\n")
        for ti, ai in zip(out_t, out_a):
            f.write(f"{ti:.4f},{ai:.7f}\n")
    print(f"wrote {os.path.normpath(args.out)} ({os.path.getsize(args.out) / 1024:.0f} KB)")


if __name__ == "__main__":
    main()

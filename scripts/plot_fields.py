#!/usr/bin/python3
"""Particle snapshots of an mpslosh output folder, coloured by pressure, as one PNG.

usage: scripts/plot_fields.py OUTPUT_DIR [--times 1.0 2.4 ...] [--earth] [--png FILE]
                              [--probe-png FILE] [--omega W]

Reads OUTPUT_DIR/fields_index.csv and the HDF5 files it lists (fields/step_*.h5, walls_*.h5);
for each chosen time (default: four times spread over the run; the nearest output is taken)
draws the fluid particles in 3D coloured by pressure, the wet first wall layer's pressure and
the tank's edges. --earth places everything in the earth frame with the tank pose of each
output (X = c + T + R (r - c)); the default is the tank frame. --probe-png also writes the probe
pressure history (scripts/plot_probes.py). Writes OUTPUT_DIR/fields.png unless --png is given.
Uses Debian's /usr/bin/python3 with python3-h5py, python3-numpy and python3-matplotlib.
"""
import argparse
import os
import subprocess
import sys

import numpy as np
from mpslosh_py import plots
from mpslosh_py.readers import fields_index, output_fields


def to_earth(points, pose):
    r = pose["rotation"].reshape(3, 3)
    c = pose["center"]
    return c + pose["translation"] + (points - c) @ r.T


def tank_edges(size):
    lx, ly, lz = size
    corners = np.array([[x, y, z] for z in (0, lz) for y in (0, ly) for x in (0, lx)])
    pairs = [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)]
    return corners, pairs


def choose(rows, times, count=4):
    t = np.array([float(r["time"]) for r in rows])
    if not times:
        times = np.linspace(t[0], t[-1], count + 1)[1:]
    return [rows[int(np.argmin(np.abs(t - x)))] for x in times]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--times", type=float, nargs="*", default=None)
    ap.add_argument("--earth", action="store_true", help="draw in the earth frame (default: tank frame)")
    ap.add_argument("--png", default=None)
    ap.add_argument("--probe-png", default=None)
    ap.add_argument("--omega", type=float, default=None)
    args = ap.parse_args()
    rows = fields_index(args.run)
    if not rows:
        sys.exit(f"plot_fields: {args.run}/fields_index.csv lists no outputs (was output.every 0?)")
    chosen = choose(rows, args.times)
    data = [output_fields(args.run, r) for r in chosen]
    # colour scale to the 99.5th percentile: a single impact spike would otherwise darken the rest
    p_max = float(np.percentile(np.concatenate([d[1] for d in data]), 99.5)) or 1.0
    wall_all = data[0][2]
    size = np.array([wall_all[:, 0].max() + wall_all[:, 0].min(), wall_all[:, 1].max() + wall_all[:, 1].min(),
                     wall_all[:, 2].max() + wall_all[:, 2].min()])  # symmetric layers: sum = tank size
    corners, pairs = tank_edges(size)
    # the same axes limits in every panel, so that the tank's motion shows in the earth frame
    boxes = [to_earth(corners, d[4]) if args.earth else corners for d in data]
    lo, hi = np.min([b.min(axis=0) for b in boxes], axis=0), np.max([b.max(axis=0) for b in boxes], axis=0)
    plt = plots.pyplot()
    fig = plt.figure(figsize=(4.2 * len(chosen), 4.4))
    for k, (row, (fluid, p, wall, p_wall, pose)) in enumerate(zip(chosen, data)):
        ax = fig.add_subplot(1, len(chosen), k + 1, projection="3d")
        box, f, w = corners, fluid, wall
        if args.earth:
            box, f, w = to_earth(corners, pose), to_earth(fluid, pose), to_earth(wall, pose)
        for a, b in pairs:
            ax.plot(*zip(box[a], box[b]), color="0.4", lw=0.8)
        if p_wall is not None:
            wet = p_wall > 0
            ax.scatter(w[wet, 0], w[wet, 1], w[wet, 2], c=p_wall[wet], cmap="viridis", vmin=0, vmax=p_max, s=2,
                       marker="s", alpha=0.35, linewidths=0)
        sc = ax.scatter(f[:, 0], f[:, 1], f[:, 2], c=p, cmap="viridis", vmin=0, vmax=p_max, s=3, linewidths=0)
        ax.set_title(f"t = {float(row['time']):.2f} s   surge {float(row['translation_x']) * 1000:+.0f} mm", fontsize=9)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_zlim(lo[2], hi[2])
        ax.set_box_aspect(hi - lo)
        ax.view_init(elev=18, azim=-62)
        ax.set_xlabel("x (m)", fontsize=7)
        ax.set_ylabel("y", fontsize=7)
        ax.set_zlabel("z", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.set_yticks([round(float(lo[1]), 2), round(float(hi[1]), 2)])
    fig.colorbar(sc, ax=fig.axes, shrink=0.6, extend="max", label="pressure (Pa)")
    frame = "earth frame" if args.earth else "tank frame"
    fig.suptitle(f"{os.path.basename(os.path.normpath(args.run))}: particles coloured by pressure ({frame}; "
                 "wet first wall layer faint)", fontsize=10)
    png = args.png or os.path.join(args.run, "fields.png")
    fig.savefig(png, dpi=110, bbox_inches="tight")
    print(f"plot_fields: wrote {png} ({', '.join(r['time'] for r in chosen)} s)")
    if args.probe_png:
        cmd = [sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot_probes.py"), args.run,
               "--png", args.probe_png] + (["--omega", str(args.omega)] if args.omega else [])
        subprocess.run(cmd, check=True)


main()

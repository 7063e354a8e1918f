#!/usr/bin/python3
"""A parameter sweep of mpslosh runs: the task list for a SLURM job array and the response curve.

  sweep.py make CASE.yaml SWEEP_DIR --omega-ratios FROM:TO:N
  sweep.py make CASE.yaml SWEEP_DIR --values OPTION V1,V2,...
      writes SWEEP_DIR/sweep.csv (task,case,option,value; one row per array task) and prints the
      number of tasks. --omega-ratios sets motion_omega to N values from FROM to TO times the
      tank's first natural frequency omega_1 = sqrt(g k tanh(k d)), k = pi / L, with L the tank
      side along the excitation (the width for sway or roll, else the length) and d the depth.
  sweep.py collect SWEEP_DIR [--probe P]
      reads every SWEEP_DIR/task_NNN (probes.csv, summary.json, case_resolved.yaml) and writes
      SWEEP_DIR/response.csv: per task the swept value, omega / omega_1, the number of complete
      excitation periods, the mean and the largest of their peak pressures after the first period
      (the first holds the impulsive start; all periods if only one), and "completed"; and
      SWEEP_DIR/response.png, the mean peak against omega / omega_1. With no complete period in a
      task (a short test run) its largest pressure stands in and periods is 0. SWEEP_DIR/peaks.csv
      has the peak of every complete period of every task (task, omega, period, window start,
      time and value of the peak). Exit status 1 if a task has no output.

Debian's /usr/bin/python3 with numpy, matplotlib and PyYAML (scripts/install-deps.sh).
"""
import argparse
import csv
import math
import os
import sys

import numpy as np
from mpslosh_py import plots
from mpslosh_py.metrics import period_peaks
from mpslosh_py.readers import excitation_omega, probe_table, read_resolved, read_summary, read_yaml
from mpslosh_py.theory import natural_frequency


def excited_side_and_depth(tank, fluid, motion):
    """The tank side along the excitation and the fluid depth (from fluid.depth or fluid.box)."""
    motion = motion or {}
    across = any(isinstance(motion.get(d), dict) and motion[d].get("amplitude", 0) for d in ("sway", "roll"))
    side = tank["width"] if across else tank["length"]
    depth = fluid["depth"] if "depth" in fluid else fluid["box"][5] - fluid["box"][2]
    return side, depth


def omega_1_of(config, g=None):
    side, depth = excited_side_and_depth(config["tank"], config["fluid"], config.get("motion"))
    return natural_frequency(1, side, depth, g if g is not None else config.get("gravity", 9.81))


def make(args):
    case = read_yaml(args.case)
    if args.omega_ratios:
        a, b, n = args.omega_ratios.split(":")
        n = int(n)
        omega_1 = omega_1_of(case)
        ratios = np.linspace(float(a), float(b), n) if n > 1 else np.array([float(a)])
        option, values = "motion_omega", [f"{r * omega_1:.6g}" for r in ratios]
    else:
        option, values = args.values[0].lstrip("-"), args.values[1].split(",")
    os.makedirs(args.sweep_dir, exist_ok=True)
    with open(os.path.join(args.sweep_dir, "sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["task", "case", "option", "value"])
        for i, v in enumerate(values):
            w.writerow([i, os.path.abspath(args.case), option, v])
    print(len(values))


def task_row(task_dir, option, value, probe):
    config = read_resolved(os.path.join(task_dir, "case_resolved.yaml"))
    summary = read_summary(task_dir)
    data = probe_table(task_dir)
    name = probe or list(data)[1]
    t, p = data["time"], data[name]
    omega = excitation_omega(config)
    omega_1 = omega_1_of(config)
    period_list = period_peaks(t, p, 2 * math.pi / omega)
    peaks = [q["peak"] for q in period_list]
    kept = peaks[1:] if len(peaks) > 1 else peaks
    mean_peak = float(np.mean(kept)) if kept else float(np.max(p))
    return {"value": value, "option": option, "omega_rad_s": omega, "omega_ratio": omega / omega_1,
            "probe": name, "periods": len(peaks), "peak_mean_pa": mean_peak,
            "peak_max_pa": float(max(kept)) if kept else float(np.max(p)),
            "simulated_time_s": summary["simulated_time"], "completed": summary["completed"],
            "period_peaks": period_list}


def collect(args):
    with open(os.path.join(args.sweep_dir, "sweep.csv")) as f:
        tasks = list(csv.DictReader(f))
    rows, missing = [], []
    for task in tasks:
        d = os.path.join(args.sweep_dir, f"task_{int(task['task']):03d}")
        if not os.path.isfile(os.path.join(d, "summary.json")):
            missing.append(d)
            continue
        rows.append(dict(task=int(task["task"]), **task_row(d, task["option"], task["value"], args.probe)))
    out_csv = os.path.join(args.sweep_dir, "response.csv")
    keys = ["task", "option", "value", "omega_rad_s", "omega_ratio", "probe", "periods", "peak_mean_pa", "peak_max_pa",
            "simulated_time_s", "completed"]
    with open(out_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.6g}" if isinstance(r[k], float) else r[k]) for k in keys})
    with open(os.path.join(args.sweep_dir, "peaks.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["task", "omega_rad_s", "omega_ratio", "period", "window_start_s", "peak_time_s", "peak_pa"])
        for r in rows:
            for k, q in enumerate(r["period_peaks"]):
                w.writerow([r["task"], f"{r['omega_rad_s']:.6g}", f"{r['omega_ratio']:.6g}", k + 1,
                            f"{q['window_s'][0]:.6g}", f"{q['time_s']:.6g}", f"{q['peak']:.6g}"])
    for r in rows:
        print(f"task {r['task']}: omega = {r['omega_rad_s']:.4g} rad/s ({r['omega_ratio']:.3f} omega_1), "
              f"{r['periods']} periods, mean peak {r['peak_mean_pa']:.1f} Pa, max {r['peak_max_pa']:.1f} Pa, "
              f"t = {r['simulated_time_s']:g} s, completed {r['completed']}")
    if rows:
        plots.response_curve([r["omega_ratio"] for r in rows], [r["peak_mean_pa"] for r in rows],
                             [r["peak_max_pa"] for r in rows], rows[0]["probe"],
                             f"response curve: {len(rows)} runs, {os.path.basename(os.path.abspath(args.sweep_dir))}",
                             os.path.join(args.sweep_dir, "response.png"))
    print(f"sweep.py: {len(rows)} of {len(tasks)} tasks in {out_csv}, peaks.csv" + (", response.png" if rows else ""))
    for d in missing:
        print(f"sweep.py: no output in {d}")
    return 1 if missing or not rows else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    m = sub.add_parser("make")
    m.add_argument("case")
    m.add_argument("sweep_dir")
    g = m.add_mutually_exclusive_group(required=True)
    g.add_argument("--omega-ratios", help="FROM:TO:N times omega_1")
    g.add_argument("--values", nargs=2, metavar=("OPTION", "LIST"), help="an mpslosh option and comma-separated values")
    c = sub.add_parser("collect")
    c.add_argument("sweep_dir")
    c.add_argument("--probe", help="probe column (default: the first)")
    args = parser.parse_args()
    if args.command == "make":
        make(args)
        return 0
    return collect(args)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""What the pressure solver's tolerance costs and what it buys: from one checkpoint, the same few
steps at each ksp_rtol, each run's pressure and velocity against a run at REFERENCE_RTOL (1e-12),
particle by particle (matched by id), with its KSP iterations and Pressure-stage time.

    benchmarks/ppe_tolerance.py CASE CHECKPOINT OUT_DIR [--steps-end T] [--rtols 1e-8 1e-7 ...]
        [--np 2] [--repeats 3] [--extra "-ppe_pc_hypre_boomeramg_coarsen_type PMIS"]

The difference after the window is the solve error itself plus what it did to the few steps
after it (the steps are the same: the step size depends on velocities that differ by less than
1e-6 m/s). Times are medians of --repeats interleaved runs: quote them from a quiet machine only.
Not a test: figures go to docs/performance.md, never into ctest.
"""
import argparse
import glob
import json
import os
import statistics
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
from mpslosh_py.launch import mpi_env, mpirun_command  # noqa: E402

REFERENCE_RTOL = "1e-12"


def run(args, rtol, out):
    command = mpirun_command(args.binary, args.np, [args.case, "-restart", args.checkpoint, "-time_end", str(args.steps_end),
                                                    "-output_dir", out, "-force", "-output_every", "0", "-log_view",
                                                    ":" + out + ".logview", "-ppe_ksp_rtol", rtol] + args.extra.split())
    with open(out + ".log", "w") as log:
        if subprocess.call(command, stdout=log, stderr=subprocess.STDOUT, env=mpi_env()) != 0:
            sys.exit(f"ppe_tolerance: the run at rtol {rtol} failed: see {out}.log")
    stage = None
    solves = applies = 0
    for line in open(out + ".logview"):
        words = line.split()
        if len(words) > 2 and words[1] == "Pressure:":
            stage = float(words[2])
        elif words[:1] == ["KSPSolve"] and not solves:
            solves = int(words[1])
        elif words[:1] == ["PCApply"] and not applies:
            applies = int(words[1])
    # PETSc's CG applies the preconditioner once an iteration and twice more a solve
    iterations = applies / solves - 2 if solves else float("nan")
    return stage, iterations


def fields(out):
    (path,) = glob.glob(os.path.join(out, "checkpoints", "checkpoint_*.h5"))
    with h5py.File(path, "r") as f:
        order = np.argsort(f["particles/id"][()])
        return {k: f["particles/" + k][()][order] for k in ("pressure", "velocity", "kind")}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case")
    p.add_argument("checkpoint")
    p.add_argument("out_dir")
    p.add_argument("--steps-end", type=float, required=True, help="end time of the window (s)")
    p.add_argument("--rtols", nargs="+", default=["1e-8", "1e-7", "1e-6", "1e-5", "1e-4"])
    p.add_argument("--np", type=int, default=2)
    p.add_argument("--repeats", type=int, default=1)
    p.add_argument("--extra", default="", help="options added to every run")
    p.add_argument("--binary", default=os.path.join(os.path.dirname(__file__), "..", "build", "mpslosh"))
    args = p.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    rtols = [REFERENCE_RTOL] + [r for r in args.rtols if r != REFERENCE_RTOL]
    timings = {r: [] for r in rtols}
    iterations = {}
    for repeat in range(args.repeats):
        for r in rtols:
            stage, its = run(args, r, os.path.join(args.out_dir, f"rtol_{r}_{repeat}"))
            timings[r].append(stage)
            iterations[r] = its
    reference = fields(os.path.join(args.out_dir, f"rtol_{REFERENCE_RTOL}_0"))
    scale = np.abs(reference["pressure"]).max()
    result = {"case": args.case, "checkpoint": args.checkpoint, "end": args.steps_end, "extra": args.extra,
              "largest_pressure_pa": float(scale), "rows": []}
    print(f"{os.path.basename(args.case)} from {os.path.basename(args.checkpoint)} to t = {args.steps_end} s, "
          f"{args.np} ranks {args.extra}; largest pressure {scale:.1f} Pa; medians of {args.repeats} runs")
    print(f"{'ksp_rtol':>9s} {'KSP its':>8s} {'Pressure (s)':>13s} {'max |dP| (Pa)':>14s} {'rms dP (Pa)':>12s} "
          f"{'max |du| (m/s)':>15s}")
    for r in rtols:
        run_fields = fields(os.path.join(args.out_dir, f"rtol_{r}_0"))
        dp = np.abs(run_fields["pressure"] - reference["pressure"])
        du = np.linalg.norm(run_fields["velocity"] - reference["velocity"], axis=1)
        row = {"ksp_rtol": float(r), "iterations": iterations[r], "pressure_stage_s": statistics.median(timings[r]),
               "max_dp_pa": float(dp.max()), "rms_dp_pa": float(np.sqrt((dp ** 2).mean())),
               "max_du_m_s": float(du.max())}
        result["rows"].append(row)
        print(f"{r:>9s} {row['iterations']:8.2f} {row['pressure_stage_s']:13.2f} {row['max_dp_pa']:14.3g} "
              f"{row['rms_dp_pa']:12.3g} {row['max_du_m_s']:15.3g}")
    with open(os.path.join(args.out_dir, "ppe_tolerance.json"), "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()

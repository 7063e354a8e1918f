#!/usr/bin/python3
"""Run time against error: sweep the settings that trade cost for accuracy on the validation cases,
and mark the Pareto front (the settings that no other setting beats in both run time and error).

usage: benchmarks/pareto.py [--suite quick|full|schemes] [--scheme default|paper|both]
                            [--cases hydrostatic,surge_linear,free_decay,spheric10] [--spacings 1,0.8]
                            [--ranks N] [--repeat R] [--out DIR] [--binary PATH]
                            [--png-prefix PREFIX] [--only NAME[,NAME]] [--cost wall|cpu] [--dry-run]

Each configuration runs build/mpslosh once per repeat (wall time: the median), then measures its
error against the case's reference:
  hydrostatic    still water (cases/hydrostatic_coarse.yaml): |mean P - rho g (d - z)| / rho g (d - z)
                 at probe P over 0.3-0.6 s (and the step-to-step alternation, reported beside it)
  surge_linear   small surge (cases/surge_linear_small_coarse.yaml): |forced amplitude at P / linear
                 theory - 1| (scripts/validate.py; the phase error is reported beside it)
  free_decay     free decay (cases/free_decay_coarse.yaml): the logarithmic decrement per period at P
                 (scripts/validate.py; the physical damping is two orders smaller, so it is the error)
  faltinsen      Faltinsen et al. 2000 (cases/surge_faltinsen2000_coarse.yaml): mean |crest error| of the wall
                 gauge's crests about the measured ones (scripts/validate.py; the RMS difference beside it)
  spheric10      SPHERIC Test 10 (cases/roll_spheric10_coarse.yaml): mean |impulse error| of Sensor-1
                 impacts 1-4 against the experiment (scripts/validate.py; the peak errors beside it)
Swept: the spacing l0, the Laplacian radius (mps.re_laplacian: 2.1, 3.1, 4.01 l0), the PPE tolerance
(-ppe_ksp_rtol) and the AMG operator (-ppe_amg_stencil wide; narrow is the default).
--suite schemes runs the paper's scheme (at its 4.01 l0) and the default (at its 2.1 l0) at the
spacings of --spacings, nothing else varied, so that the two schemes' fronts can be compared:
whether one reaches a given error at lower cost.
Cost: the median wall time, and the CPU time (user + system) of the run's processes, which
another job on the machine changes much less than the wall time; --cost picks the plots' axis.
--rescore measures the errors of the runs already made again (after a change of the metric).

Writes DIR/results.json and DIR/results.csv (one row per configuration: wall time, microseconds per
fluid particle-step, steps, KSP iterations, peak memory per rank, the stage breakdown, the error)
and one PNG per case (PREFIX<case>.png: error against wall time, the front joined). Not a test:
timings belong in docs/performance.md, never in ctest. Time on a quiet machine (run nothing else);
validation runs that shared the machine give upper bounds of run time.
"""
import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mpslosh_py import readers  # noqa: E402
from mpslosh_py.launch import mpi_env, mpirun_command  # noqa: E402

CASES = {
    "hydrostatic": {"file": "cases/hydrostatic_coarse.yaml", "end": 0.6, "spacing": 0.025},
    "surge_linear": {"file": "cases/surge_linear_small_coarse.yaml", "end": 10.0, "spacing": 0.025},
    "free_decay": {"file": "cases/free_decay_coarse.yaml", "end": 6.0, "spacing": 0.025},
    "faltinsen": {"file": "cases/surge_faltinsen2000_coarse.yaml", "end": 5.0, "spacing": 0.04},
    "spheric10": {"file": "cases/roll_spheric10_coarse.yaml", "end": 6.6, "spacing": 0.0155},
}

# The paper's scheme, the default until 958b864 (docs/performance.md's tables of earlier builds are of it)
PAPER = ["-mps_gradient", "conservative", "-mps_re_laplacian", "4.01", "-mps_surface_condition", "particles",
         "-mps_repulsion_radius", "0", "-mps_collision_distance", "0.5"]


# (name, extra options); the spacing factor multiplies the case's l0
def variants(suite, scheme="default", spacings=None):
    if scheme == "both":
        return variants(suite, "paper", spacings) + variants(suite, "default", spacings)
    if suite == "schemes":
        # 2/3 of l0 fits the 0.8 x 0.35 x 0.25 m tanks in whole layers (0.8 would leave 12.5 of water)
        return [(f"{scheme}_l0x{factor:g}", factor, PAPER if scheme == "paper" else [])
                for factor in (spacings or [1.0, 2.0 / 3.0])]
    radii = [("re4.01", ["-mps_re_laplacian", "4.01"]), ("re3.1", ["-mps_re_laplacian", "3.1"]),
             ("re2.1", ["-mps_re_laplacian", "2.1"])]
    solvers = [("rtol1e-8", ["-ppe_ksp_rtol", "1e-8"]), ("rtol1e-6", ["-ppe_ksp_rtol", "1e-6"]),
               ("wide", ["-ppe_amg_stencil", "wide"])]
    spacings = spacings or ([1.0] if suite == "quick" else [1.0, 0.8, 0.64])
    out = []
    for factor in spacings:
        for rname, ropt in radii:
            for sname, sopt in (solvers if suite == "full" or rname == "re4.01" else solvers[:1]):
                base = PAPER if scheme == "paper" else []
                prefix = "paper_" if scheme == "paper" else ""
                out.append((f"{prefix}l0x{factor:g}_{rname}_{sname}", factor, base + ropt + sopt))
    return out


def run_case(case, name, factor, options, ranks, out_dir, repeat, binary):
    spec = CASES[case]
    spacing = spec["spacing"] * factor
    run_dir = os.path.join(out_dir, f"{case}_{name}")
    cmd = mpirun_command(binary, ranks, [os.path.join(ROOT, spec["file"]), "-particles_spacing", repr(spacing),
                                         "-time_end", str(spec["end"]), "-output_every", "0", "-output_dir", run_dir,
                                         "-force"] + options, oversubscribe=True)
    walls, cpus = [], []
    for _ in range(repeat):
        start, cpu_start = time.monotonic(), children_cpu_s()
        with open(run_dir + ".log", "w") as log:
            status = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=mpi_env()).returncode
        walls.append(time.monotonic() - start)
        cpus.append(children_cpu_s() - cpu_start)
        if status != 0:
            return {"case": case, "name": name, "command": " ".join(cmd), "failed": f"exit status {status}"}
    summary = readers.read_summary(run_dir)
    fluid = summary["fluid_particles"]
    steps = summary["steps"]
    row = {"case": case, "name": name, "spacing_m": spacing, "options": " ".join(options), "command": " ".join(cmd),
           "wall_s": statistics.median(walls), "wall_runs_s": walls, "cpu_s": statistics.median(cpus),
           "cpu_runs_s": cpus, "steps": steps, "fluid": fluid,
           "us_per_fluid_step": 1e6 * statistics.median(walls) / (steps * fluid) if fluid and steps else None,
           "ksp_iterations_mean": summary.get("ksp_iterations_mean"),
           "peak_rss_mb_max_rank": summary.get("peak_rss_mb_max_rank"),
           "stages_s": summary.get("stage_seconds_max_rank")}
    row.update(error_of(case, run_dir))
    return row


def children_cpu_s():
    """User + system CPU seconds of the finished child processes (mpirun collects its ranks')."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def error_of(case, run_dir):
    if case == "hydrostatic":
        return hydrostatic_error(run_dir)
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "validate.py"), run_dir], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(run_dir, "validation.json")) as f:
        metrics = json.load(f)["metrics"]
    if case == "free_decay":
        decrement = metrics["P"].get("log_decrement")
        return {"error": decrement if decrement is not None else math.nan,
                "error_what": "log decrement per period at P (physical: about 0)",
                "first_period_error_rel": metrics["P"].get("first_period_error_rel")}
    if case == "faltinsen":
        ref = metrics["gauge_left_m"]["reference"]
        errors = [abs(c["relative_error"]) for c in ref["crests"] if c.get("relative_error") is not None]
        return {"error": sum(errors) / len(errors) if errors else math.nan,
                "error_what": "mean |crest error| at the wall gauge",
                "crest_errors": [c.get("relative_error") for c in ref["crests"]],
                "rms_difference_m": ref.get("rms_difference")}
    if case == "surge_linear":
        ref = metrics["P"]["reference"]
        return {"error": abs(ref["amplitude_error_rel"]), "error_what": "|amplitude at P / theory - 1|",
                "phase_error_deg": ref["phase_error_deg"]}
    # the impulse of each impact, not its single largest sample, which moves by a factor of 2 with
    # round-off at the coarse spacing (tests/data/roll_spheric10_coarse_impact.json)
    impacts = metrics["Sensor1"]["reference"]["impacts"]
    errors = [abs(i["impulse_error_rel"]) for i in impacts[:4] if i.get("impulse_error_rel") is not None]
    peaks = [abs(i["peak_error_rel"]) for i in impacts[:4] if i.get("peak_error_rel") is not None]
    return {"error": sum(errors) / len(errors) if errors else math.nan,
            "error_what": "mean |impulse error| of impacts 1-4",
            "impulse_errors": [i.get("impulse_error_rel") for i in impacts[:4]],
            "peak_error_mean": sum(peaks) / len(peaks) if peaks else math.nan,
            "impact_errors": [i.get("peak_error_rel") for i in impacts[:4]],
            "impact_time_errors_s": [i.get("time_error_s") for i in impacts[:4]],
            # against the experiment less the sensor's dry reading before each impact (validate.py)
            "impulse_errors_offset_corrected": [i.get("impulse_error_rel_offset_corrected") for i in impacts[:4]],
            "error_offset_corrected": statistics.fmean(abs(i["impulse_error_rel_offset_corrected"]) for i in impacts[:4])
            if impacts else math.nan}


def hydrostatic_error(run_dir):
    import numpy as np
    config = readers.read_resolved(os.path.join(run_dir, "case_resolved.yaml"))
    data = readers.probe_table(run_dir)
    t, p = np.asarray(data["time"]), np.asarray(data["P"])
    depth, z = config["fluid"]["box"][5], config["probes"]["P"][2]
    expected = config["fluid"]["density"] * config["gravity"] * (depth - z)
    window = (t >= 0.3) & (t <= 0.6)
    alternation = p[1:-1] - 0.5 * (p[:-2] + p[2:])
    return {"error": abs(float(np.mean(p[window])) / expected - 1), "error_what": "|mean P(0.3-0.6 s) / rho g (d - z) - 1|",
            "alternation_rms_pa": float(np.sqrt(np.mean(alternation[window[1:-1]] ** 2)))}


def pareto_front(rows, cost="wall_s"):
    """Rows that no other row beats in both cost and error, cheapest first."""
    ok = [r for r in rows if "failed" not in r and r.get(cost) is not None and r.get("error") is not None
          and not math.isnan(r["error"])]
    ok.sort(key=lambda r: (r[cost], r["error"]))
    front, best = [], math.inf
    for r in ok:
        if r["error"] < best:
            front.append(r)
            best = r["error"]
    return front


def scheme_of(row):
    return "paper's scheme" if row["name"].startswith("paper_") else "default scheme"


def plot(case, rows, png, cost="wall_s"):
    """Error against cost, one colour per scheme, each scheme's front joined, and the front of all dashed."""
    from mpslosh_py.plots import pyplot
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ok = [r for r in rows if "failed" not in r and r.get(cost) is not None]
    for scheme, colour in (("default scheme", "tab:blue"), ("paper's scheme", "tab:orange")):
        mine = [r for r in ok if scheme_of(r) == scheme]
        if not mine:
            continue
        ax.scatter([r[cost] for r in mine], [100 * r["error"] for r in mine], color=colour, label=scheme)
        front = pareto_front(mine, cost)
        ax.plot([r[cost] for r in front], [100 * r["error"] for r in front], color=colour)
    for r in ok:
        ax.annotate(r["name"], (r[cost], 100 * r["error"]), fontsize=7, xytext=(3, 3), textcoords="offset points")
    front = pareto_front(ok, cost)
    ax.plot([r[cost] for r in front], [100 * r["error"] for r in front], "k--", lw=0.8, label="Pareto front")
    ax.set_xscale("log")
    ax.set_xlabel("CPU time of the run (s)" if cost == "cpu_s" else "wall time (s)")
    ax.set_ylabel(f"error (%): {ok[0]['error_what']}" if ok else "error (%)")
    ax.set_title(f"{case}: run time against error")
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--suite", choices=["quick", "full", "schemes"], default="quick")
    parser.add_argument("--scheme", choices=["default", "paper", "both"], default="default",
                        help="the default (improved) scheme, the paper's, or both, in the sweep")
    parser.add_argument("--spacings", default=None, help="factors of the case's l0, e.g. 1,0.8 (default: the suite's)")
    parser.add_argument("--cost", choices=["wall", "cpu"], default="wall", help="the plots' cost axis")
    parser.add_argument("--cases", default="hydrostatic,surge_linear,spheric10")
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--out", default=os.path.join(ROOT, "runs", "pareto"))
    parser.add_argument("--png-prefix", default=None, help="default: OUT/pareto_")
    parser.add_argument("--only", default=None, help="comma-separated configuration names")
    parser.add_argument("--binary", default=os.path.join(ROOT, "build", "mpslosh"))
    parser.add_argument("--dry-run", action="store_true", help="list the configurations only")
    parser.add_argument("--rescore", action="store_true",
                        help="measure the errors of the runs in OUT/results.json again (no new runs)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    prefix = args.png_prefix or os.path.join(args.out, "pareto_")
    spacings = [float(f) for f in args.spacings.split(",")] if args.spacings else None
    configs = variants(args.suite, args.scheme, spacings)
    cost = "cpu_s" if args.cost == "cpu" else "wall_s"
    if args.only:
        keep = set(args.only.split(","))
        configs = [c for c in configs if c[0] in keep]
    results_path = os.path.join(args.out, "results.json")
    rows = json.load(open(results_path)) if os.path.exists(results_path) else []
    if args.rescore:
        for r in rows:
            if "failed" not in r:
                r.update(error_of(r["case"], os.path.join(args.out, f"{r['case']}_{r['name']}")))
        with open(results_path, "w") as f:
            json.dump(rows, f, indent=1)
    done = {(r["case"], r["name"]) for r in rows if "failed" not in r}
    for case in args.cases.split(","):
        for name, factor, options in configs:
            if args.dry_run:
                print(case, name, " ".join(options))
                continue
            if (case, name) in done:
                continue
            row = run_case(case, name, factor, options, args.ranks, args.out, args.repeat, args.binary)
            rows = [r for r in rows if (r["case"], r["name"]) != (case, name)] + [row]
            with open(results_path, "w") as f:  # after every run: an interrupted sweep resumes
                json.dump(rows, f, indent=1)
            print(f"{case:13s} {name:28s} " + (row.get("failed") or
                  f"{row['wall_s']:8.1f} s (CPU {row['cpu_s']:8.1f} s)  {row['us_per_fluid_step'] or 0:7.1f} us/p-step  error {100 * row['error']:6.2f} %"),
                  flush=True)
    if args.dry_run:
        return
    write_csv(rows, os.path.join(args.out, "results.csv"))
    for case in {r["case"] for r in rows}:
        plot(case, [r for r in rows if r["case"] == case], f"{prefix}{case}.png", cost)
        front = pareto_front([r for r in rows if r["case"] == case], cost)
        print(f"{case}: Pareto front: " + ", ".join(f"{r['name']} ({r[cost]:.0f} s, {100 * r['error']:.1f} %)" for r in front))


def write_csv(rows, path):
    columns = ["case", "name", "spacing_m", "options", "wall_s", "cpu_s", "steps", "fluid", "us_per_fluid_step",
               "ksp_iterations_mean", "peak_rss_mb_max_rank", "error", "error_what"]
    with open(path, "w") as f:
        f.write(",".join(columns) + ",Pressure_s,Neighbors_s\n")
        for r in rows:
            if "failed" in r:
                continue
            stages = r.get("stages_s") or {}
            f.write(",".join(str(r.get(c, "")) for c in columns) +
                    f",{stages.get('Pressure', '')},{stages.get('Neighbors', '')}\n")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Convergence study of one case: errors against l0 (or dt, or the Courant number), observed orders.

  benchmarks/convergence.py CASE.yaml --spacings 0.025,0.0125,0.00625 [options]
  benchmarks/convergence.py CASE.yaml --dts 2e-3,1e-3,5e-4 [--spacing L0] [options]
  benchmarks/convergence.py CASE.yaml --courants 0.2,0.1 [options]

Runs the case once per value (with --replicates N, N times, the PPE's relative tolerance
multiplied by 1, 0.9, 0.8, ...: runs that differ in round-off only), validates each run with
scripts/validate.py, reads its metrics through scripts/mpslosh_py (convergence.run_metrics:
signed errors against the family's reference) and writes, into --out (default
runs/convergence/CASE_PARAM):
  convergence.md    one row per value: median error of every metric (with the 90 % interval of
                    the replicates), then for l0 the observed order p of |error| ~ l0^p (least
                    squares over all spacings and between neighbours), whether |error| falls at
                    every refinement, and Roache's reference-free order from the finest three;
                    for dt and Courant the largest difference from the finest run's value;
  convergence.json  the same figures;
  convergence.png   |error| against the parameter on log-log axes, slopes 1 and 2 for scale.
With --docs DIR the three files are copied to DIR/CASE_PARAM.{md,json,png}.

With --tau-is-dt a dt study sets mps.density_time_scale = time.dt and mps.collision_relaxation
step in every run: the model in which dt was also a model parameter, to compare with.
With --scale-dt R a refinement sets time.dt = R l0 at every spacing, so that dt / tau (tau in
l0 / sqrt(g d)) stays the same. A finished run (summary.json with completed true) is reused: a study interrupted is resumed by
running the same command again. --options passes more case options to every run (one string).
Runs go through mpirun -np --np (default 2; --oversubscribe beyond the cores). Wall times are
those of a machine that may have been shared: upper bounds.

Debian's /usr/bin/python3 with numpy and matplotlib (scripts/install-deps.sh).
"""
import argparse
import json
import math
import os
import shlex
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from mpslosh_py import convergence as cv  # noqa: E402
from mpslosh_py import plots  # noqa: E402
from mpslosh_py.launch import mpi_env, mpirun_command  # noqa: E402
from mpslosh_py.readers import read_summary  # noqa: E402

PARAMETERS = {"spacings": ("l0", "particles_spacing", "l0 (m)"),
              "dts": ("dt", "time_dt", "time.dt (s)"),
              "courants": ("courant", "time_courant", "time.courant")}


def parse_values(text):
    return [float(v) for v in text.split(",") if v.strip()]


def finished(run):
    try:
        return bool(read_summary(run).get("completed"))
    except (OSError, ValueError):
        return False


def run_once(args, run, option, value, replicate):
    """One run into the folder run (reused when it finished), then scripts/validate.py."""
    if not finished(run):
        env = mpi_env()
        cmd = mpirun_command(args.executable, args.np, [args.case, "-output_dir", run, "-force", f"-{option}", repr(value),
                                                        *shlex.split(args.options)])
        if replicate > 0:
            cmd += ["-ppe_ksp_rtol", repr(args.rtol * (1 - 0.1 * replicate))]
        if args.spacing and option != "particles_spacing":
            cmd += ["-particles_spacing", repr(args.spacing)]
        if args.scale_dt and option == "particles_spacing":
            cmd += ["-time_dt", repr(args.scale_dt * value)]
        if args.tau_is_dt and option == "time_dt":
            cmd += ["-mps_density_time_scale", repr(value), "-mps_collision_relaxation", "step"]
        print("convergence.py: " + " ".join(shlex.quote(c) for c in cmd), flush=True)
        os.makedirs(run, exist_ok=True)
        with open(run + ".log", "w") as log:
            status = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
        if status != 0 or not finished(run):
            tail = open(run + ".log").read().strip().splitlines()[-1:] or ["(no output)"]
            print(f"convergence.py: {run} failed (status {status}): {tail[0]}", flush=True)
            return None
    if not os.path.exists(os.path.join(run, "validation.json")):
        subprocess.call([sys.executable, os.path.join(ROOT, "scripts", "validate.py"), run,
                         "--json", os.path.join(run, "validation.json"), "--png", os.path.join(run, "validation.png")],
                        stdout=subprocess.DEVNULL)
    family, values, summary = cv.run_metrics(run)
    values.update({f"energy.{k}": v for k, v in cv.energy_terms(run).items()})
    return family, values, summary


def fmt(v, metric):
    if v is None:
        return "-"
    if metric.endswith("_s") or metric.endswith("_deg") or cv.is_value(metric) or metric.endswith("_m") \
            or metric.endswith("decrement"):
        return f"{v:+.4g}"
    return f"{100 * v:+.2f} %"


def middle(replicates, of):
    """The middle of a summary figure over the replicates (the upper one of an even count)."""
    return sorted(of(summary) for _, _, summary in replicates)[len(replicates) // 2]


def study_table(label, values, rows, metric_names, parameter):
    """The markdown table and the figures (a dict) of a study."""
    lines = [f"| {label} | runs | fluid | steps (median) | wall s (median) | collisions / particle-step | "
             + " | ".join(metric_names) + " |", "|" + "---|" * (6 + len(metric_names))]
    figures = {"parameter": parameter, "values": values, "metrics": {}}
    for v, reps in zip(values, rows):
        ok = [r for r in reps if r is not None]
        if not ok:
            lines.append(f"| {v:g} | 0 | - | - | - | - | " + " | ".join("-" for _ in metric_names) + " |")
            continue
        steps = middle(ok, lambda s: s["steps"])
        wall = middle(ok, lambda s: s["wall_time_s"])
        coll = middle(ok, lambda s: s["collisions"] / max(1, s["fluid_particles"] * s["steps"]))
        cells = []
        for m in metric_names:
            med, lo, hi = cv.median_and_interval([vals.get(m) for _, vals, _ in ok])
            figures["metrics"].setdefault(m, []).append({"value": v, "median": med, "low": lo, "high": hi,
                                                          "replicates": len(ok)})
            cell = fmt(med, m)
            if len(ok) > 1 and med is not None:
                cell += f" [{fmt(lo, m)}, {fmt(hi, m)}]"
            cells.append(cell)
        lines.append(f"| {v:g} | {len(ok)} | {ok[0][2]['fluid_particles']} | {steps} | {wall:.0f} | {coll:.2e} | "
                     + " | ".join(cells) + " |")
    return lines, figures


def order_lines(figures):
    """The observed orders of a refinement study (coarsest first)."""
    lines = ["", "| metric | p (least squares) | p between neighbours | falls at every refinement | "
             "p without reference (finest three) | extrapolated to l0 = 0 with it |", "|---|---|---|---|---|---|"]
    for m, pts in figures["metrics"].items():
        if cv.is_value(m):  # no reference: Roache's order only
            h = [p["value"] for p in pts]
            p_self = cv.self_convergence_order(h, [p["median"] for p in pts])
            f_ext = cv.richardson_extrapolation(h, [p["median"] for p in pts], p_self)
            figures.setdefault("orders", {})[m] = {"without_reference": p_self, "extrapolated": f_ext}
            lines.append(f"| {m} (value) | - | - | - | {'-' if p_self is None else f'{p_self:.2f}'} | "
                         f"{fmt(f_ext, m)} |")
            continue
        h = [p["value"] for p in pts]
        e = [p["median"] for p in pts]
        p_all = cv.observed_order(h, e)
        p_pairs = cv.successive_orders(h, e)
        p_self = cv.self_convergence_order(h, e)
        mono = cv.falls_monotonically(h, e)
        f_ext = cv.richardson_extrapolation(h, e, p_self)
        figures.setdefault("orders", {})[m] = {"least_squares": p_all, "neighbours": p_pairs,
                                               "monotone": mono, "without_reference": p_self, "extrapolated": f_ext}
        lines.append(f"| {m} | {'-' if p_all is None else f'{p_all:.2f}'} | "
                     + ", ".join("-" if p is None else f"{p:.2f}" for p in p_pairs)
                     + f" | {'yes' if mono else 'no'} | {'-' if p_self is None else f'{p_self:.2f}'} | "
                     + f"{fmt(f_ext, m)} |")
    return lines


def is_relative_error(metric):
    """An error that is a fraction of its reference (fmt prints it in %)."""
    return not (metric.endswith("_s") or metric.endswith("_deg") or cv.is_value(metric) or metric.endswith("_m")
                or metric.endswith("decrement"))


def spread_lines(figures):
    """A dt or Courant study: each metric's largest difference from the finest run's value, relative
    to that value (a value), or in % of the reference (an error that is a fraction of it)."""
    lines = ["", "| metric | finest run's value | largest difference from it | relative (value: of it; "
             "error in %: of the reference) |", "|---|---|---|---|"]
    for m, pts in figures["metrics"].items():
        finest = min(pts, key=lambda p: p["value"])["median"]
        others = [p["median"] for p in pts if p["median"] is not None]
        if finest is None or len(others) < 2:
            continue
        diff = max(abs(o - finest) for o in others)
        if is_relative_error(m):
            rel = diff
        elif cv.is_value(m):
            rel = diff / abs(finest) if finest else None
        else:
            rel = None
        figures.setdefault("spread", {})[m] = {"finest": finest, "largest_difference": diff, "relative": rel}
        lines.append(f"| {m} | {fmt(finest, m)} | {fmt(diff, m).lstrip('+')} | "
                     f"{'-' if rel is None else f'{100 * rel:.2f} %'} |")
    return lines


def plot_spread(figures, label, title, png):
    """A dt or Courant study: each metric against the parameter, as a difference from the finest
    run's value (in % of it for a value, in percentage points for an error in %), with the
    replicates' 90 % interval, and the band of +-3 %."""
    plt = plots.pyplot()
    fig, ax = plt.subplots(figsize=(7, 5))
    for m, pts in figures["metrics"].items():
        if m.startswith("energy.") and m not in ("energy.collisions", "energy.pressure", "energy.viscosity"):
            continue
        finest = min(pts, key=lambda p: p["value"])["median"]
        if finest is None or finest == 0 or not (is_relative_error(m) or cv.is_value(m)):
            continue
        scale = 100.0 if is_relative_error(m) else 100.0 / abs(finest)
        keep = [p for p in pts if p["median"] is not None]
        x = [p["value"] for p in keep]
        y = [(p["median"] - finest) * scale for p in keep]
        lo = [(p["median"] - p["low"]) * scale if p["low"] is not None else 0 for p in keep]
        hi = [(p["high"] - p["median"]) * scale if p["high"] is not None else 0 for p in keep]
        ax.errorbar(x, y, yerr=[lo, hi], fmt="o-", capsize=3, label=m)
    ax.axhspan(-3, 3, color="0.9", zorder=0, label="+-3 %")
    ax.set_xscale("log")
    save(plt, fig, ax, label, "difference from the finest run (% of it; errors in %: points)", title, png)


def plot(figures, label, title, png):
    plt = plots.pyplot()
    fig, ax = plt.subplots(figsize=(7, 5))
    for m, pts in figures["metrics"].items():
        if cv.is_value(m):  # no reference: its change from the finest run's value
            done = [p for p in pts if p["median"] is not None]
            finest = min(done, key=lambda p: p["value"]) if done else None
            coarser = [p for p in done if finest and p is not finest and p["median"] != finest["median"]]
            if len(coarser) >= 2:
                ax.loglog([p["value"] for p in coarser], [abs(p["median"] - finest["median"]) for p in coarser], "s--",
                          label=f"{m}: change from the finest")
            continue
        keep = [p for p in pts if p["median"] not in (None, 0)]
        h = [p["value"] for p in keep]
        e = [abs(p["median"]) for p in keep]
        # the replicates' 90 % interval of |error|, where they have more than one
        span = [sorted(abs(v) for v in (p["low"], p["high"], p["median"]) if v is not None) for p in keep]
        if len(h) >= 2:
            ax.errorbar(h, e, yerr=[[a - s[0] for a, s in zip(e, span)], [s[-1] - a for a, s in zip(e, span)]],
                        fmt="o-", capsize=3, label=m)
            ax.set_xscale("log")
            ax.set_yscale("log")
    values = figures["values"]
    if len(values) >= 2:
        h0, h1 = max(values), min(values)
        ref = ax.get_ylim()[1] / 3
        for p, style in ((1, "k--"), (2, "k:")):
            ax.loglog([h0, h1], [ref, ref * (h1 / h0) ** p], style, label=f"slope {p}")
    save(plt, fig, ax, label, "|error| (relative, or s, deg, m)", title, png)


def save(plt, fig, ax, xlabel, ylabel, title, png):
    """Labels, grid and legend of a study's plot, written to png."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    group = ap.add_mutually_exclusive_group(required=True)
    for name in PARAMETERS:
        group.add_argument(f"--{name}", type=parse_values)
    ap.add_argument("--spacing", type=float, help="l0 of a dt or Courant study (default: the case's)")
    ap.add_argument("--scale-dt", type=float, default=None, metavar="DT_OVER_L0",
                    help="a refinement at a constant dt / l0: time.dt = this times l0 (s/m)")
    ap.add_argument("--tau-is-dt", action="store_true",
                    help="a dt study with tau = time.dt and Lee et al.'s whole collision exchange a step "
                         "(the model before 2026-12-22), for comparison")
    ap.add_argument("--replicates", type=int, default=1)
    ap.add_argument("--rtol", type=float, default=1e-8, help="the PPE tolerance replicates scale")
    ap.add_argument("--options", default="", help="more case options for every run, one string")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--out", default=None)
    ap.add_argument("--docs", default=None, help="a folder to copy the table, figures and plot into")
    ap.add_argument("--executable", default=os.path.join(ROOT, "build", "mpslosh"))
    args = ap.parse_args()
    if not os.path.exists(args.case):
        raise SystemExit(f"convergence.py: no case file {args.case}")
    kind = next(k for k in PARAMETERS if getattr(args, k))
    short, option, label = PARAMETERS[kind]
    values = sorted(getattr(args, kind), reverse=True)
    case_name = os.path.splitext(os.path.basename(args.case))[0]
    out = os.path.abspath(args.out or os.path.join(ROOT, "runs", "convergence", f"{case_name}_{short}"))
    os.makedirs(out, exist_ok=True)
    rows = []
    for v in values:
        reps = [run_once(args, os.path.join(out, f"{short}_{v:g}_r{k}"), option, v, k) for k in range(args.replicates)]
        rows.append(reps)
    ok = [r for reps in rows for r in reps if r is not None]
    if not ok:
        raise SystemExit("convergence.py: no run finished")
    family = ok[0][0]
    names = list(dict.fromkeys(m for _, vals, _ in ok for m in vals))
    table, figures = study_table(label, values, rows, names, short)
    figures.update(case=case_name, family=family, reference=cv.REFERENCES.get(family, "-"), options=args.options,
                   command=" ".join(shlex.quote(a) for a in sys.argv))
    extra = order_lines(figures) if kind == "spacings" else spread_lines(figures)
    head = [f"# {case_name}: errors against {label}", "",
            f"Reference: {figures['reference']}. Command: `{figures['command']}`.", ""]
    with open(os.path.join(out, "convergence.md"), "w") as f:
        f.write("\n".join(head + table + extra) + "\n")
    with open(os.path.join(out, "convergence.json"), "w") as f:
        json.dump(figures, f, indent=1)
    title = f"{case_name} {args.options}{' (tau = dt)' if args.tau_is_dt else ''}".strip()
    (plot if kind == "spacings" else plot_spread)(figures, label, title, os.path.join(out, "convergence.png"))
    print("\n".join(table + extra))
    if args.docs:
        os.makedirs(args.docs, exist_ok=True)
        for ext in ("md", "json", "png"):
            shutil.copy(os.path.join(out, f"convergence.{ext}"), os.path.join(args.docs, f"{case_name}_{short}.{ext}"))
    failed = sum(1 for reps in rows for r in reps if r is None)
    if failed:
        print(f"convergence.py: {failed} run(s) failed; see the .log beside each run folder")
        sys.exit(1)


if __name__ == "__main__":
    main()

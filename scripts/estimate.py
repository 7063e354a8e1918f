#!/usr/bin/python3
"""What to ask the scheduler for: particle counts, steps, memory, wall time and output of a case.

usage: scripts/estimate.py CASE.yaml [-section_key value ...] [--ranks N [N ...]] [--max-time H]
       scripts/estimate.py CASE.yaml --counts-json        (the particle counts only, as JSON)
       scripts/estimate.py CASE.yaml --ranks 2 16 --json  (the prediction per rank count, summary.json's names)
       scripts/estimate.py --calibrate RUN_DIR [RUN_DIR ...] > figures.txt   (fit the figures from runs)
       scripts/estimate.py CASE.yaml --figures figures.txt ...   (estimate with those figures)
       scripts/estimate.py --check RUN_DIR [RUN_DIR ...]   (predicted against measured for runs)

Reads the case as mpslosh does (the YAML file, then `-section_key value` overrides, defaults for
what is missing), counts the particles the way src/motion/tank_lattice.cpp lays them out, and for
each rank count prints the memory per rank, the wall time per step and for the run, the output
volume and the #SBATCH lines to use. Debian's /usr/bin/python3 with PyYAML (python3-yaml).

The model (figures in MEASURED, with where and how they were measured):
  work        W = fluid + 0.5 wall (first layer; dummies 0): the cost model of mpslosh's partitioner.
  1 rank      t_step = c(N) W, with c(N) = c_ref (W / W_ref)^beta microseconds per work unit and step,
              fitted to 1-rank runs of different size (the PPE's AMG grows slowly with the size).
  P ranks     t_step(P) = c(N) W / P * imbalance * (1 + alpha * ghosts / owned): the halo exchange and
              the ghosts' share of the neighbour search and PPE rows grow with the surface of each
              rank's part; alpha is fitted to a 2-rank run against the 1-rank run of the same case.
              ghosts per rank: the lattice box cut into px * py * pz blocks (the factorisation of P
              with the least cut area, as METIS does on the cell grid), each block widened by one
              halo cell (re_laplacian + skin, rounded up to whole cells of the box) on every cut side,
              times ghost_factor (METIS's cuts are not planes: measured ghosts over the blocks' on 2 ranks).
  memory      peak RSS of the fullest rank = base + bytes_per_fluid * fluid/P + bytes_per_other *
              ((wall + dummy)/P + ghosts), times the imbalance; fitted to 1-rank runs of different
              fluid fractions (a fluid particle carries a PPE row of about 270 entries and its share
              of the AMG hierarchy, a wall or dummy particle or a ghost mostly its neighbour lists).
  output      bytes per fluid particle per field output (all fields) and per particle per checkpoint
              (both from file sizes of a run).
Beyond 2 ranks nothing here is measured: the scaling is the model's, with the machine's per-core
speed. A cluster core, its network and its file system differ: check with a short run (the
progress line and summary.json's us_per_particle_step and peak_rss_mb_max_rank) before a long one.
"""
import argparse
import glob
import json
import math
import os
import sys

from mpslosh_py import readers
from mpslosh_py.readers import read_summary

# ------------------------------------------------------------------ the lattice, as in src/motion


def wall_layers(re_gradient, re_laplacian):
    """Particle layers of the wall (first layer plus dummies): TankLattice::layersFor.
    The one place to change when src/motion/tank_lattice.cpp changes (tests/python/check_estimate_counts.py
    compares these counts with the executable's)."""
    return 1 + math.floor(max(re_gradient, re_laplacian))


# Axes along which the interior lattice is centred in the tank (the side misfit shared between the
# two walls, TankLattice::coordinate); along z the fluid stands on the floor.
CENTRED_AXES = (0, 1)


def resolved_axes(o):
    """Axes the lattice lays out with walls (src/core/dimensions.hpp): x, y and z; in a 2D run
    (tank.dimensions 2) x and z, with one point and no wall layer along y."""
    return (0, 2) if int(float(o["tank_dimensions"])) == 2 else (0, 1, 2)

# Copies of the key table's defaults (src/config/case_key.cpp) that the estimate needs; ctest
# estimate-defaults checks them against `mpslosh -print_case_keys json`.
DEFAULTS = {
    "tank_dimensions": 3, "fluid_density": 1000.0, "particles_skin": 0.5, "time_courant": 0.2,
    "mps_re_gradient": 2.1, "mps_re_laplacian": 2.1,
    "output_every": 0.0, "output_checkpoint_every": 0.0, "output_checkpoint_keep": 2, "output_probe_every": 0.0,
    "output_frame": "earth",
}

# output.frame earth adds to every field output the positions and velocities moved by the pose,
# 2 x 3 doubles a fluid particle, and the wall layer's positions, 3 doubles a wall particle
# (src/output/field_writer.cpp): bytes as written, not a fit
EARTH_FRAME_BYTES_PER_FLUID, EARTH_FRAME_BYTES_PER_WALL = 48, 24

# ------------------------------------------------------------------ measured figures

# The fits were measured with the paper's scheme (the Laplacian at 4.01 l0, the default until
# 958b864): for the default scheme at 2.1 l0, whose rows hold about 32 entries instead of 256,
# they are upper bounds (docs/performance.md: 2.3 times less time and memory per step).
MEASURED = {
    # `estimate.py --calibrate` of the runs below (docs/cluster.md has the commands):
    # sway_kanglee_coarse.yaml at l0 = 0.05, 0.025, 0.0125 m on 1 rank (l0 = 0.0125 m twice) for the
    # time and memory fits, the l0 = 0.025 and 0.0125 m cases on 2 ranks for alpha.
    "machine": "the project's 2-core, 24 GiB development VM while other runs shared its cores "
               "(load average 4-7: the times are upper bounds)",
    "commit": "b452371",
    "c_ref_us": 40.85, "w_ref": 10014, "beta": 0.22,
    "alpha": 3.09, "imbalance": 1.03, "ghost_factor": 1.12,
    "base_mb": 38.8, "bytes_per_fluid": 7906, "bytes_per_other": 2802,
    "field_bytes_per_fluid": 80.2, "checkpoint_bytes_per_particle": 65.2,
}


def flatten(tree, prefix=""):
    out = {}
    for key, value in tree.items():
        name = f"{prefix}_{key}" if prefix else str(key)
        if isinstance(value, dict):
            out.update(flatten(value, name))
        else:
            out[name] = value
    return out


def parse_value(text):
    if "," in text:
        return [parse_value(t) for t in text.split(",")]
    try:
        return float(text)
    except ValueError:
        return text


def read_case(path, overrides):
    options = flatten(readers.read_yaml(path))
    i = 0
    while i < len(overrides):  # -key value, or a flag without value (-log_view)
        key = overrides[i]
        if not key.startswith("-"):
            raise SystemExit(f"estimate.py: expected -section_key value, got {key}")
        has_value = i + 1 < len(overrides) and (not overrides[i + 1].startswith("-") or _is_number(overrides[i + 1]))
        options[key[1:]] = parse_value(overrides[i + 1]) if has_value else "true"
        i += 2 if has_value else 1
    for key, value in DEFAULTS.items():
        options.setdefault(key, value)
    options["case_name"] = os.path.splitext(os.path.basename(path))[0]
    return options


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def fluid_box(o):
    side = [float(o["tank_length"]), float(o["tank_width"]), float(o["tank_height"])]
    if "fluid_box" in o:
        b = [float(v) for v in o["fluid_box"]]
        return side, b[:3], b[3:]
    return side, [0.0, 0.0, 0.0], [side[0], side[1], float(o["fluid_depth"])]


def count_particles(o):
    """Fluid, first-layer wall and dummy particles of TankLattice::forEachParticle."""
    l0 = float(o["particles_spacing"])
    side, lo, hi = fluid_box(o)
    layers = wall_layers(float(o["mps_re_gradient"]), float(o["mps_re_laplacian"]))
    axes = resolved_axes(o)
    interior = [max(1, math.floor(s / l0 + 1e-6)) if d in axes else 1 for d, s in enumerate(side)]
    shell = [1 if d in axes else 0 for d in range(3)]  # wall layers a side, in units of layers
    eps, h = 1e-9 * l0, 0.5 * l0
    fluid_per_axis = []
    for d in range(3):
        if d not in axes:
            fluid_per_axis.append(1)
            continue
        offset = 0.5 * (side[d] - interior[d] * l0) if d in CENTRED_AXES else 0.0
        n = 0
        for i in range(interior[d]):
            p = offset + (i + 0.5) * l0
            if p - h >= lo[d] - eps and p + h <= hi[d] + eps:
                n += 1
        fluid_per_axis.append(n)
    prod = lambda v: v[0] * v[1] * v[2]  # noqa: E731
    first = [n + 2 * shell[d] for d, n in enumerate(interior)]
    box = [n + 2 * layers * shell[d] for d, n in enumerate(interior)]
    wall = prod(first) - prod(interior)
    dummy = prod(box) - prod(first)
    return {"fluid": prod(fluid_per_axis), "wall": wall, "dummy": dummy, "layers": layers,
            "interior": interior, "box": box}


# ------------------------------------------------------------------ the model


def steps_of(o):
    return math.ceil(float(o["time_end"]) / float(o["time_dt"]) - 1e-9)


def halo_cells(o, counts):
    """Halo width in l0 along each axis: one cell of the box, at least re_laplacian + skin wide."""
    min_width = float(o["mps_re_laplacian"]) + float(o["particles_skin"])
    return [b / max(1, math.floor(b / min_width)) for b in counts["box"]]


def ghosts_per_rank(o, counts, ranks):
    """Ghost particles of the busiest rank: blocks px * py * pz with the least cut area."""
    if ranks == 1:
        return 0.0, (1, 1, 1)
    box = counts["box"]
    width = halo_cells(o, counts)
    density = (counts["fluid"] + counts["wall"] + counts["dummy"]) / (box[0] * box[1] * box[2])
    best = None
    for px in range(1, ranks + 1):
        if ranks % px:
            continue
        for py in range(1, ranks // px + 1):
            if (ranks // px) % py or (py > 1 and box[1] == 1):  # a 2D run is not cut along y
                continue
            pz = ranks // px // py
            p = (px, py, pz)
            a = [box[d] / p[d] for d in range(3)]
            grown = [min(box[d], a[d] + min(p[d] - 1, 2) * width[d]) for d in range(3)]
            g = (grown[0] * grown[1] * grown[2] - a[0] * a[1] * a[2]) * density * MEASURED["ghost_factor"]
            if best is None or g < best[0]:
                best = (g, p)
    return best


def estimate(o, ranks, m=MEASURED):
    c = count_particles(o)
    total = c["fluid"] + c["wall"] + c["dummy"]
    work = c["fluid"] + 0.5 * c["wall"]
    steps = steps_of(o)
    c_us = m["c_ref_us"] * (work / m["w_ref"]) ** m["beta"]
    owned = total / ranks * (m["imbalance"] if ranks > 1 else 1.0)
    ghosts, blocks = ghosts_per_rank(o, c, ranks)
    surface = ghosts / owned if ranks > 1 else 0.0
    step_s = c_us * 1e-6 * work / ranks * (m["imbalance"] if ranks > 1 else 1.0) * (1 + m["alpha"] * surface)
    efficiency = (c_us * 1e-6 * work) / (ranks * step_s)
    share = m["imbalance"] if ranks > 1 else 1.0
    rss_mb = m["base_mb"] + (m["bytes_per_fluid"] * c["fluid"] / ranks * share
                             + m["bytes_per_other"] * ((c["wall"] + c["dummy"]) / ranks * share + ghosts)) / 1e6
    outputs = int(float(o["time_end"]) / float(o["output_every"])) + 1 if float(o["output_every"]) > 0 else 0
    earth = str(o["output_frame"]) == "earth"
    field_gb = outputs * (m["field_bytes_per_fluid"] * c["fluid"] + (EARTH_FRAME_BYTES_PER_FLUID * c["fluid"] +
                                                                   EARTH_FRAME_BYTES_PER_WALL * c["wall"] if earth else 0)) / 1e9
    checkpoint_gb = m["checkpoint_bytes_per_particle"] * total / 1e9
    columns = 1 + sum(1 for k in o if k.startswith("probes_") or k.startswith("gauges_"))
    samples = steps if float(o["output_probe_every"]) <= 0 else int(float(o["time_end"]) / float(o["output_probe_every"]))
    probes_mb = samples * columns * 12 / 1e6 if columns > 1 else 0.0  # about 12 characters a number
    return {"counts": c, "total": total, "work": work, "steps": steps, "ranks": ranks, "blocks": blocks,
            "owned_per_rank": owned, "ghosts_per_rank": ghosts, "us_per_work_step": c_us,
            "step_s": step_s, "run_s": step_s * steps, "efficiency": efficiency, "rss_mb": rss_mb,
            "outputs": outputs, "field_gb": field_gb, "probes_mb": probes_mb, "checkpoint_gb": checkpoint_gb,
            "checkpoints_kept_gb": checkpoint_gb * int(o["output_checkpoint_keep"])}


def predictions(o, ranks):
    """The estimate for each rank count under summary.json's names (and a few of its own)."""
    out = []
    for p in ranks:
        e = estimate(o, p)
        c = e["counts"]
        out.append({"case": o["case_name"], "ranks": p, "fluid_particles": c["fluid"],
                    "wall_particles": c["wall"] + c["dummy"], "wall_pressure_particles": c["wall"],
                    "dummy_particles": c["dummy"], "steps": e["steps"], "wall_time_s": e["run_s"],
                    "peak_rss_mb_max_rank": e["rss_mb"], "ghosts_per_rank": e["ghosts_per_rank"],
                    "step_s": e["step_s"], "efficiency": e["efficiency"]})
    return out


def clock(seconds):
    s = int(math.ceil(seconds))
    d, s = divmod(s, 86400)
    h, s = divmod(s, 3600)
    mi, s = divmod(s, 60)
    return (f"{d}-" if d else "") + f"{h:02d}:{mi:02d}:{s:02d}"


def sbatch_lines(e, margin_s, max_time_h, time_margin):
    mem = int(math.ceil(e["rss_mb"] * 1.25 / 100.0) * 100)
    wanted = e["run_s"] * time_margin + margin_s + 120  # start-up and the final checkpoint
    limit = min(wanted, max_time_h * 3600)
    limit = max(limit, margin_s + 600)
    jobs = 1 if wanted <= max_time_h * 3600 else math.ceil(e["run_s"] * time_margin / (limit - margin_s - 120))
    return mem, limit, jobs


def report(o, args):
    first = estimate(o, args.ranks[0])
    c = first["counts"]
    m = MEASURED
    print(f"case {o['case_name']}: l0 = {float(o['particles_spacing']):g} m, dt = {float(o['time_dt']):g} s, "
          f"to t = {float(o['time_end']):g} s")
    print(f"particles: {c['fluid']} fluid, {c['wall']} wall (first layer), {c['dummy']} dummy "
          f"({c['layers']} wall layers; lattice {c['box'][0]} x {c['box'][1]} x {c['box'][2]}); {first['total']} in all")
    print(f"steps: {first['steps']} at dt = {float(o['time_dt']):g} s (more where the Courant limit "
          f"{float(o['time_courant']):g} shortens dt in splashes)")
    print(f"output: {first['outputs']} field outputs, {first['field_gb']:.3g} GB; one checkpoint "
          f"{first['checkpoint_gb']:.3g} GB ({int(o['output_checkpoint_keep'])} kept); probes.csv about "
          f"{first['probes_mb']:.2g} MB")
    print(f"figures: {m['c_ref_us']:.1f} us per work unit and step at W = {m['w_ref']:.0f} (x (W/W_ref)^{m['beta']:.3f}), "
          f"{m['bytes_per_fluid']:.0f} B per fluid and {m['bytes_per_other']:.0f} B per other particle + {m['base_mb']:.0f} MB, alpha {m['alpha']:.2f}; "
          f"measured on {m['machine']}, commit {m['commit']}")
    print()
    print("| ranks | blocks | owned/rank | ghosts/rank | memory/rank | step | efficiency | run | --mem-per-cpu | --time | jobs |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for ranks in args.ranks:
        e = estimate(o, ranks)
        mem, limit, jobs = sbatch_lines(e, args.stop_margin, args.max_time, args.time_margin)
        b = e["blocks"]
        print(f"| {ranks} | {b[0]}x{b[1]}x{b[2]} | {e['owned_per_rank']:.0f} | {e['ghosts_per_rank']:.0f} | "
              f"{e['rss_mb']:.0f} MB | {e['step_s']:.3g} s | {e['efficiency']:.2f} | {clock(e['run_s'])} | "
              f"{mem}M | {clock(limit)} | {jobs} |")
    print()
    for ranks in args.ranks:
        e = estimate(o, ranks)
        mem, limit, jobs = sbatch_lines(e, args.stop_margin, args.max_time, args.time_margin)
        chain = f"  # {jobs} jobs: MPSLOSH_RESUBMIT=1 and -output_dir" if jobs > 1 else ""
        print(f"#SBATCH --ntasks={ranks} --mem-per-cpu={mem}M --time={clock(limit)}{chain}")


# ------------------------------------------------------------------ calibration from runs


def read_run(run):
    s = read_summary(run)
    work = s["fluid_particles"] + 0.5 * s["wall_pressure_particles"]
    total = s["fluid_particles"] + s["wall_particles"]
    us = s["wall_time_s"] * 1e6 / max(1, s["steps"]) / work * s["ranks"]  # rank-us per work unit and step
    fields = glob.glob(os.path.join(run, "fields", "step_*.h5"))
    cps = glob.glob(os.path.join(run, "checkpoints", "*.h5"))
    # an earth-frame run's step files hold the moved positions too: the tank frame's size is the fit's
    xmf = os.path.join(run, "fields.xmf")
    earth = os.path.exists(xmf) and "position_earth" in open(xmf).read()
    moved = (EARTH_FRAME_BYTES_PER_FLUID * s["fluid_particles"] + EARTH_FRAME_BYTES_PER_WALL *
             s["wall_pressure_particles"]) if earth else 0
    return {"run": run, "ranks": s["ranks"], "work": work, "total": total, "fluid": s["fluid_particles"],
            "other": s["wall_particles"], "us": us, "rss": s["peak_rss_mb_max_rank"],
            "ghosts": s.get("ghost_particles_mean", 0.0), "steps": s["steps"], "wall_s": s["wall_time_s"],
            "field_bytes": [os.path.getsize(p) - moved for p in fields], "checkpoint_bytes": [os.path.getsize(p) for p in cps]}


def least_squares(rows, ys):
    """Solves the normal equations of a small linear fit (no numpy needed)."""
    n = len(rows[0])
    a = [[sum(r[i] * r[j] for r in rows) for j in range(n)] for i in range(n)]
    b = [sum(r[i] * y for r, y in zip(rows, ys)) for i in range(n)]
    for i in range(n):  # Gauss-Jordan
        p = max(range(i, n), key=lambda k: abs(a[k][i]))
        a[i], a[p], b[i], b[p] = a[p], a[i], b[p], b[i]
        for k in range(n):
            if k != i:
                f = a[k][i] / a[i][i]
                a[k] = [x - f * y for x, y in zip(a[k], a[i])]
                b[k] -= f * b[i]
    return [b[i] / a[i][i] for i in range(n)]


def calibrate(runs):
    """Fits MEASURED's figures: time and memory from the 1-rank runs, alpha from 2-rank runs of a
    case that also ran on 1 rank, output sizes from the files."""
    data = [read_run(r) for r in runs]
    for d in data:
        print(f"{d['run']}: {d['ranks']} ranks, {d['fluid']} fluid + {d['other']} other particles, W = {d['work']:.0f}, "
              f"{d['steps']} steps in {d['wall_s']:.2f} s, {d['us']:.1f} rank-us per work unit and step, "
              f"peak RSS {d['rss']:.1f} MB, ghosts {d['ghosts']:.0f}")
    one = [d for d in data if d["ranks"] == 1]
    out = {}
    if len({d["work"] for d in one}) >= 2:
        lx = [math.log(d["work"]) for d in one]
        mx = sum(lx) / len(lx)
        ly = [math.log(d["us"]) for d in one]
        k, beta = least_squares([[1.0, x - mx] for x in lx], ly)
        out.update(w_ref=round(math.exp(mx)), c_ref_us=round(math.exp(k), 2), beta=round(beta, 3))
    if len({(d["fluid"], d["other"]) for d in one}) >= 3:
        base, bf, bo = least_squares([[1.0, d["fluid"] / 1e6, d["other"] / 1e6] for d in one], [d["rss"] for d in one])
        out.update(base_mb=round(base, 1), bytes_per_fluid=round(bf), bytes_per_other=round(bo))
    alphas = []
    for d in data:
        match = [u for u in one if (u["fluid"], u["other"]) == (d["fluid"], d["other"])]
        if d["ranks"] == 2 and match:
            eff = sum(u["us"] for u in match) / len(match) / d["us"]
            g = d["ghosts"] / (d["total"] / d["ranks"])
            alphas.append((1 / eff / MEASURED["imbalance"] - 1) / g)
            print(f"{d['run']}: efficiency {eff:.3f} against 1 rank, ghosts / owned {g:.3f}: alpha {alphas[-1]:.2f}")
    if alphas:
        out["alpha"] = round(sum(alphas) / len(alphas), 2)
    factors = []
    for d in data:
        if d["ranks"] > 1:
            o = read_case(os.path.join(d["run"], "case_resolved.yaml"), [])
            modelled, _ = ghosts_per_rank(o, count_particles(o), d["ranks"])
            factors.append(d["ghosts"] / (modelled / MEASURED["ghost_factor"]))
    if factors:
        out["ghost_factor"] = round(sum(factors) / len(factors), 2)
    # output sizes from the largest run with files (the wall's share of a field file falls with size)
    with_fields = sorted((d for d in data if d["field_bytes"]), key=lambda d: d["fluid"])
    if with_fields:
        d = with_fields[-1]
        out["field_bytes_per_fluid"] = round(sorted(d["field_bytes"])[len(d["field_bytes"]) // 2] / d["fluid"], 1)
        out["checkpoint_bytes_per_particle"] = round(max(d["checkpoint_bytes"]) / d["total"], 1)
    print(json.dumps(out))


def check(runs):
    """Predicted against measured wall time and peak memory per rank for runs (their case_resolved.yaml)."""
    print("| run | ranks | fluid | steps | wall predicted | wall measured | ratio | memory predicted | memory measured | ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    worst = 0.0
    for run in runs:
        d = read_run(run)
        o = read_case(os.path.join(run, "case_resolved.yaml"), [])
        e = estimate(o, d["ranks"])
        wall = e["step_s"] * d["steps"]
        rt, rm = wall / d["wall_s"], e["rss_mb"] / d["rss"]
        worst = max(worst, abs(rt - 1), abs(rm - 1))
        print(f"| {run} | {d['ranks']} | {d['fluid']} | {d['steps']} | {wall:.1f} s | {d['wall_s']:.1f} s | {rt:.2f} | "
              f"{e['rss_mb']:.0f} MB | {d['rss']:.0f} MB | {rm:.2f} |")
    print(f"largest deviation: {100 * worst:.0f} %")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case", nargs="?")
    parser.add_argument("--ranks", type=int, nargs="+", default=[16, 64, 256])
    parser.add_argument("--max-time", type=float, default=24.0, help="the site's longest job, hours (default 24)")
    parser.add_argument("--time-margin", type=float, default=1.5, help="factor on the estimated run time (default 1.5)")
    parser.add_argument("--stop-margin", type=float, default=300.0, help="MPSLOSH_STOP_MARGIN, s (default 300)")
    parser.add_argument("--counts-json", action="store_true", help="print the particle counts as JSON and exit")
    parser.add_argument("--json", action="store_true", help="print the prediction for each --ranks as JSON, under "
                        "summary.json's names (fluid_particles, wall_time_s, peak_rss_mb_max_rank, ...)")
    parser.add_argument("--figures", metavar="JSON", help="measured figures replacing MEASURED's: the last line of "
                        "--calibrate, e.g. from short runs on the cluster itself (a file, or the JSON text)")
    parser.add_argument("--calibrate", nargs="+", metavar="RUN_DIR", help="fit the measured figures from runs")
    parser.add_argument("--check", nargs="+", metavar="RUN_DIR", help="predicted against measured for runs")
    args, overrides = parser.parse_known_args()
    if args.figures:
        text = open(args.figures).read() if os.path.isfile(args.figures) else args.figures
        MEASURED.update(json.loads(text.strip().splitlines()[-1]))
        MEASURED["machine"], MEASURED["commit"] = "the machine of " + args.figures, "(as calibrated)"
    if args.calibrate:
        calibrate(args.calibrate)
        return 0
    if args.check:
        check(args.check)
        return 0
    if not args.case:
        parser.error("a case file is needed")
    o = read_case(args.case, overrides)
    if args.counts_json:
        print(json.dumps(count_particles(o)))
        return 0
    if args.json:
        print(json.dumps(predictions(o, args.ranks), indent=2))
        return 0
    report(o, args)
    return 0


if __name__ == "__main__":
    sys.exit(main())

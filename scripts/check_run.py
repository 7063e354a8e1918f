#!/usr/bin/env python3
"""Regression checks that run the mpslosh executable (standard library only).

  check_run.py hydrostatic --exe build/mpslosh --case cases/hydrostatic_coarse.yaml --out DIR
      runs the case and checks the mean probe pressure over the last half of the run against
      rho g (d - z) within --tolerance (default 3 %), and particles_lost == 0.
  check_run.py ranks --exe build/mpslosh --case cases/dam_break_coarse.yaml --out DIR --run-options "..."
      runs the case on 1, 2 and 3 ranks (oversubscribed) with the same options and checks every
      probe sample of 2 and 3 ranks within --pa-tolerance (default 1 Pa) of the 1-rank run's,
      and the same particle counts.
      --rank-list 1,2,3,4 sets the rank counts (the first is the reference).
  check_run.py retry --exe build/mpslosh --case cases/dam_break_coarse.yaml --ranks 4 --out DIR --run-options "..."
      a run whose steps repartition and fail (dt too long, repartition every step): a step that
      repartitioned is taken again at half its dt, and the run must complete with nothing lost
      (the retry must restore the owner map the particles were saved under).
  check_run.py dryrun --exe build/mpslosh --case cases/sway_kanglee_coarse.yaml --ranks 2 --out DIR
      -dry_run prints one JSON object whose particle counts equal those of a one-step run's
      summary.json, whose per-rank counts add up to them, and writes no file.
  check_run.py reference --exe build/mpslosh --case cases/sway_kanglee_coarse.yaml --out DIR
          --reference tests/data/X_probes.csv --run-options "-time_end 0.3"
      runs the case and compares every probe sample with the stored
      reference within the tolerance_pa of the reference's .json.
  check_run.py peak --exe build/mpslosh --case cases/roll_spheric10_coarse.yaml --out DIR
          --reference tests/data/roll_spheric10_coarse_impact.json
      runs the case to the end of the stored window and checks the impact in the window (its
      impulse, its 5 ms envelope maximum and its centroid time) against the stored figures within
      the stored bands.
  check_run.py dtchange --exe build/mpslosh --case cases/hydrostatic_coarse.yaml --out DIR
      still water: the first step's probe against rho g (d - z) within --first-tolerance (default
      4 %), and runs to 0.1 s whose last step is cut to 0.9, 0.7 and 0.5 dt against the uncut run
      within --tolerance (3 %): the PPE source must not depend on how long a step is; and the first
      step with mps.surface_condition half_layer (4.01 and 2.1 l0) within 3 %.
  check_run.py energy --exe build/mpslosh --case cases/free_decay_coarse.yaml --out DIR
      runs the case with output.energy_budget to 0.2 s (the tank moving) and checks that the
      budget closes (energy.csv's unbooked_J, E's change less the terms, within 1e-9 of E at
      every step, also with mps.shifting), that summary.json holds the last row, and that a run stopped at 0.1 s and
      restarted to 0.2 s ends with the same budget as the uninterrupted run (within 1e-9 of E).
  check_run.py errors --exe build/mpslosh --case cases/hydrostatic_coarse.yaml --out DIR
      runs bad inputs and checks each exits with status 1 and prints one line
      "mpslosh: error: ..." naming the cause.
  check_run.py stress --exe build/mpslosh --case cases/multidof_A_coarse.yaml --out DIR
      the stress subset of docs/stability.md that does not depend on machine speed: Case A at
      the tank's first natural frequency at twice the case's dt for 1 s (completes, no particle
      lost, number density ratio within [0.75, 1.25]); the same at twenty times the case's dt for
      0.3 s (steps fail, are taken again at half their dt and the run completes, no particle
      lost); and a forced blow-up (mps.gradient corrected in the paper's scheme, still water at
      l0 = 0.05 m, tau = time.dt: unstable) that the speed guard stops: exit 1, one line naming the cause and the last good step.
Exit status 0 when every check holds; the last line says "N passed, M failed".
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

from mpslosh_py.launch import mpirun_command, run_mpslosh
from mpslosh_py.readers import probe_columns, read_summary


def run(args, extra, timeout, force=True):
    """A run from t = 0 replaces an earlier one in its folder (-force) unless force is False."""
    extra = extra + (["-force"] if force and "-restart" not in extra else [])
    print("+ " + " ".join(mpirun_command(args.exe, args.ranks, extra, args.mpirun)), flush=True)
    return run_mpslosh(args.exe, args.ranks, extra, args.mpirun, shared=True, timeout=timeout)


def read_probe(path, name):
    columns = probe_columns(path)
    return columns["time"], columns[name]


def check_hydrostatic(args):
    os.makedirs(args.out, exist_ok=True)
    result = run(args, [args.case, "-output_dir", args.out] + args.extra, timeout=1200)
    sys.stdout.write(result.stdout[-2000:])
    checks = [("run exits 0", result.returncode == 0, result.stderr[-500:])]
    if result.returncode == 0:
        summary = read_summary(args.out)
        times, p = read_probe(os.path.join(args.out, "probes.csv"), "P")
        first = p[0] / (args.density * args.gravity * (args.depth - args.z)) - 1.0
        print(f"hydrostatic: first step P = {p[0]:.1f} Pa ({100 * first:+.2f} %)")
        t_end = times[-1]
        window = [v for t, v in zip(times, p) if t >= 0.5 * t_end]
        mean, rms = statistics.fmean(window), statistics.pstdev(window)
        expected = args.density * args.gravity * (args.depth - args.z)
        error = mean / expected - 1.0
        print(f"hydrostatic: mean P over [{0.5 * t_end:.2f}, {t_end:.2f}] s = {mean:.1f} Pa, RMS {rms:.1f} Pa, "
              f"expected {expected:.1f} Pa, error {100 * error:+.2f} % (tolerance {100 * args.tolerance:.1f} %); "
              f"max velocity {summary['max_velocity']:.3f} m/s; particles lost {summary['particles_lost']}")
        checks.append(("mean probe pressure within tolerance", abs(error) <= args.tolerance, f"{100 * error:+.2f} %"))
        checks.append(("no particle lost", summary["particles_lost"] == 0, str(summary["particles_lost"])))
        checks.append(("summary has every key", all(k in summary for k in REQUIRED_KEYS),
                       str([k for k in REQUIRED_KEYS if k not in summary])))
    return checks


def check_dt_change(args):
    os.makedirs(args.out, exist_ok=True)
    expected = args.density * args.gravity * (args.depth - args.z)
    dt = 1e-3  # hydrostatic_coarse's time.dt
    ends = [("first step", dt), ("uncut, 100 steps", 100 * dt)] + \
        [(f"last step cut to {f} dt", 99 * dt + f * dt) for f in (0.9, 0.7, 0.5)]
    last = {}
    checks = []
    for name, end in ends:
        out = os.path.join(args.out, name.replace(" ", "_").replace(",", ""))
        result = run(args, [args.case, "-output_dir", out, "-time_end", repr(end)], timeout=600)
        checks.append((f"{name}: run exits 0", result.returncode == 0, result.stderr[-300:]))
        if result.returncode == 0:
            times, p = read_probe(os.path.join(out, "probes.csv"), "P")
            last[name] = (times[-1], p[-1])
            print(f"dtchange: {name}: P = {p[-1]:.1f} Pa at t = {times[-1]:.4f} s")
    if "first step" in last:
        error = last["first step"][1] / expected - 1
        checks.append(("first step within tolerance of rho g (d - z)", abs(error) <= args.first_tolerance,
                       f"{last['first step'][1]:.1f} Pa against {expected:.1f} Pa: {100 * error:+.2f} % "
                       f"(tolerance {100 * args.first_tolerance:.0f} %)"))
    # the water line where it is (mps.surface_condition half_layer, with the Laplacian at 4.01 and
    # at 2.1 l0): the first step within 3 % (measured -1.5 and -0.3 %; the paper's condition +3.6 %)
    for radius in ("4.01", "2.1"):
        out = os.path.join(args.out, f"first_step_half_layer_{radius}")
        result = run(args, [args.case, "-output_dir", out, "-time_end", repr(dt), "-mps_surface_condition",
                            "half_layer", "-mps_re_laplacian", radius], timeout=600)
        name = f"first step with the water line at its place (half_layer, {radius} l0)"
        checks.append((f"{name}: run exits 0", result.returncode == 0, result.stderr[-300:]))
        if result.returncode == 0:
            p_first = read_probe(os.path.join(out, "probes.csv"), "P")[1][-1]
            error = p_first / expected - 1
            checks.append((f"{name} within 3 % of rho g (d - z)", abs(error) <= 0.03,
                           f"{p_first:.1f} Pa against {expected:.1f} Pa: {100 * error:+.2f} %"))
    uncut = last.get("uncut, 100 steps")
    for name, (t, p) in last.items():
        if not name.startswith("last step cut") or uncut is None:
            continue
        error = p / uncut[1] - 1
        checks.append((f"{name} within tolerance of the uncut run", abs(error) <= args.tolerance,
                       f"{p:.1f} Pa against {uncut[1]:.1f} Pa: {100 * error:+.2f} %"))
    return checks


# Eq. 8's model choices that the step must use: (option, choices, options that make them differ).
# divergence_relaxation differs only when tau is not dt; with tau = 2 dt the two read 1888.6 and
# 1887.3 Pa at step 2 of hydrostatic_coarse (mps, density_rate: 1889.4 and 1889.6 Pa).
MODEL_CHOICES = (("-mps_divergence_relaxation", ("step", "time_scale"), ["-mps_density_time_scale", "2e-3"]),
                 ("-mps_source_divergence", ("mps", "density_rate"), []))


def check_model_choices(args):
    """Each model choice reaches the step: still water for 20 steps under each choice of an option
    gives another probe history (by more than the CSV's 0.001 Pa) and stays within 1 % of
    rho g (d - z) at every step."""
    os.makedirs(args.out, exist_ok=True)
    expected = args.density * args.gravity * (args.depth - args.z)
    checks = []
    for option, choices, extra in MODEL_CHOICES:
        histories = {}
        for choice in choices:
            out = os.path.join(args.out, f"{option.lstrip('-')}_{choice}")
            result = run(args, [args.case, "-output_dir", out, "-time_end", "0.02", option, choice] + extra, timeout=600)
            checks.append((f"{option} {choice}: run exits 0", result.returncode == 0, result.stderr[-300:]))
            if result.returncode == 0:
                histories[choice] = read_probe(os.path.join(out, "probes.csv"), "P")[1]
        if len(histories) < len(choices):
            continue
        first, second = (histories[c] for c in choices)
        difference = max(abs(a - b) for a, b in zip(first, second))
        checks.append((f"{option}: {choices[0]} and {choices[1]} give other pressures", difference > 0.01,
                       f"largest difference {difference:.3f} Pa over {len(first)} steps"))
        for choice, p in histories.items():
            worst = max(abs(v / expected - 1) for v in p)
            checks.append((f"{option} {choice}: still water within 1 % of rho g (d - z)", worst <= 0.01,
                           f"worst {100 * worst:.2f} % of {expected:.1f} Pa"))
    return checks


def read_energy(folder):
    columns = probe_columns(os.path.join(folder, "energy.csv"))
    return {name: values for name, values in columns.items()}


def check_energy(args):
    os.makedirs(args.out, exist_ok=True)
    budget = ["-output_energy_budget", "true", "-output_every", "0"]
    whole, part = os.path.join(args.out, "whole"), os.path.join(args.out, "part")
    checks = []
    for folder, end in ((whole, "0.2"), (part, "0.1")):
        result = run(args, [args.case, "-output_dir", folder, "-time_end", end] + budget, timeout=600)
        checks.append((f"run to {end} s exits 0", result.returncode == 0, result.stderr[-300:]))
    result = run(args, [args.case, "-output_dir", part, "-time_end", "0.2", "-restart", part] + budget, timeout=600)
    checks.append(("restart to 0.2 s exits 0", result.returncode == 0, result.stderr[-300:]))
    if not all(ok for _, ok, _ in checks):
        return checks
    e = read_energy(whole)
    scale = max(abs(v) for v in e["total_J"])
    worst = max(abs(v) for v in e["unbooked_J"])
    terms = [n for n in e if n.endswith("_J") and n not in ("kinetic_J", "potential_J", "total_J", "change_J",
                                                             "pressure_clamp_J", "unbooked_J")]
    print(f"energy: E = {e['total_J'][-1]:.6f} J at 0.2 s, change {e['change_J'][-1]:+.6f} J; terms: " +
          ", ".join(f"{n} {e[n][-1]:+.6f}" for n in terms) + f"; worst unbooked {worst:.2e} J")
    checks.append(("the budget has the six terms", sorted(terms) == sorted(
        ["body_force_J", "viscosity_J", "collisions_J", "pressure_J", "shifting_J", "wall_clamps_J"]), str(terms)))
    checks.append(("the terms add up to E's change at every step", worst <= 1e-9 * scale, f"{worst:.2e} J"))
    shifted = os.path.join(args.out, "shifted")
    result = run(args, [args.case, "-output_dir", shifted, "-time_end", "0.1", "-mps_shifting", "6"] + budget, timeout=600)
    if result.returncode == 0:
        s = read_energy(shifted)
        worst_shifted = max(abs(v) for v in s["unbooked_J"])
        checks.append(("with mps.shifting the terms add up too, and the shift is booked",
                       worst_shifted <= 1e-9 * scale and any(abs(v) > 1e-12 for v in s["shifting_J"]),
                       f"unbooked {worst_shifted:.2e} J, shifting {s['shifting_J'][-1]:+.3e} J"))
    else:
        checks.append(("with mps.shifting the run exits 0", False, result.stderr[-300:]))
    checks.append(("the tank's surge did work on the water", e["body_force_J"][-1] > 1e-6,
                   f"{e['body_force_J'][-1]:.3e} J"))
    summary = read_summary(whole).get("energy_budget", {})
    checks.append(("summary.json's energy_budget is the last row",
                   all(abs(summary.get(n, float("nan")) - e[n][-1]) <= 1e-7 * scale for n in terms + ["total_J"]),
                   json.dumps(summary)[:200]))
    r = read_energy(part)
    apart = max(abs(r[n][-1] - e[n][-1]) for n in terms + ["total_J", "change_J"])
    checks.append(("a restart at 0.1 s continues the budget", len(r["time"]) == len(e["time"]) and apart <= 1e-9 * scale,
                   f"{len(r['time'])} rows against {len(e['time'])}, largest difference {apart:.2e} J"))
    return checks


REQUIRED_KEYS = ["ranks", "fluid_particles", "wall_particles", "steps", "simulated_time", "wall_time_s",
                 "us_per_particle_step", "ksp_iterations_mean", "ksp_iterations_max", "particles_lost",
                 "max_velocity", "min_number_density_ratio", "max_number_density_ratio"]


def write(path, text, mode="w"):
    with open(path, mode) as f:
        f.write(text)
    return path


def hostile_checkpoints(out, checkpoint):
    """A truncated, a random and a corrupted (8 bytes inverted in the middle: particle data)
    copy of a valid checkpoint."""
    data = open(checkpoint, "rb").read()
    middle = bytearray(data)
    for k in range(len(data) // 2, len(data) // 2 + 8):
        middle[k] ^= 0xFF
    return (write(os.path.join(out, "truncated.h5"), data[:len(data) // 2], "wb"),
            write(os.path.join(out, "random.h5"), bytes((k * 7919 + 13) % 256 for k in range(5000)), "wb"),
            write(os.path.join(out, "corrupted.h5"), bytes(middle), "wb"))


def small_file_system(path, size):
    """Mounts a tmpfs of `size` at path; None when it works, else why not (the cases are skipped)."""
    os.makedirs(path, exist_ok=True)
    subprocess.run(["umount", path], capture_output=True)
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", path], capture_output=True, text=True)
    return None if r.returncode == 0 else f"mount -t tmpfs refused: {r.stderr.strip()[:120]}"


def disk_full_checks(args, small):
    """A full disk during a checkpoint and during a field write: exit 1, one line, and the
    previous checkpoint restarts (hydrostatic_coarse: checkpoints of 1.7 MB, field files of 0.4 MB)."""
    checks = []
    ck = os.path.join(small, "checkpoint_full")
    r = run(args, [args.case, "-output_dir", ck, "-time_end", "0.008", "-output_checkpoint_every", "0.002",
                   "-output_checkpoint_keep", "10"], timeout=120)
    checks.append(one_line("disk full during a checkpoint", r, "not written: HDF5 file"))
    checks.append(restartable("... the previous checkpoint restarts", args, ck, "checkpoint_0000002"))
    subprocess.run(["rm", "-rf", ck])
    fl = os.path.join(small, "fields_full")
    first = run(args, [args.case, "-output_dir", fl, "-time_end", "0.002"], timeout=120)
    r = run(args, [args.case, "-output_dir", fl, "-time_end", "0.02", "-output_every", "0.001", "-restart", fl],
            timeout=120)
    checks.append(one_line("disk full during a field write", r, "fields/step_") if first.returncode == 0
                  else ("disk full during a field write", False, "the first run failed: " + first.stderr[-200:]))
    checks.append(restartable("... the previous checkpoint restarts", args, fl, "checkpoint_0000002"))
    return checks


def restartable(name, args, folder, expected):
    r = run(args, [args.case, "-output_dir", os.path.join(args.out, "restarted"), "-time_end", "0.003",
                   "-restart", folder, "-force"], timeout=120)
    return (name, r.returncode == 0 and expected in r.stdout, f"exit {r.returncode}: {r.stderr[-200:]}")


def one_line(name, result, expected):
    lines = [l for l in result.stderr.splitlines() if l.startswith("mpslosh:")]
    ok = result.returncode == 1 and len(lines) == 1 and expected in lines[0]
    return (name, ok, f"exit {result.returncode}, message {lines!r}")


def check_errors(args):
    out = args.out
    os.makedirs(out, exist_ok=True)
    malformed = write(os.path.join(out, "malformed.yaml"), "tank: {length: 0.8, width: 0.35\nfluid: {depth: 0.25}\n")
    case_text = open(args.case).read()
    unknown = write(os.path.join(out, "unknown.yaml"), case_text + "\nsloshing:\n  colour: blue\n")
    duplicate = write(os.path.join(out, "duplicate.yaml"), case_text + "\ntank: {length: 0.8}\n")
    empty = write(os.path.join(out, "empty.yaml"), "")
    binary = write(os.path.join(out, "binary.yaml"), b"\x7fELF\x02\x01\x01" + bytes(range(256)) * 4, "wb")
    short = [args.case, "-output_dir", os.path.join(out, "run"), "-time_end", "0.005"]
    # fixed steps (time.courant 0): a Courant-limited run keeps dt under l0 / (6 m/s) and would not fail
    failing = [args.case, "-output_dir", os.path.join(out, "failing"), "-time_end", "0.04", "-gravity", "3000",
               "-time_courant", "0"]
    valid = os.path.join(out, "valid")  # a finished run: its folder, its checkpoint
    prepared = run(args, [args.case, "-output_dir", valid, "-time_end", "0.004"], timeout=300)
    motion = {name: write(os.path.join(out, name + ".csv"), "time,surge\n" + rows) for name, rows in (
        ("bad_motion", "0,0\n0.001,abc\n"),
        ("short_motion", "0,0\n0.001,0\n0.002,0\n0.003,0\n"),
        ("nan_motion", "0,0\n0.001,nan\n0.002,0\n0.003,0\n0.01,0\n"),
        ("unordered_motion", "0,0\n0.002,0\n0.001,0\n0.003,0\n0.01,0\n"),
        ("few_motion", "0,0\n0.005,0\n0.01,0\n"))}
    no_motion = ["-motion_surge_amplitude", "0", "-motion_file"]
    not_a_folder = write(os.path.join(out, "a_file"), "not a folder\n")
    checkpoint = os.path.join(valid, "checkpoints", "checkpoint_0000004.h5")
    truncated, random_file, corrupted = hostile_checkpoints(out, checkpoint) if os.path.exists(checkpoint) else [""] * 3
    cases = [
        ("missing case file", [os.path.join(out, "no_such_case.yaml")], "cannot open case file"),
        ("malformed YAML", [malformed], "YAML syntax error"),
        ("unknown key in the file", [unknown], "unknown key 'sloshing.colour'"),
        ("duplicate key in the file", [duplicate], "duplicate key 'tank.length'"),
        ("empty case file", [empty], "empty.yaml:1: the case file is empty"),
        ("binary case file", [binary], "binary.yaml:"),
        ("misspelled option", short + ["-time_endd", "1"], "unknown option -time_endd"),
        ("negative size", short + ["-tank_length", "-1"], "tank.length must be positive"),
        ("fluid outside the tank", short + ["-fluid_depth", "0.7"], "exceeds tank.height"),
        ("list of the wrong length", short + ["-probes_P", "0,0.175"], "expected a list of 3 numbers, got 2"),
        ("probe outside the tank", short + ["-probes_P", "0,0.175,0.9"], "lies outside the tank"),
        ("probe on no wall", short + ["-probes_P", "0.3,0.175,0.0575"], "from the nearest tank wall"),
        ("sway in a 2D run", short + ["-tank_dimensions", "2", "-motion_omega", "4", "-motion_sway_amplitude", "0.01"],
         "motion.sway.amplitude is set, but tank.dimensions 2 runs the x-z plane"),
        ("probe on a y wall in a 2D run", short + ["-tank_dimensions", "2", "-probes_P", "0.3,0,0.0575"],
         "lies on the y wall at y = 0"),
        ("bad motion file", short + no_motion + [motion["bad_motion"]], "bad_motion.csv:3: 'abc' is not a number"),
        ("motion file with NaN", short + no_motion + [motion["nan_motion"]], "nan_motion.csv:3: 'nan' is not a number"),
        ("motion file with non-monotonic time", short + no_motion + [motion["unordered_motion"]],
         "unordered_motion.csv:4: time 0.001 does not increase"),
        ("motion file with too few rows", short + no_motion + [motion["few_motion"]], "only 3 rows; at least 4"),
        ("motion file ends before the run", short + ["-motion_file", motion["short_motion"]],
         "ends at t = 0.003 s, before time.end = 0.005 s"),
        ("diverged solver", short + ["-ppe_ksp_max_it", "1", "-ppe_ksp_rtol", "1e-14"], "did not converge"),
        ("bad pressure-solver choice", short + ["-ppe_amg_stencil", "medium"], "-ppe_amg_stencil must be narrow or wide"),
        ("time.courant beyond the halo's reach", short + ["-time_courant", "0.3"],
         "more than the 0.225 l0 the halo reaches with particles.skin 0.5"),
        ("a step that fails saves the step before it", failing + ["-time_dt", "0.02"],
         "the last good step (0, t = 0 s) is in "),
        ("restart from nothing", short + ["-restart", os.path.join(out, "no_such_run")], "no such file or folder"),
        ("restart with another spacing", short + ["-restart", valid, "-particles_spacing", "0.02"],
         "must stay the same"),
        ("restart from a truncated checkpoint", short + ["-restart", truncated],
         "truncated.h5 is not a readable mpslosh checkpoint (truncated or corrupt?)"),
        ("restart from a file of random bytes", short + ["-restart", random_file],
         "random.h5 is not a readable mpslosh checkpoint"),
        ("restart from a checkpoint with 8 bytes overwritten", short + ["-restart", corrupted],
         "corrupted.h5: the particle data do not match the checkpoint's checksum"),
        ("time step too large even at 1/8", [args.case, "-output_dir", os.path.join(out, "run"), "-time_dt", "0.5",
                                             "-time_courant", "0", "-time_end", "1"], "reduce time.dt"),
        ("output folder that cannot be created", [args.case, "-output_dir", os.path.join(not_a_folder, "run")],
         "cannot create output folder"),
        ("output folder that cannot be written", [args.case, "-output_dir", "/proc/self"],
         "output folder '/proc/self' is not writable"),
        ("case that will not fit in memory", short + ["-particles_spacing", "0.0005"],
         "will not fit in memory"),
    ]
    checks = [("a valid short run for the restart cases", prepared.returncode == 0, prepared.stderr[-300:])]
    for name, extra, expected in cases:
        try:
            result = run(args, extra, timeout=300)
        except subprocess.TimeoutExpired:
            checks.append((name, False, "hung (no exit within 300 s)"))
            continue
        checks.append(one_line(name, result, expected))
    retried = run(args, [args.case, "-output_dir", os.path.join(out, "retried"), "-time_dt", "0.05", "-time_courant", "0",
                         "-time_end", "0.2"], timeout=300)
    checks.append(("a time step too large for the first steps is retried at half the dt and the run completes",
                   retried.returncode == 0 and "taking the step again with dt = 0.025 s" in retried.stdout,
                   f"exit {retried.returncode}, {[l for l in retried.stdout.splitlines() if 'warning' in l][:2]}"))
    last_good = os.path.join(out, "failing", "checkpoints", "checkpoint_0000000.h5")
    resumed = run(args, failing + ["-time_dt", "0.0005", "-restart", last_good], timeout=300)
    checks.append(("... and it continues with a smaller time.dt", resumed.returncode == 0 and
                   read_summary(os.path.join(out, "failing"))["simulated_time"] >= 0.04 - 1e-9, resumed.stderr[-300:]))
    # one layer of water: no particle off the free surface, so no n/n0 of the interior: summary.json
    # stays JSON (read strictly: NaN is refused) with null for those figures
    thin = os.path.join(out, "one_layer")
    layer = run(args, [args.case, "-output_dir", thin, "-fluid_depth", "0.03", "-time_end", "0.004"], timeout=300)
    try:
        s = read_summary(thin) if layer.returncode == 0 else {}
        detail = {k: s.get(k, "missing") for k in ("min_number_density_ratio", "mean_number_density_ratio_first_step")}
        ok = layer.returncode == 0 and all(v is None for v in detail.values())
    except ValueError as e:
        ok, detail = False, str(e)
    checks.append(("a run without interior fluid writes strict JSON, null where a figure has no value", ok, str(detail)))
    # a case file whose name holds a quote: summary.json names it, escaped as JSON needs
    quoted = write(os.path.join(out, 'quote"d.yaml'), case_text)
    named = os.path.join(out, "quoted_name")
    r = run(args, [quoted, "-output_dir", named, "-time_end", "0.002"], timeout=300)
    try:
        name = read_summary(named).get("case") if r.returncode == 0 else f"exit {r.returncode}: {r.stderr[-200:]}"
    except ValueError as e:
        name = str(e)
    checks.append(("a case name with a quote is written as valid JSON", name == 'quote"d', repr(name)))
    rerun = run(args, [args.case, "-output_dir", valid, "-time_end", "0.004"], timeout=300, force=False)
    checks.append(one_line("output folder that holds a finished run (no -force)", rerun,
                           f"output folder '{valid}' holds a finished run"))
    small = os.path.join(out, "small_fs")
    why_not = small_file_system(small, "2m")
    if why_not:
        print(f"SKIP: disk full during a checkpoint or a field write ({why_not})")
        return checks
    try:
        checks += disk_full_checks(args, small)
    finally:
        subprocess.run(["umount", small], capture_output=True)
    return checks


def check_rank_invariance(args):
    """The case on each of --rank-list's rank counts (the extra options given to each): every probe
    sample within --pa-tolerance of the first count's run, the same sample and particle counts."""
    runs = {}
    checks = []
    rank_counts = [int(n) for n in args.rank_list.split(",")]
    for ranks in rank_counts:
        out = os.path.join(args.out, f"np{ranks}")
        os.makedirs(out, exist_ok=True)
        result = run(argparse.Namespace(**{**vars(args), "ranks": ranks}), [args.case, "-output_dir", out] + args.extra,
                     timeout=1200)
        checks.append((f"{ranks} rank(s): run exits 0", result.returncode == 0, result.stderr[-300:]))
        if result.returncode == 0:
            runs[ranks] = (probe_columns(out), read_summary(out))
    if rank_counts[0] not in runs:
        return checks
    reference, summary = runs[rank_counts[0]]
    for ranks in rank_counts[1:]:
        if ranks not in runs:
            continue
        mine, mine_summary = runs[ranks]
        same_rows = len(mine["time"]) == len(reference["time"])
        checks.append((f"{ranks} ranks: same sample count", same_rows, f"{len(mine['time'])} vs {len(reference['time'])}"))
        worst, where = 0.0, "none"
        for name in reference:
            if name == "time" or not same_rows:
                continue
            for t, a, b in zip(reference["time"], reference[name], mine[name]):
                if abs(a - b) > worst:
                    worst, where = abs(a - b), f"{name} at t = {t:.6f} s"
        print(f"ranks: {ranks} ranks against {rank_counts[0]}: largest probe difference {worst:.4f} Pa ({where}); "
              f"repartitions {mine_summary['repartitions']}")
        checks.append((f"{ranks} ranks: probes within {args.pa_tolerance} Pa of {rank_counts[0]} rank(s)", same_rows and worst <= args.pa_tolerance,
                       f"{worst:.4f} Pa at {where}"))
        for key in ("fluid_particles", "wall_particles", "particles_lost"):
            checks.append((f"{ranks} ranks: {key} as on {rank_counts[0]} rank(s)", mine_summary[key] == summary[key],
                           f"{mine_summary[key]} vs {summary[key]}"))
    return checks


def step_numbers(text, marker):
    """The step numbers of the run's lines "step N..." that contain marker."""
    steps = set()
    for line in text.splitlines():
        words = line.replace("mpslosh: warning:", "").replace(",", " ").split()
        if marker in line and len(words) > 1 and words[0] == "step" and words[1].isdigit():
            steps.add(int(words[1]))
    return steps


def check_retry_after_repartition(args):
    """A step that repartitioned and failed is taken again: the run completes, nothing lost."""
    out = os.path.join(args.out, f"np{args.ranks}")
    result = run(args, [args.case, "-output_dir", out] + args.extra, timeout=900)
    text = result.stdout + result.stderr
    retried = step_numbers(text, "taking the step again")
    repartitioned = step_numbers(text, "repartitioned")
    both = sorted(retried & repartitioned)
    said = [line for line in result.stderr.splitlines() if line.startswith("mpslosh:")] or [""]
    checks = [(f"{args.ranks} ranks: run exits 0", result.returncode == 0, said[-1][:300]),
              ("a step that repartitioned was taken again", bool(both),
               f"retried steps {sorted(retried)[:8]}, of them repartitioned {both[:8]}")]
    if result.returncode == 0:
        s = read_summary(out)
        checks.append(("completed with no particle lost", s["completed"] and s["particles_lost"] == 0,
                       f"completed {s['completed']}, lost {s['particles_lost']}, retries {s['step_retries']}, "
                       f"repartitions {s['repartitions']}"))
    return checks


def check_dry_run(args):
    """-dry_run's counts against a one-step run of the same case; no output folder written."""
    dry_dir = os.path.join(args.out, "dry")
    result = run(args, [args.case, "-dry_run", "-output_dir", dry_dir] + args.extra, timeout=600, force=False)
    checks = [("-dry_run exits 0", result.returncode == 0, result.stderr.strip()[-300:])]
    try:
        layout = json.loads(result.stdout)
    except ValueError:
        return checks + [("-dry_run prints one JSON object", False, result.stdout[:300])]
    checks.append(("-dry_run writes no file", not os.path.exists(dry_dir), dry_dir))
    step_dir = os.path.join(args.out, "one_step")
    r = run(args, [args.case, "-output_dir", step_dir, "-time_end", "1e-4", "-time_dt", "1e-4"] + args.extra, timeout=600)
    if r.returncode != 0:
        return checks + [("a one-step run exits 0", False, r.stderr.strip()[-300:])]
    summary = read_summary(step_dir)
    for key in ("fluid_particles", "wall_particles", "wall_pressure_particles", "dummy_particles", "ranks"):
        checks.append((f"{key} as the run's summary.json", layout.get(key) == summary[key], f"{layout.get(key)} vs {summary[key]}"))
    per_rank = layout.get("per_rank", [])
    checks.append(("one per_rank entry a rank", len(per_rank) == args.ranks, str(len(per_rank))))
    for kind, key in (("fluid", "fluid_particles"), ("dummy", "dummy_particles")):
        total = sum(r[kind] for r in per_rank)
        checks.append((f"per-rank {kind} counts add up", total == layout.get(key), f"{total} vs {layout.get(key)}"))
    checks.append(("every rank has ghosts", all(r["ghosts"] > 0 for r in per_rank) or args.ranks == 1, str(per_rank)))
    return checks


def check_reference(args):
    os.makedirs(args.out, exist_ok=True)
    meta = json.load(open(os.path.splitext(args.reference)[0] + ".json"))
    result = run(args, [args.case, "-output_dir", args.out] + args.extra, timeout=1200)
    checks = [("run exits 0", result.returncode == 0, result.stderr[-500:])]
    if result.returncode != 0:
        return checks
    reference, mine = probe_columns(args.reference), probe_columns(args.out)
    rows, reference_rows = len(mine["time"]), len(reference["time"])
    checks.append(("same sample count", rows == reference_rows, f"{rows} vs {reference_rows}"))
    worst, where = 0.0, ""
    for i in range(min(rows, reference_rows)):
        for name in reference:
            if name == "time":
                continue
            d = abs(reference[name][i] - mine[name][i])
            if d > worst:
                worst, where = d, f"{name} at t = {reference['time'][i]:.6f} s"  # as mpslosh writes it
    tolerance = meta["tolerance_pa"]
    print(f"reference: largest difference {worst:.4f} Pa ({where or 'none'}), tolerance {tolerance} Pa, "
          f"reference from commit {meta['commit']}")
    checks.append(("probe history matches the reference", worst <= tolerance, f"{worst:.4f} Pa"))
    return checks


def check_peak(args):
    """An impact in a time window against stored figures and bands (a .json: probe, window [t0, t1] s,
    impulse_pa_s and impulse_band_fraction, envelope_max_pa (the largest mean of envelope_bin_s bins)
    and envelope_band_fraction, centroid_time_s and time_band_s, commit, command). The single
    largest sample is printed, not checked: at the coarse spacing it moves by a factor of 2 with
    round-off (the .json's "why")."""
    os.makedirs(args.out, exist_ok=True)
    meta = json.load(open(args.reference))
    result = run(args, [args.case, "-output_dir", args.out, "-time_end", str(meta["window"][1])] + args.extra,
                 timeout=1200)
    checks = [("run exits 0", result.returncode == 0, result.stderr[-500:])]
    if result.returncode != 0:
        return checks
    from mpslosh_py.metrics import impact_figures  # numpy: the peak check's only
    times, p = read_probe(os.path.join(args.out, "probes.csv"), meta["probe"])
    f = impact_figures(times, p, *meta["window"], meta["envelope_bin_s"])
    print(f"impact: {meta['probe']} in [{meta['window'][0]}, {meta['window'][1]}] s: impulse {f['impulse']:.1f} Pa s "
          f"(stored {meta['impulse_pa_s']:.1f}), centroid {f['centroid']:.4f} s (stored {meta['centroid_time_s']:.4f}), "
          f"{1000 * meta['envelope_bin_s']:g} ms envelope {f['envelope']:.0f} Pa at {f['envelope_at']:.3f} s "
          f"(stored {meta['envelope_max_pa']:.0f}), largest sample {f['peak']:.0f} Pa at {f['peak_at']:.3f} s; "
          f"commit {meta['commit']}")
    def within(value, stored, fraction):
        return abs(value / stored - 1) <= fraction, f"{value:.1f} against {stored:.1f}: {100 * (value / stored - 1):+.1f} % (band {100 * fraction:.0f} %)"
    checks.append(("impulse within the stored band", *within(f["impulse"], meta["impulse_pa_s"],
                                                             meta["impulse_band_fraction"])))
    checks.append(("envelope maximum within the stored band", *within(f["envelope"], meta["envelope_max_pa"],
                                                                      meta["envelope_band_fraction"])))
    checks.append(("centroid time within the stored band",
                   abs(f["centroid"] - meta["centroid_time_s"]) <= meta["time_band_s"], f"{f['centroid']:.4f} s"))
    return checks


def check_stress(args):
    resonant = [args.case, "-motion_omega", "5.389", "-time_courant", "0"]
    checks = []
    # at 20 times the case's dt the first step's fall, g dt^2 = 0.63 l0, is more than the halo
    # allows (0.375 l0): it must be retried whatever the scheme (the paper's already failed at 4 times)
    for name, dt, end in (("resonant", "0.004", "1.0"), ("resonant_dt20x", "0.04", "0.3")):
        folder = os.path.join(args.out, name)
        r = run(args, resonant + ["-time_dt", dt, "-time_end", end, "-output_dir", folder], timeout=600)
        s = read_summary(folder) if r.returncode == 0 else None
        detail = (f"exit {r.returncode}" + (f", lost {s['particles_lost']}, n/n0 {s['min_number_density_ratio']:.3f}"
                  f"-{s['max_number_density_ratio']:.3f}, retries {s['step_retries']}, max speed {s['max_velocity']:.2f} m/s"
                  if s else f": {r.stderr[-300:]}"))
        ok = s is not None and s["completed"] and s["particles_lost"] == 0
        if name == "resonant":
            ok = ok and 0.75 <= s["min_number_density_ratio"] and s["max_number_density_ratio"] <= 1.25
            checks.append(("Case A at resonance, twice its dt, 1 s: completes, none lost, n/n0 bounded", ok, detail))
        else:
            ok = ok and s["step_retries"] > 0 and "taking the step again" in r.stdout
            checks.append(("Case A at resonance, twenty times its dt: failing steps are retried and it completes", ok, detail))
    still = os.path.join(os.path.dirname(args.case), "hydrostatic_coarse.yaml")
    blow_up = os.path.join(args.out, "blow_up")
    # the paper's scheme with the corrected gradient and no repulsion (the default is stable), its
    # density term's tau at the case's time.dt as the paper has it (the default 0.125 l0 / sqrt(g d)
    # is 4e-3 s here and damps the blow-up out)
    r = run(args, [still, "-mps_gradient", "corrected", "-mps_re_laplacian", "4.01", "-mps_surface_condition", "particles",
                   "-mps_repulsion_radius", "0", "-mps_collision_distance", "0.5", "-mps_density_time_scale", "1e-3",
                   "-mps_collision_relaxation", "step",
                   "-particles_spacing", "0.05", "-time_end", "3", "-output_dir", blow_up], timeout=600)
    check = one_line("a forced blow-up is stopped by the speed guard", r, "the flow has become unstable")
    saved = [l for l in r.stderr.splitlines() if "the last good step" in l and ".h5" in l]
    path = saved[0].split(" is in ")[1].split(":")[0] if saved else ""
    checks.append((check[0] + ", naming the last good step's checkpoint", check[1] and os.path.exists(path),
                   check[2] + f", checkpoint {path!r}"))
    return checks


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["hydrostatic", "dtchange", "choices", "errors", "reference", "peak", "energy", "stress",
                                         "ranks", "retry", "dryrun"])
    parser.add_argument("--reference", default=None)
    parser.add_argument("--run-options", default="", help="extra options of the run, e.g. '-time_end 0.3'")
    parser.add_argument("--exe", required=True)
    parser.add_argument("--case", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--tolerance", type=float, default=0.03)
    parser.add_argument("--first-tolerance", type=float, default=0.04)
    parser.add_argument("--rank-list", default="1,2,3", help="ranks: the rank counts, the first the reference")
    parser.add_argument("--pa-tolerance", type=float, default=1.0, help="ranks: largest probe difference (Pa)")
    parser.add_argument("--depth", type=float, default=0.25)
    parser.add_argument("--z", type=float, default=0.0575)
    parser.add_argument("--density", type=float, default=1000.0)
    parser.add_argument("--gravity", type=float, default=9.81)
    args = parser.parse_args()
    args.extra = args.run_options.split()
    modes = {"hydrostatic": check_hydrostatic, "dtchange": check_dt_change, "choices": check_model_choices, "errors": check_errors, "reference": check_reference, "peak": check_peak,
             "energy": check_energy, "stress": check_stress, "ranks": check_rank_invariance,
             "retry": check_retry_after_repartition, "dryrun": check_dry_run}
    checks = modes[args.mode](args)
    for name, ok, detail in checks:
        print(f"{'PASS' if ok else 'FAIL'}: {name} ({detail})")
    failed = sum(1 for _, ok, _ in checks if not ok)
    print(f"{len(checks) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

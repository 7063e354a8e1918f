#!/usr/bin/python3
"""Regression checks of mpslosh's output: HDF5 + XDMF, a real reader, restart and signals.

Needs numpy and h5py: run with Debian's /usr/bin/python3 (python3-numpy, python3-h5py).

  check_output.py xdmf --out DIR [run options]
      runs the case, then checks fields.xmf against the HDF5 files: valid XML, one time step
      per line of fields_index.csv, increasing times, and every referenced dataset exists with
      the stated dimensions and number type.
  check_output.py paraview --out DIR
      runs the case, opens fields.xmf with ParaView (pvpython scripts/paraview_read.py) and
      compares its point counts and pressure range of the last step with the HDF5 data and
      summary.json, and its points with the HDF5 tank-frame positions moved by the output's
      pose (output.frame earth, the default) or as they are (tank): fluid and wall sums of
      coordinates, and the tank outline's corners.
  check_output.py restart --out DIR
      runs 0 -> T, then 0 -> T/2 and a restart -> T into one folder, on --ranks ranks: the
      final particle states must be bitwise equal and the probe histories identical; then a
      restart of the T/2 checkpoint on 1 rank -> T must agree within --tolerance-pa.
  check_output.py signal --out DIR
      starts a long run, sends SIGUSR1 to mpirun after the first progress lines: the run must
      write a checkpoint, say so, exit 0 with "completed": false; a restart then finishes it.
  check_output.py kill --out DIR
      starts a long run with a checkpoint every 0.01 s, kills one rank (SIGKILL to the process,
      not to mpirun) after the second checkpoint: every rank must be gone within 30 s and mpirun
      must exit non-zero; a restart from the newest checkpoint to T must end bitwise equal to an
      uninterrupted run 0 -> T on the same ranks.
      With --expect-repartition, the restarted part must repartition at least once, so that the
      load balance's measure is checked to survive a restart.
Common: --exe, --case, --mpirun, --ranks, --time-end (T), --run-options (given to every run).
Last line: "N passed, M failed".
"""
import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import h5py
import numpy as np
from mpslosh_py.launch import mpi_env, mpirun_command
from mpslosh_py.readers import (checkpoint_particles, fields_index, output_fields, probe_matrix, read_resolved,
                                read_summary)

ENV = mpi_env(shared=True)
NUMBER_TYPES = {("Float", "8"): np.float64, ("Float", "4"): np.float32, ("Int", "8"): np.int64,
                ("Int", "4"): np.int32, ("UChar", "1"): np.uint8}


def command(args, ranks, extra):
    """A run from t = 0 may replace an earlier one in its folder (-force); a -restart needs none."""
    return mpirun_command(args.exe, ranks, [args.case] + args.run_options.split() + extra
                          + ([] if "-restart" in extra else ["-force"]), args.mpirun)


def run(args, extra, ranks=None, timeout=900):
    cmd = command(args, ranks or args.ranks, extra)
    print("+ " + " ".join(cmd), flush=True)
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=ENV)
    if result.returncode != 0:
        sys.stdout.write(result.stdout[-1500:] + result.stderr[-1500:])
    return result


def latest_checkpoint(folder):
    names = sorted(n for n in os.listdir(os.path.join(folder, "checkpoints")) if n.endswith(".h5"))
    return os.path.join(folder, "checkpoints", names[-1])


def check_xdmf_file(folder):
    """Every HDF5 DataItem of fields.xmf exists with its dimensions and type."""
    checks = []
    root = ET.parse(os.path.join(folder, "fields.xmf")).getroot()  # raises on invalid XML
    steps = root.findall("./Domain/Grid/Grid")
    index_rows = len(fields_index(folder))
    times = [float(s.find("Time").get("Value")) for s in steps]
    checks.append(("one XDMF time step per index line", len(steps) == index_rows > 0, f"{len(steps)} vs {index_rows}"))
    checks.append(("times increase", all(b > a for a, b in zip(times, times[1:])), str(times[:5])))
    bad, items = [], 0
    for item in root.iter("DataItem"):
        if item.get("Format") != "HDF":
            continue
        items += 1
        file_name, dataset = item.text.strip().split(":")
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        expected = NUMBER_TYPES[(item.get("NumberType"), item.get("Precision"))]
        path = os.path.join(folder, file_name)  # relative to the .xmf
        if not os.path.exists(path):
            bad.append(f"{file_name} missing")
            continue
        with h5py.File(path, "r") as h5:
            if dataset not in h5:
                bad.append(f"{item.text} missing")
            elif h5[dataset].shape != dims or h5[dataset].dtype != expected:
                bad.append(f"{item.text}: {h5[dataset].shape} {h5[dataset].dtype}, XDMF says {dims} {expected}")
    print(f"xdmf: {len(steps)} time steps, {items} HDF5 data items checked, {len(bad)} bad")
    checks.append(("every HDF5 data item exists with its dimensions and type", items > 0 and not bad, "; ".join(bad[:3])))
    return checks


def check_xdmf(args):
    result = run(args, ["-output_dir", args.out, "-time_end", str(args.time_end), "-output_every", str(args.every)])
    checks = [("run exits 0", result.returncode == 0, result.stderr[-300:])]
    checks = checks + check_xdmf_file(args.out) if result.returncode == 0 else checks
    return checks + check_output_after_restart(args)


def check_output_after_restart(args):
    """A run without field output to T/2, restarted to T with output every --every: an output at the
    restart's first step, then one per interval (the sampling clock moves on to the next multiple of the interval
    instead of firing every step until it has caught up with the time)."""
    folder, half = args.out + "_restart_output", args.time_end / 2
    first = run(args, ["-output_dir", folder, "-time_end", str(half), "-output_every", "0"])
    if first.returncode != 0:
        return [("a run without field output exits 0", False, first.stderr[-300:])]
    second = run(args, ["-output_dir", folder, "-restart", folder, "-time_end", str(args.time_end),
                        "-output_every", str(args.every)])
    if second.returncode != 0:
        return [("its restart with field output exits 0", False, second.stderr[-300:])]
    outputs = len(fields_index(folder))
    # the restart's first step (the checkpoint's run had no output clock), then each multiple in (T/2, T]
    expected = 1 + math.floor(args.time_end / args.every + 1e-9) - math.floor(half / args.every + 1e-9)
    print(f"xdmf: restart at {half} s with output every {args.every} s: {outputs} outputs")
    return [("a restart that starts field output writes one per interval", abs(outputs - expected) <= 1,
             f"{outputs} outputs, {expected} expected")]


def check_paraview(args):
    result = run(args, ["-output_dir", args.out, "-time_end", str(args.time_end), "-output_every", str(args.every)])
    checks = [("run exits 0", result.returncode == 0, result.stderr[-300:])]
    if result.returncode != 0:
        return checks
    reader = os.path.join(os.path.dirname(os.path.abspath(__file__)), "paraview_read.py")
    seen = None
    for attempt in range(2):  # platform notes: the reader very rarely fails to start; once more
        pv = subprocess.run([args.pvpython, reader, args.out], capture_output=True, text=True, timeout=300)
        lines = [l for l in pv.stdout.splitlines() if l.startswith("{")]
        if pv.returncode == 0 and lines:
            seen = json.loads(lines[-1])
            break
    checks.append(("pvpython reads fields.xmf", seen is not None, pv.stderr[-300:]))
    if seen is None:
        return checks
    summary = read_summary(args.out)
    last = fields_index(args.out)[-1]
    _, p_fluid, _, _, _ = output_fields(args.out, last)
    fluid, wall = seen["leaves"][0], seen["leaves"][1]
    print(f"paraview: {seen['times']} times, last t = {seen['last_time']}; fluid {fluid['points']} points, "
          f"P in [{fluid['pressure_range'][0]:.3f}, {fluid['pressure_range'][1]:.3f}] Pa; wall {wall['points']} points; "
          f"HDF5: fluid P in [{p_fluid.min():.3f}, {p_fluid.max():.3f}] Pa; summary: {summary['fluid_particles']} fluid")
    checks.append(("ParaView's fluid points = summary's fluid_particles", fluid["points"] == summary["fluid_particles"],
                   f"{fluid['points']} vs {summary['fluid_particles']}"))
    checks.append(("ParaView's wall points = wall_pressure_particles", wall["points"] == summary["wall_pressure_particles"],
                   f"{wall['points']} vs {summary['wall_pressure_particles']}"))
    checks.append(("ParaView's last time = the last output", abs(seen["last_time"] - float(last["time"])) < 1e-9,
                   f"{seen['last_time']} vs {last['time']}"))
    same = np.allclose(fluid["pressure_range"], [p_fluid.min(), p_fluid.max()], rtol=0, atol=1e-9)
    checks.append(("ParaView's fluid pressure range = the HDF5 data's", same, str(fluid["pressure_range"])))
    dimensions = summary.get("dimensions", 3)
    corners = 4 if dimensions == 2 else 8  # a quadrilateral in the x-z plane, or a hexahedron
    tank = seen["leaves"][2] if len(seen["leaves"]) > 2 else None
    checks.append((f"ParaView's tank outline has {corners} corners ({dimensions}D)",
                   tank is not None and tank["points"] == corners and tank["cells"] == 1,
                   str(tank and (tank["points"], tank["cells"]))))
    if dimensions == 2:
        y_min, y_max = fluid["bounds"][2], fluid["bounds"][3]
        checks.append(("2D: ParaView's fluid points all lie in one x-z plane", y_min == y_max, f"y in [{y_min}, {y_max}]"))
    return checks + check_paraview_frame(args.out, seen["leaves"], last, dimensions)


def tank_corners(size, dimensions):
    """The tank outline's corners as fields.xmf lists them (tank frame)."""
    lx, ly, lz = size
    if dimensions == 2:
        y = 0.5 * ly
        return np.array([[0, y, 0], [lx, y, 0], [lx, y, lz], [0, y, lz]], dtype=float)
    return np.array([[0, 0, 0], [lx, 0, 0], [lx, ly, 0], [0, ly, 0], [0, 0, lz], [lx, 0, lz], [lx, ly, lz],
                     [0, ly, lz]], dtype=float)


def check_paraview_frame(folder, leaves, last, dimensions):
    """ParaView's points against the HDF5 tank-frame positions of the last output, moved by its
    pose X = c + T + R (r - c) in the earth frame: fluid and wall coordinate sums, tank corners."""
    config = read_resolved(os.path.join(folder, "case_resolved.yaml"))
    frame = config.get("output", {}).get("frame", "earth")
    fluid_r, _, wall_r, _, pose = output_fields(folder, last)
    rotation, center = np.reshape(pose["rotation"], (3, 3)), pose["center"]

    def shown(r):
        return center + pose["translation"] + (r - center) @ rotation.T if frame == "earth" else r

    size = [config["tank"][k] for k in ("length", "width", "height")]
    expected = {"fluid": shown(fluid_r).sum(axis=0), "wall": shown(wall_r).sum(axis=0)}
    angle = np.degrees(np.arccos(np.clip((np.trace(rotation) - 1) / 2, -1, 1)))
    print(f"paraview: frame {frame}, tank turned {angle:.3f} deg, moved {np.linalg.norm(pose['translation']):.4f} m")
    checks = []
    for leaf, name in zip(leaves, ("fluid", "wall")):
        got = np.array(leaf["points_sum"])
        scale = max(1.0, float(np.abs(expected[name]).max()))
        checks.append((f"{frame} frame: ParaView's {name} points = the HDF5 positions as shown (sums)",
                       np.allclose(got, expected[name], rtol=0, atol=1e-9 * scale), f"{got} vs {expected[name]}"))
    corners = shown(tank_corners(size, dimensions))
    tank = leaves[2] if len(leaves) > 2 else {}
    got = np.array(tank.get("corners") or [])
    checks.append((f"{frame} frame: ParaView's tank corners = the outline as shown",
                   got.shape == corners.shape and np.allclose(got, corners, rtol=0, atol=1e-9),
                   f"{got.tolist()[:2]} vs {corners.tolist()[:2]}"))
    return checks


def check_restart(args):
    T, half = args.time_end, args.time_end / 2
    full, split, moved = (os.path.join(args.out, n) for n in ("full", "split", "to_one_rank"))
    checks = []
    r1 = run(args, ["-output_dir", full, "-time_end", str(T)])
    r2 = run(args, ["-output_dir", split, "-time_end", str(half)])
    half_checkpoint = latest_checkpoint(split) if r2.returncode == 0 else None
    repartitions_at_half = read_summary(split)["repartitions"] if r2.returncode == 0 else None
    r3 = run(args, ["-output_dir", split, "-time_end", str(T), "-restart", split])
    shutil.rmtree(moved, ignore_errors=True)  # a restart continues what its folder holds: start it empty
    r4 = run(args, ["-output_dir", moved, "-time_end", str(T), "-restart", half_checkpoint or split], ranks=1)
    ok = all(r.returncode == 0 for r in (r1, r2, r3, r4))
    checks.append(("all four runs exit 0", ok, ""))
    if not ok:
        return checks
    checks.append(("the restart says where it continues", "mpslosh: restart from" in r3.stdout, r3.stdout[:300]))
    a, b, c = (checkpoint_particles(latest_checkpoint(d)) for d in (full, split, moved))
    differing = [k for k in a if not np.array_equal(a[k], b[k])]
    print(f"restart on {args.ranks} ranks: fields differing bitwise from the uninterrupted run: {differing or 'none'}")
    checks.append(("same ranks: final particle state bitwise equal", not differing, str(differing)))
    pa, pb, pc = probe_matrix(full), probe_matrix(split), probe_matrix(moved)
    checks.append(("same ranks: probe history identical", pa.shape == pb.shape and np.array_equal(pa, pb),
                   f"{pa.shape} vs {pb.shape}"))
    tail = pa[pa[:, 0] > half + 1e-9]
    dp = float(np.max(np.abs(tail[:, 1:] - pc[:, 1:]))) if tail.shape == pc.shape else float("inf")
    dx = float(np.max(np.abs(a["position"] - c["position"])))
    print(f"restart {args.ranks} -> 1 rank: max probe difference {dp:.4f} Pa, max position difference {dx:.3e} m")
    checks.append((f"{args.ranks} -> 1 rank: probes within {args.tolerance_pa} Pa", dp <= args.tolerance_pa, f"{dp}"))
    checks.append((f"{args.ranks} -> 1 rank: same particles", np.array_equal(a["id"], c["id"]), ""))
    summary = read_summary(split)
    if args.expect_repartition:
        checks.append(("the restarted part repartitions", summary["repartitions"] > repartitions_at_half,
                       f"{summary['repartitions']} repartitions in all, {repartitions_at_half} before the restart"))
    checks.append(("the summary counts all steps", summary["steps"] == round(T / summary["dt"]), str(summary["steps"])))
    checks += older_checkpoint_refused(args, half_checkpoint)
    return checks


def older_checkpoint_refused(args, checkpoint):
    """A checkpoint of an older format (no /run/format_version, as before named fields) and one of
    another format version are each refused with one line naming the file and the versions."""
    checks = []
    for name, edit, expected in (
            ("an older version", lambda f: f.__delitem__("/run/format_version"), "older mpslosh (format version 1"),
            ("a newer version", lambda f: f["/run/format_version"].__setitem__(0, 99), "format version 99; this")):
        copy = os.path.join(args.out, "older", f"checkpoint_{name.split()[1]}.h5")
        os.makedirs(os.path.dirname(copy), exist_ok=True)
        with open(checkpoint, "rb") as src, open(copy, "wb") as dst:
            dst.write(src.read())
        with h5py.File(copy, "r+") as f:
            edit(f)
        r = run(args, ["-output_dir", os.path.join(args.out, "older"), "-time_end", str(args.time_end),
                       "-restart", copy])
        said = [line for line in r.stderr.splitlines() if line.startswith("mpslosh: error:")]
        ok = r.returncode == 1 and len(said) == 1 and expected in said[0] and copy in said[0]
        checks.append((f"a checkpoint of {name}: exit 1, one line naming it", ok, f"exit {r.returncode}: {said}"))
    return checks


def check_signal(args):
    out = args.out
    cmd = command(args, args.ranks, ["-output_dir", out, "-time_end", "100", "-output_progress_every", "1"])
    print("+ " + " ".join(cmd), flush=True)
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    started = time.time()
    lines = []
    while time.time() - started < 300:  # wait for a few steps
        line = proc.stdout.readline()
        lines.append(line)
        if line.startswith("step") and "/" in line and int(line.split()[1].split("/")[0]) >= 5:
            break
    proc.send_signal(signal.SIGUSR1)
    try:
        stdout, stderr = proc.communicate(timeout=300)
    except subprocess.TimeoutExpired:
        proc.kill()
        return [("the run stops after SIGUSR1", False, "still running after 300 s")]
    stdout = "".join(lines) + stdout
    checks = [("exit status 0 after SIGUSR1", proc.returncode == 0, stderr[-300:]),
              ("it says it wrote a checkpoint for SIGUSR1", "checkpoint (SIGUSR1)" in stdout, stdout[-300:])]
    summary = read_summary(out)
    checks.append(("summary says not completed", summary.get("completed") is False, str(summary.get("completed"))))
    stopped_step = summary["steps"]
    resumed = run(args, ["-output_dir", out, "-time_end", str((stopped_step + 3) * summary["dt"]), "-restart", out])
    summary = read_summary(out)
    print(f"signal: stopped at step {stopped_step}, resumed to step {summary['steps']}")
    checks.append(("the restart finishes the run", resumed.returncode == 0 and summary["completed"] is True, ""))
    # output.checkpoint_wall_minutes: at 1e-4 min (6 ms) every step is past the interval
    wall = run(args, ["-output_dir", os.path.join(out, "wall_clock"), "-time_end", str(4 * summary["dt"]),
                      "-output_checkpoint_wall_minutes", "1e-4"])
    said = wall.stdout.count("checkpoint (wall clock)")
    checks.append(("a wall-clock checkpoint interval writes checkpoints", wall.returncode == 0 and said >= 2,
                   f"exit {wall.returncode}, {said} wall-clock checkpoints"))
    return checks


def rank_processes(proc, exe):
    """PIDs of the ranks that mpirun `proc` started: its descendants running `exe`."""
    found, parents = [], [proc.pid]
    while parents:
        pid = parents.pop()
        try:
            with open(f"/proc/{pid}/task/{pid}/children") as f:
                children = [int(c) for c in f.read().split()]
        except OSError:
            continue
        for child in children:
            try:
                with open(f"/proc/{child}/cmdline", "rb") as f:
                    argv0 = f.read().split(b"\0")[0].decode()
            except OSError:
                continue
            if os.path.basename(argv0) == os.path.basename(exe):
                found.append(child)
            parents.append(child)
    return found


def check_kill(args):
    T, every = args.time_end, 0.01
    killed_dir, full_dir = os.path.join(args.out, "killed"), os.path.join(args.out, "full")
    cmd = command(args, args.ranks, ["-output_dir", killed_dir, "-time_end", "100", "-output_checkpoint_every",
                                     str(every), "-output_checkpoint_keep", "3"])
    print("+ " + " ".join(cmd), flush=True)
    shutil.rmtree(killed_dir, ignore_errors=True)  # an earlier run's checkpoints would end the wait at once
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=ENV)
    folder = os.path.join(killed_dir, "checkpoints")
    started = time.time()
    while time.time() - started < 600 and proc.poll() is None:
        if os.path.isdir(folder) and len([n for n in os.listdir(folder) if n.endswith(".h5")]) >= 2:
            break
        time.sleep(0.2)
    ranks = rank_processes(proc, args.exe)
    checks = [("the run is up with one process per rank", len(ranks) == args.ranks, f"{ranks}")]
    if not ranks:
        proc.kill()
        return checks
    time.sleep(0.5)  # into the next steps, between checkpoints
    os.kill(ranks[-1], signal.SIGKILL)
    killed_at = time.time()
    try:
        _, stderr = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        return checks + [("every rank ends within 30 s of the kill", False, "mpirun still running after 60 s")]
    def alive():
        return [pid for pid in ranks if os.path.exists(f"/proc/{pid}") and
                open(f"/proc/{pid}/stat").read().split()[2] != "Z"]
    while alive() and time.time() - killed_at < 30:  # mpirun may exit just before its ranks do
        time.sleep(0.1)
    ended = time.time() - killed_at
    print(f"kill: one rank killed; every rank gone {ended:.1f} s later, mpirun status {proc.returncode}")
    checks.append(("every rank ends within 30 s of the kill", ended <= 30 and not alive(), f"{ended:.1f} s, alive {alive()}"))
    checks.append(("mpirun exits non-zero", proc.returncode != 0, str(proc.returncode)))
    checkpoint = latest_checkpoint(killed_dir)
    restarted = os.path.join(args.out, "restarted")
    shutil.rmtree(restarted, ignore_errors=True)  # a restart continues what its folder holds: start it empty
    r1 = run(args, ["-output_dir", restarted, "-time_end", str(T), "-restart", checkpoint])
    r2 = run(args, ["-output_dir", full_dir, "-time_end", str(T)])
    checks.append(("the restart from the last checkpoint and the uninterrupted run exit 0",
                   r1.returncode == 0 and r2.returncode == 0, f"{r1.returncode}, {r2.returncode}"))
    if r1.returncode == 0 and r2.returncode == 0:
        a, b = checkpoint_particles(latest_checkpoint(full_dir)), checkpoint_particles(latest_checkpoint(restarted))
        differing = [k for k in a if not np.array_equal(a[k], b[k])]
        print(f"kill: restarted from {os.path.basename(checkpoint)}; fields differing bitwise at T: {differing or 'none'}")
        checks.append(("restart from the last checkpoint: final state bitwise equal", not differing, str(differing)))
    return checks


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["xdmf", "paraview", "restart", "signal", "kill"])
    parser.add_argument("--exe", required=True)
    parser.add_argument("--case", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("--pvpython", default="pvpython")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--time-end", type=float, default=0.1)
    parser.add_argument("--every", type=float, default=0.02, help="output.every of the xdmf/paraview runs")
    parser.add_argument("--tolerance-pa", type=float, default=0.5)
    parser.add_argument("--expect-repartition", action="store_true",
                        help="restart: the part after the restart must repartition")
    parser.add_argument("--run-options", default="", help="options given to every run, e.g. '-parallel_rebalance_interval 5'")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    checks = {"xdmf": check_xdmf, "paraview": check_paraview, "restart": check_restart, "signal": check_signal,
              "kill": check_kill}[args.mode](args)
    failed = 0
    for name, ok, detail in checks:
        print(f"{'PASS' if ok else 'FAIL'}: {name}" + ("" if ok else f" ({detail})"))
        failed += not ok
    print(f"{len(checks) - failed} passed, {failed} failed")
    sys.exit(1 if failed else 0)


main()

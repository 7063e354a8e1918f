#!/usr/bin/python3
"""scripts/estimate.py's particle counts against the executable's own (summary.json of a one-step run).

  check_estimate_counts.py --exe build/mpslosh --mpirun mpiexec --out DIR

Runs each case below for one step on 1 rank and compares fluid, first-layer wall and dummy counts
with `estimate.py CASE --counts-json`: equal, or the test fails naming the case. The cases cover a
tank that fits the lattice, sides that do not (roll_delorme_coarse), a fluid box (SPHERIC), and a
re_gradient that changes the number of wall layers, and two 2D runs (tank.dimensions 2). When src/motion/tank_lattice.cpp changes its
layout, this fails until estimate.py's wall_layers() / CENTRED_AXES follow. Last line: "N passed, M failed".
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CASES = [
    ("sway_kanglee_coarse.yaml", []),
    ("sway_kanglee_coarse.yaml", ["-particles_spacing", "0.05", "-mps_re_gradient", "3.1", "-mps_re_laplacian", "4.01"]),
    ("roll_delorme_coarse.yaml", []),
    ("roll_spheric10_coarse.yaml", []),
    ("hydrostatic_coarse.yaml", ["-particles_spacing", "0.03"]),
    ("roll_spheric10_coarse.yaml", ["-tank_dimensions", "2"]),
    ("roll_delorme_coarse.yaml", ["-tank_dimensions", "2", "-motion_roll_amplitude", "0"]),
]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--exe", required=True)
    p.add_argument("--mpirun", default="mpiexec")
    p.add_argument("--out", required=True)
    args = p.parse_args()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    passed = failed = 0
    for i, (name, opts) in enumerate(CASES):
        case = os.path.join(ROOT, "cases", name)
        out = os.path.join(args.out, f"case{i}")
        est = json.loads(subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "estimate.py"), case, *opts,
                                         "--counts-json"], check=True, capture_output=True, text=True).stdout)
        dt = subprocess.run([sys.executable, "-c", f"import yaml; print(yaml.safe_load(open('{case}'))['time']['dt'])"],
                            check=True, capture_output=True, text=True).stdout.strip()
        cmd = [args.mpirun, "-n", "1", args.exe, case, *opts, "-time_end", dt, "-output_every", "0", "-output_dir", out, "-force"]
        r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
        if r.returncode != 0:
            print(f"FAIL: {name} {' '.join(opts)}: mpslosh exit {r.returncode}: {r.stderr[-500:]}")
            failed += 1
            continue
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        got = {"fluid": s["fluid_particles"], "wall": s["wall_pressure_particles"], "dummy": s["dummy_particles"]}
        want = {k: est[k] for k in got}
        ok = got == want
        print(f"{'PASS' if ok else 'FAIL'}: {name} {' '.join(opts)}: mpslosh {got}, estimate.py {want} "
              f"({est['layers']} wall layers)")
        passed += ok
        failed += not ok
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

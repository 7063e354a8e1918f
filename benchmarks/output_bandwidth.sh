#!/usr/bin/env bash
# Write bandwidth of the HDF5 field output on RANKS ranks (default 2) for still water with about
# 207k fluid particles (l0 = 0.0069 m): STEPS steps (default 5) with a field output after every
# step, then the same steps with output.every 0 (no I/O). Prints bytes written, the Output stage
# time and MB/s. Not a test: the figures go to docs/performance.md.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
steps="${1:-5}"
ranks="${2:-2}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="${WORK:-$(mktemp -d)}"
end=$(/usr/bin/python3 -c "print($steps * 1e-3)")
common=("$root/cases/hydrostatic.yaml" -particles_spacing 0.0069 -time_end "$end")
mpirun -np "$ranks" "$root/build/mpslosh" "${common[@]}" -output_every 1e-3 -output_dir "$work/with_output" -force \
  > "$work/with_output.log" 2>&1
mpirun -np "$ranks" "$root/build/mpslosh" "${common[@]}" -output_every 0 -output_dir "$work/without_output" -force \
  > "$work/without_output.log" 2>&1
/usr/bin/python3 - "$work" <<'PY'
import glob, json, os, sys
work = sys.argv[1]
s = json.load(open(f"{work}/with_output/summary.json"))
n = json.load(open(f"{work}/without_output/summary.json"))
steps = glob.glob(f"{work}/with_output/fields/step_*.h5")
walls = glob.glob(f"{work}/with_output/fields/walls_*.h5")
step_bytes = sum(os.path.getsize(p) for p in steps)
wall_bytes = sum(os.path.getsize(p) for p in walls)
out = s["stage_seconds_max_rank"]["Output"]
print(f"{s['ranks']} ranks, {s['fluid_particles']} fluid + {s['wall_pressure_particles']} wall particles: "
      f"{len(steps)} outputs, {step_bytes / 1e6:.1f} MB of step files + {wall_bytes / 1e6:.1f} MB walls file")
print(f"Output stage {out:.2f} s: {(step_bytes + wall_bytes) / 1e6 / out:.0f} MB/s, "
      f"{out / len(steps):.3f} s per output")
stepping = sum(v for k, v in n["stage_seconds_max_rank"].items() if k not in ("Output", "Checkpoint"))
per_step = stepping / max(1, n["steps"])
print(f"without output: {n['wall_time_s']:.1f} s wall for {n['steps']} steps, stages {per_step:.2f} s per step; "
      f"with output after every step: {s['wall_time_s']:.1f} s")
print(f"output.every 0.05 at dt = {n['dt']}: {0.05 / n['dt']:.0f} steps per output, output share "
      f"{out / len(steps) / (out / len(steps) + 0.05 / n['dt'] * per_step) * 100:.2f} % of the run time")
PY

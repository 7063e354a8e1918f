#!/usr/bin/env bash
# The speed and memory targets of issue 11, measured: still water of about 90 000 fluid particles
# (cases/hydrostatic.yaml at l0 = 0.009 m: the sway tank) on 1 and 2 ranks at the paper's 4.01 l0
# and at 2.1 l0, the same water in a tank twice as tall, the SPHERIC Test 10 tank at l0 = 0.00775 m
# for 0.2 s (the DualSPHysics comparison of ../shared/notes/peer-dualsphysics.md) and the default
# case of scripts/run.sh. Each still-water variant runs REPEAT times, round-robin; prints medians.
#   benchmarks/step_targets.sh [REPEAT=3] [STEPS=5] [BINARY=build/mpslosh] [OUT=runs/step_targets]
# Per fluid particle-step: the step stages (summary.json stage_seconds_max_rank, without Output and
# Checkpoint) over steps and fluid particles, so the set-up is left out. Memory: peak RSS of the
# largest rank times the ranks, over the fluid particles. Not a test: time on a quiet machine.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
repeat="${1:-3}"; steps="${2:-5}"; binary="${3:-$root/build/mpslosh}"; out="${4:-$root/runs/step_targets}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
end=$(/usr/bin/python3 -c "print($steps * 1e-3)")
declare -A variants=(
  [np1_re4.01]="1 "
  [np2_re4.01]="2 "
  [np2_re2.1]="2 -mps_re_laplacian 2.1"
  [np2_re4.01_tall]="2 -tank_height 1.0"
)
: > "$out/still.txt"
for r in $(seq "$repeat"); do
  for name in np1_re4.01 np2_re4.01 np2_re2.1 np2_re4.01_tall; do
    set -- ${variants[$name]}
    ranks=$1; shift
    dir="$out/$name-$r"
    mpirun -np "$ranks" "$binary" "$root/cases/hydrostatic.yaml" -particles_spacing 0.009 -time_end "$end" \
      -output_every 0 -output_dir "$dir" -force "$@" > "$dir.log" 2>&1
    echo "$name $dir" >> "$out/still.txt"
  done
done
/usr/bin/python3 - "$out/still.txt" "$root/scripts" <<'PY'
import statistics, sys, collections
sys.path.insert(0, sys.argv[2])
from mpslosh_py import readers
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    name, d = line.split()
    c = readers.step_cost(d)
    runs[name].append((c["us_per_particle_step"], c["kb_per_particle"], c["ksp_iterations"], c["pressure_share"],
                       c["fluid_particles"]))
print(f"{'variant':18s} {'us/fluid p-step':>16s} {'KB/fluid p':>11s} {'KSP its':>8s} {'Pressure share':>15s}  (medians of {len(runs['np2_re4.01'])})")
med = {}
for name, rows in runs.items():
    m = [statistics.median(c) for c in zip(*rows)]
    med[name] = m
    print(f"{name:18s} {m[0]:16.1f} {m[1]:11.2f} {m[2]:8.2f} {100 * m[3]:14.0f} %   ({int(m[4])} fluid)")
print(f"speed-up 1 -> 2 ranks at 4.01 l0: {med['np1_re4.01'][0] / med['np2_re4.01'][0]:.2f}")
print(f"tank twice as tall against the sway tank, per step: {med['np2_re4.01_tall'][0] / med['np2_re4.01'][0] - 1:+.1%}")
PY
# SPHERIC Test 10 at the peer's spacing, 0.2 s, and the default case of run.sh (whole runs)
/usr/bin/time -f "%e s" -o "$out/spheric_0.2s.time" mpirun -np 2 "$binary" "$root/cases/roll_spheric10.yaml" \
  -particles_spacing 0.00775 -time_end 0.2 -output_every 0 -output_dir "$out/spheric_0.2s" -force > "$out/spheric_0.2s.log" 2>&1
echo "SPHERIC Test 10, l0 = 0.00775 m, 0.2 s, 2 ranks: $(cat "$out/spheric_0.2s.time") (mpirun, set-up included)"
/usr/bin/time -f "%e s" -o "$out/default_case.time" mpirun -np 2 "$binary" "$root/cases/sway_kanglee_coarse.yaml" \
  -output_every 0 -output_dir "$out/default_case" -force > "$out/default_case.log" 2>&1
echo "default case (cases/sway_kanglee_coarse.yaml, 5 s), 2 ranks: $(cat "$out/default_case.time")"

#!/usr/bin/env bash
# The default scheme against the paper's and the whole-row improved scheme on a quiet
# machine (run nothing else meanwhile): still water of 90 288 fluid particles for 5 steps on
# 2 ranks, REPEAT interleaved runs of each (median of the step stages per fluid particle-step),
# then the default case and SPHERIC Test 10 at l0 = 0.00775 m (0.2 s) as whole runs.
# Usage: benchmarks/scheme_timing.sh [REPEAT] [BINARY] [OUT]
# (docs/performance.md, "the default scheme against the paper's, and issue 11's targets again")
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
repeat="${1:-3}"; binary="${2:-$root/build/mpslosh}"; out="${3:-$root/runs/scheme_timing}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
paper="-mps_gradient conservative -mps_re_laplacian 4.01 -mps_surface_condition particles -mps_repulsion_radius 0 -mps_collision_distance 0.5"
default="-mps_gradient corrected_minimum -mps_re_laplacian 2.1 -mps_surface_condition half_layer -mps_repulsion_radius 1 -mps_collision_distance 0.9"
whole_row="-mps_gradient corrected_minimum -mps_re_laplacian 2.1 -mps_surface_condition half_layer -mps_repulsion_radius 0 -mps_collision_distance 0.5"
: > "$out/still.txt"
for k in $(seq "$repeat"); do
  for name in paper whole_row default; do
    dir="$out/still_${name}_$k"
    # shellcheck disable=SC2086
    mpirun -np 2 "$binary" "$root/cases/hydrostatic.yaml" -particles_spacing 0.009 -time_end 0.005 ${!name} \
      -output_every 0 -output_dir "$dir" -force > "$dir.log" 2>&1
    echo "$name $dir" >> "$out/still.txt"
  done
done
/usr/bin/python3 - "$out/still.txt" "$root/scripts" <<'PY'
import collections, statistics, sys
sys.path.insert(0, sys.argv[2])
from mpslosh_py import readers
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    name, d = line.split()
    c = readers.step_cost(d)
    runs[name].append((c["us_per_particle_step"], c["kb_per_particle"], c["ksp_iterations"]))
for name, rows in runs.items():
    us = [r[0] for r in rows]
    print(f"{name:10s} us per fluid particle-step {', '.join(f'{u:.2f}' for u in us)}: median {statistics.median(us):.2f}; "
          f"{statistics.median(r[1] for r in rows):.2f} KB per fluid particle; KSP {statistics.median(r[2] for r in rows):.1f}")
PY
/usr/bin/time -f "%e s" -o "$out/default_case.time" mpirun -np 2 "$binary" "$root/cases/sway_kanglee_coarse.yaml" \
  -output_every 0 -output_dir "$out/default_case" -force > "$out/default_case.log" 2>&1
echo "default case (cases/sway_kanglee_coarse.yaml, 5 s, 2 ranks): $(cat "$out/default_case.time")"
for name in default paper; do
  # shellcheck disable=SC2086
  /usr/bin/time -f "%e s" -o "$out/spheric_$name.time" mpirun -np 2 "$binary" "$root/cases/roll_spheric10.yaml" \
    -particles_spacing 0.00775 -time_end 0.2 ${!name} -output_every 0 -output_dir "$out/spheric_$name" -force > "$out/spheric_$name.log" 2>&1
  echo "SPHERIC Test 10, l0 = 0.00775 m, 0.2 s, 2 ranks, $name scheme: $(cat "$out/spheric_$name.time")"
done

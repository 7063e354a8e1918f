#!/usr/bin/env bash
# KSP iterations of the PPE against problem size: still water (cases/hydrostatic.yaml) from
# about 4 500 to 1 000 000 fluid particles, STEPS steps each on RANKS ranks; prints the mean and
# largest iteration count per size. Iteration counts do not depend on machine speed.
#   benchmarks/ksp_scaling.sh [STEPS=3] [RANKS=2] [OUT=runs/ksp_scaling] [extra mpslosh options...]
# MPSLOSH_BINARY (default build/mpslosh) names the executable.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
steps="${1:-3}"; ranks="${2:-2}"; out="${3:-$root/runs/ksp_scaling}"; shift $(( $# < 3 ? $# : 3 ))
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
end=$(/usr/bin/python3 -c "print($steps * 1e-3)")
printf "%10s %10s %10s %10s\n" "l0 (m)" "fluid" "KSP mean" "KSP max"
for l0 in 0.025 0.0125 0.009 0.006 0.0045 0.004; do
  dir="$out/l0_$l0"
  mpirun --oversubscribe -np "$ranks" "${MPSLOSH_BINARY:-$root/build/mpslosh}" "$root/cases/hydrostatic.yaml" -particles_spacing "$l0" \
    -time_end "$end" -output_every 0 -output_dir "$dir" -force "$@" > "$dir.log" 2>&1
  /usr/bin/python3 -c "
import json; s = json.load(open('$dir/summary.json'))
print(f\"{$l0:10g} {s['fluid_particles']:10d} {s['ksp_iterations_mean']:10.2f} {s['ksp_iterations_max']:10d}\")"
done

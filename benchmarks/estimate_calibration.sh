#!/usr/bin/env bash
# The runs behind scripts/estimate.py's measured figures, and the check of its predictions.
#   benchmarks/estimate_calibration.sh [OUT_DIR]     (about 5 minutes on 2 cores, up to 3.1 GB per rank)
# Calibration: the default sway case at l0 = 0.05, 0.025, 0.0125 m on 1 rank (0.0125 m twice)
# and at 0.025 and 0.0125 m on 2 ranks; `estimate.py --calibrate` fits the figures to paste into
# MEASURED in scripts/estimate.py. Check, three other cases of different size on 2 ranks: the coarse
# still water (4 480 fluid, 100 steps), the sway case at l0 = 0.01 m (70 000 fluid, 6 steps) and the
# paper's sway case (560 000 fluid, 3 steps); `estimate.py --check` prints predicted against measured
# wall time and peak memory per rank. Not a test: the figures go to docs/cluster.md.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$(mktemp -d)}"
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
exe="$root/build/mpslosh"
sway="$root/cases/sway_kanglee_coarse.yaml"
run() { local ranks="$1" dir="$2"; shift 2; echo "+ mpirun -np $ranks mpslosh $* -output_dir $out/$dir -force"
  mpirun -np "$ranks" "$exe" "$@" -output_dir "$out/$dir" -force >"$out/$dir.log" 2>&1; }
run 1 l050_np1 "$sway" -particles_spacing 0.05 -time_end 0.2 -output_every 0.05
run 1 l025_np1 "$sway" -particles_spacing 0.025 -time_end 0.06 -output_every 0.02
run 1 l0125_np1 "$sway" -particles_spacing 0.0125 -time_end 0.016 -output_every 0.008
run 2 l025_np2 "$sway" -particles_spacing 0.025 -time_end 0.06 -output_every 0.02
run 2 l0125_np2 "$sway" -particles_spacing 0.0125 -time_end 0.016 -output_every 0
run 1 l0125_np1b "$sway" -particles_spacing 0.0125 -time_end 0.016 -output_every 0
run 2 k1_hydro_coarse_np2 "$root/cases/hydrostatic_coarse.yaml" -time_end 0.1
run 2 k2_sway_l010_np2 "$sway" -particles_spacing 0.01 -time_end 0.012 -output_every 0
run 2 k3_sway_kanglee_np2 "$root/cases/sway_kanglee.yaml" -time_end 0.0015 -output_every 0
est="$root/scripts/estimate.py"
/usr/bin/python3 "$est" --calibrate "$out"/l050_np1 "$out"/l025_np1 "$out"/l0125_np1 "$out"/l0125_np1b "$out"/l025_np2 "$out"/l0125_np2
/usr/bin/python3 "$est" --check "$out"/k1_hydro_coarse_np2 "$out"/k2_sway_l010_np2 "$out"/k3_sway_kanglee_np2

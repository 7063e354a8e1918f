#!/usr/bin/env bash
# The cost of a 2D particle-step against a 3D one, and mpslosh against the SPH peer in 2D.
# Run on a quiet machine (nothing else running), from the repository root, after scripts/build.sh:
#
#   benchmarks/two_dimensional.sh OUT_DIR [PEER_SCRIPT]
#
# 1. Still water on 2 ranks, 0.1 s, alternately 3D (hydrostatic_coarse at l0 = 0.0125 m: 35 840
#    fluid particles) and 2D (hydrostatic_2d at l0 = 0.0025 m: 32 000), REPEATS times each; prints
#    each run's us per fluid particle-step (summary.json) and the medians.
# 2. With PEER_SCRIPT (the DualSPHysics 2D SPHERIC set-up of ../shared/notes/peer-dualsphysics.md,
#    a script that takes the end time and prints the solver's "Simulation Runtime"): the peer for
#    PEER_END s of the SPHERIC tank at dp = 0.002 m with the measured roll, then
#    cases/roll_spheric10_2d.yaml for the same time, REPEATS times; prints both wall times.
# Environment: REPEATS (default 3), PEER_END (default 0.2).
set -euo pipefail
out=${1:?usage: benchmarks/two_dimensional.sh OUT_DIR [PEER_SCRIPT]}
peer=${2:-}
repeats=${REPEATS:-3}
peer_end=${PEER_END:-0.2}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
exe=build/mpslosh

figure() { # DIR KEY: a number from summary.json
  /usr/bin/python3 -c "import json, sys; print(json.load(open(sys.argv[1] + '/summary.json'))[sys.argv[2]])" "$1" "$2"
}
median() { /usr/bin/python3 -c "import statistics, sys; print(statistics.median(float(v) for v in sys.argv[1:]))" "$@"; }

uptime
cost3=() cost2=()
for r in $(seq "$repeats"); do
  mpirun -np 2 $exe cases/hydrostatic_coarse.yaml -particles_spacing 0.0125 -time_end 0.1 -output_every 0 \
    -output_dir "$out/sw3d_$r" > "$out/sw3d_$r.log" 2>&1
  mpirun -np 2 $exe cases/hydrostatic_2d.yaml -particles_spacing 0.0025 -time_end 0.1 -output_every 0 \
    -output_dir "$out/sw2d_$r" > "$out/sw2d_$r.log" 2>&1
  cost3+=("$(figure "$out/sw3d_$r" us_per_particle_step)")
  cost2+=("$(figure "$out/sw2d_$r" us_per_particle_step)")
  echo "still water, run $r: 3D ${cost3[-1]} us, 2D ${cost2[-1]} us per fluid particle-step"
done
echo "medians: 3D $(median "${cost3[@]}") us, 2D $(median "${cost2[@]}") us per fluid particle-step"

[ -n "$peer" ] || exit 0
uptime
OUT="$out/peer" MOTION=measured TOUT=0.01 bash "$peer" "$peer_end" > "$out/peer.log" 2>&1
grep -E "Simulation Runtime|Steps of simulation" "$out/peer.log"
walls=()
for r in $(seq "$repeats"); do
  mpirun -np 2 $exe cases/roll_spheric10_2d.yaml -time_end "$peer_end" -output_dir "$out/spheric2d_$r" \
    > "$out/spheric2d_$r.log" 2>&1
  walls+=("$(figure "$out/spheric2d_$r" wall_time_s)")
  echo "mpslosh SPHERIC 2D, $peer_end s, run $r: ${walls[-1]} s, $(figure "$out/spheric2d_$r" steps) steps"
done
echo "mpslosh median: $(median "${walls[@]}") s"

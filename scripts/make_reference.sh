#!/usr/bin/env bash
# Regenerates the stored 1-rank reference of the 2-rank regression test
# (tests/data/sway_kanglee_coarse_0.3s_np1_probes.csv); record the commit in the .json beside it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out="$(mktemp -d)"
mpirun -np 1 "$root/build/mpslosh" "$root/cases/sway_kanglee_coarse.yaml" -time_end 0.3 -output_dir "$out" -force
cp "$out/probes.csv" "$root/tests/data/sway_kanglee_coarse_0.3s_np1_probes.csv"
echo "updated tests/data/sway_kanglee_coarse_0.3s_np1_probes.csv; set \"commit\" in its .json to $(git -C "$root" rev-parse --short HEAD)"

#!/usr/bin/env bash
# Benchmark of pressure-solver settings: the Pressure stage time (PETSc -log_view) and KSP
# iterations of a short still-water run, for each variant, REPEAT times; prints medians.
# Variants run interleaved (round-robin), so that machine noise hits all of them alike.
#   benchmarks/ppe_solver_options.sh [REPEAT=3] [STEPS=20] [SPACING=0.0125]
# cases/hydrostatic.yaml pins the paper's scheme (4.01 l0); SCHEME="..." adds options to every
# run, e.g. the default scheme's five (README, "The scheme"), so that its 2.1 l0 rows are timed.
# BINARY=... times another build. Not a test: timings go to docs/performance.md, never into ctest.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
repeat="${1:-3}"; steps="${2:-20}"; spacing="${3:-0.0125}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d)"
declare -A variants=(
  [default]=""
  [petsc_hypre_defaults]="-ppe_pc_hypre_boomeramg_coarsen_type Falgout -ppe_pc_hypre_boomeramg_interp_type classical -ppe_pc_hypre_boomeramg_P_max 0 -ppe_pc_hypre_boomeramg_agg_nl 0 -ppe_pc_hypre_boomeramg_strong_threshold 0.25"
  [setup_every_5]="-ppe_setup_every 5"
  [l1_jacobi_smoother]="-ppe_pc_hypre_boomeramg_relax_type_all l1scaled-Jacobi"
  [strong_threshold_0.7]="-ppe_pc_hypre_boomeramg_strong_threshold 0.7"
  [strong_threshold_0.25]="-ppe_pc_hypre_boomeramg_strong_threshold 0.25"
  [agg_nl_2]="-ppe_pc_hypre_boomeramg_agg_nl 2"
  [pmis]="-ppe_pc_hypre_boomeramg_coarsen_type PMIS"
  [P_max_2]="-ppe_pc_hypre_boomeramg_P_max 2"
)
scheme="${SCHEME:-}"
binary="${BINARY:-$root/build/mpslosh}"
dt=1e-3
end=$(/usr/bin/python3 -c "print($steps*$dt)")
for r in $(seq "$repeat"); do
  for name in "${!variants[@]}"; do
    out="$work/$name-$r"
    # shellcheck disable=SC2086
    mpirun -np 2 "$binary" "$root/cases/hydrostatic.yaml" -particles_spacing "$spacing" -time_end "$end" \
      -output_every 0 -output_dir "$out" -force -log_view $scheme ${variants[$name]} > "$out.log" 2>&1
    stage=$(awk '/^ *[0-9]+: *Pressure:/ {print $3}' "$out.log")
    iters=$(/usr/bin/python3 -c "import json;print(json.load(open('$out/summary.json'))['ksp_iterations_mean'])")
    echo "$name $r $stage $iters" >> "$work/results.txt"
  done
done
/usr/bin/python3 - "$work/results.txt" "$steps" "$spacing" "$work" <<'PY'
import statistics, sys, collections
rows = collections.defaultdict(list)
for line in open(sys.argv[1]):
    name, _, stage, iters = line.split()
    rows[name].append((float(stage), float(iters)))
base = statistics.median(s for s, _ in rows["default"])
print(f"{sys.argv[2]} steps of cases/hydrostatic.yaml at l0 = {sys.argv[3]} m on 2 ranks; medians of {len(rows['default'])} runs")
print(f"runs in {sys.argv[4]}")
print(f"{'variant':24s} {'Pressure stage (s)':>18s} {'per step (ms)':>14s} {'KSP its':>8s} {'vs default':>10s}")
for name, v in sorted(rows.items(), key=lambda kv: statistics.median(s for s, _ in kv[1])):
    s = statistics.median(x for x, _ in v); it = statistics.median(i for _, i in v)
    print(f"{name:24s} {s:18.2f} {1000 * s / int(sys.argv[2]):14.1f} {it:8.2f} {s / base:10.2f}")
PY

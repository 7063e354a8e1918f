#!/usr/bin/env bash
# Benchmark of pressure-solver settings: the Pressure stage time (PETSc -log_view) and KSP
# iterations of a short still-water run, for each variant, REPEAT times; prints medians.
# Variants run interleaved (round-robin), so that machine noise hits all of them alike.
#   benchmarks/ppe_solver_options.sh [REPEAT=3] [STEPS=20] [SPACING=0.0125]
# cases/hydrostatic.yaml pins the paper's scheme (4.01 l0); SCHEME="..." adds options to every
# run, e.g. the default scheme's five (docs/scheme.md), so that its 2.1 l0 rows are timed.
# BINARY=... times another build. CASE=... and RUN="..." time another case over a window of your
# choice instead (STEPS and SPACING are then ignored), e.g. 2D SPHERIC through its first impact:
#   CASE=cases/roll_spheric10_2d.yaml RUN="-restart DIR/checkpoints/checkpoint_N.h5 -time_end 2.45" \
#     benchmarks/ppe_solver_options.sh 3
# NP=... sets the rank count (2). Not a test: timings go to docs/performance.md, never into ctest.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
repeat="${1:-3}"; steps="${2:-20}"; spacing="${3:-0.0125}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d)"
declare -A variants=(
  [default]=""
  [petsc_hypre_defaults]="-ppe_pc_hypre_boomeramg_coarsen_type Falgout -ppe_pc_hypre_boomeramg_interp_type classical -ppe_pc_hypre_boomeramg_P_max 0 -ppe_pc_hypre_boomeramg_agg_nl 0 -ppe_pc_hypre_boomeramg_strong_threshold 0.25"
  [setup_every_2]="-ppe_setup_every 2"
  [setup_every_5]="-ppe_setup_every 5"
  [agg_nl_0]="-ppe_pc_hypre_boomeramg_agg_nl 0"
  [l1_jacobi_smoother]="-ppe_pc_hypre_boomeramg_relax_type_down l1scaled-Jacobi -ppe_pc_hypre_boomeramg_relax_type_up l1scaled-Jacobi"
  [strong_threshold_0.7]="-ppe_pc_hypre_boomeramg_strong_threshold 0.7"
  [strong_threshold_0.25]="-ppe_pc_hypre_boomeramg_strong_threshold 0.25"
  [agg_nl_2]="-ppe_pc_hypre_boomeramg_agg_nl 2"
  [pmis]="-ppe_pc_hypre_boomeramg_coarsen_type PMIS"
  [P_max_2]="-ppe_pc_hypre_boomeramg_P_max 2"
  [threshold_0.25_agg_nl_0]="-ppe_pc_hypre_boomeramg_strong_threshold 0.25 -ppe_pc_hypre_boomeramg_agg_nl 0"
  [threshold_0.25_pmis]="-ppe_pc_hypre_boomeramg_strong_threshold 0.25 -ppe_pc_hypre_boomeramg_coarsen_type PMIS"
)
scheme="${SCHEME:-}"
binary="${BINARY:-$root/build/mpslosh}"
ranks="${NP:-2}"
dt=1e-3
end=$(/usr/bin/python3 -c "print($steps*$dt)")
case_file="${CASE:-$root/cases/hydrostatic.yaml}"
window="${RUN:--particles_spacing $spacing -time_end $end}"
label="$steps steps of $(basename "$case_file") at l0 = $spacing m"
[ -n "${RUN:-}" ] && label="$(basename "$case_file") $RUN"
for r in $(seq "$repeat"); do
  for name in "${!variants[@]}"; do
    out="$work/$name-$r"
    # shellcheck disable=SC2086
    mpirun -np "$ranks" "$binary" "$case_file" $window \
      -output_every 0 -output_dir "$out" -force -log_view $scheme ${variants[$name]} > "$out.log" 2>&1
    stage=$(awk '/^ *[0-9]+: *Pressure:/ {print $3}' "$out.log")
    # solves and preconditioner applications in this run (a restart's summary counts all steps):
    # PETSc's CG applies it once per iteration and twice more a solve (checked: PCApply / solves - 2
    # equals summary.json's ksp_iterations_mean, 10.8, on 5 steps of the first run)
    steps_run=$(awk '/^KSPSolve / {print $2; exit}' "$out.log")
    iters=$(awk -v n="$steps_run" '/^PCApply / {printf "%.2f", $2 / n - 2; exit}' "$out.log")
    echo "$name $r $stage $iters $steps_run" >> "$work/results.txt"
  done
done
/usr/bin/python3 - "$work/results.txt" "$label" "$ranks" "$work" <<'PY'
import statistics, sys, collections
rows = collections.defaultdict(list)
for line in open(sys.argv[1]):
    name, _, stage, iters, steps = line.split()
    rows[name].append((float(stage), float(iters), int(steps)))
base = statistics.median(v[0] for v in rows["default"])
print(f"{sys.argv[2]} on {sys.argv[3]} ranks; medians of {len(rows['default'])} runs")
print(f"runs in {sys.argv[4]}")
print(f"{'variant':24s} {'Pressure stage (s)':>18s} {'per step (ms)':>14s} {'KSP its':>8s} {'steps':>6s} {'vs default':>10s}")
for name, v in sorted(rows.items(), key=lambda kv: statistics.median(x[0] for x in kv[1])):
    s = statistics.median(x[0] for x in v); it = statistics.median(x[1] for x in v); n = statistics.median(x[2] for x in v)
    print(f"{name:24s} {s:18.2f} {1000 * s / n:14.1f} {it:8.2f} {n:6.0f} {s / base:10.2f}")
PY

#!/usr/bin/env bash
# Submit a parameter sweep: a job array (slurm/sweep.sbatch), one task per value, and the job that
# collects the response curve once every task succeeded (slurm/collect.sbatch, afterok).
#   slurm/submit_sweep.sh CASE.yaml SWEEP_DIR --omega-ratios 0.6:1.4:9 [--sbatch "SBATCH OPTIONS"] [-- MPSLOSH OPTIONS]
#   slurm/submit_sweep.sh CASE.yaml SWEEP_DIR --values OPTION V1,V2,... [...]
# --omega-ratios FROM:TO:N sets motion_omega to N values from FROM to TO times the tank's first
# natural frequency omega_1 (linear theory, along the excited side). Run from the checkout (or
# set MPSLOSH_HOME); prints the array's and the collecting job's ids.
set -euo pipefail
home="${MPSLOSH_HOME:-$(cd "$(dirname "$0")/.." && pwd)}"
case_file="${1:?usage: submit_sweep.sh CASE.yaml SWEEP_DIR (--omega-ratios A:B:N | --values OPTION LIST) [--sbatch OPTS] [-- OPTIONS]}"
sweep_dir="${2:?SWEEP_DIR missing}"
shift 2
make_args=()
sbatch_opts=""
while [ $# -gt 0 ]; do
  case "$1" in
    --omega-ratios) make_args+=(--omega-ratios "$2"); shift 2 ;;
    --values) make_args+=(--values "$2" "$3"); shift 3 ;;
    --sbatch) sbatch_opts="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "submit_sweep.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
python="${MPSLOSH_PYTHON:-/usr/bin/python3}"
count="$("$python" "$home/scripts/sweep.py" make "$case_file" "$sweep_dir" "${make_args[@]}")"
# shellcheck disable=SC2086
array="$(MPSLOSH_HOME="$home" sbatch --parsable --array=0-$((count - 1)) $sbatch_opts "$home/slurm/sweep.sbatch" "$sweep_dir" "$@")"
array="${array%%;*}"
collect="$(MPSLOSH_HOME="$home" sbatch --parsable --dependency=afterok:"$array" "$home/slurm/collect.sbatch" "$sweep_dir")"
collect="${collect%%;*}"
echo "submit_sweep: ${count} tasks in array job ${array}; collecting job ${collect} (afterok:${array}); sweep in ${sweep_dir}/sweep.csv"

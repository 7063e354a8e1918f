#!/bin/bash
# One mpslosh case as a SLURM job, and the restart chain of a case that needs several jobs.
#   sbatch --ntasks=64 --mem-per-cpu=2G --time=12:00:00 slurm/mpslosh.sbatch CASE.yaml -output_dir runs/big [options]
# Submit from the mpslosh checkout (or set MPSLOSH_HOME); build there first (scripts/build.sh).
# scripts/estimate.py CASE.yaml --ranks N prints the --ntasks, --mem-per-cpu and --time to ask for.
# The site settings (modules, srun or mpirun, the stop margin) are in slurm/site.sh, all set by
# environment variables. The job log is mpslosh-<jobid>.out: its progress lines say step, time,
# wall time and the time left (`tail -f mpslosh-<jobid>.out`).
#
# Time limit: MPSLOSH_STOP_MARGIN s (default 300) before the job's limit, mpslosh gets SIGUSR1,
# writes a checkpoint and stops with "completed": false in summary.json. With -output_dir given
# and MPSLOSH_RESUBMIT=1 in the environment, the job then submits itself again with the same
# size and time limit and -restart OUTPUT_DIR, so a long run continues job after job (each job
# adds a line to OUTPUT_DIR/jobs.log). The chain stops when the case is done, when a job made no
# step, when a job fails, or after MPSLOSH_CHAIN_MAX jobs (default 50).
#SBATCH --job-name=mpslosh
#SBATCH --output=mpslosh-%j.out
#SBATCH --time=24:00:00
set -euo pipefail
case_file="${1:?usage: sbatch slurm/mpslosh.sbatch CASE.yaml [-output_dir DIR] [options]}"
shift
cd "${SLURM_SUBMIT_DIR:-.}"
# shellcheck source=slurm/site.sh
source "${MPSLOSH_HOME:-$PWD}/slurm/site.sh"
chain_index="${MPSLOSH_CHAIN_INDEX:-1}"
echo "mpslosh job ${SLURM_JOB_ID:-?}: ${SLURM_NTASKS:-?} ranks on ${SLURM_JOB_NODELIST:-?} (launcher ${MPSLOSH_LAUNCHER}), chain job ${chain_index}, case ${case_file} $*"

output_dir=""
args=("$@")
for ((i = 0; i + 1 < ${#args[@]}; i++)); do
  [ "${args[i]}" = "-output_dir" ] && output_dir="${args[i + 1]}"
done
steps_before="$( [ -n "$output_dir" ] && [[ " $* " == *" -restart "* ]] && mpslosh_summary_value "$output_dir" steps || true)"

status=0
mpslosh_launch "$case_file" "$@" || status=$?
[ -n "$output_dir" ] || { echo "mpslosh job: exit status ${status}"; exit "$status"; }
completed="$(mpslosh_summary_value "$output_dir" completed)"
steps="$(mpslosh_summary_value "$output_dir" steps)"
simulated="$(mpslosh_summary_value "$output_dir" simulated_time)"
echo "job ${SLURM_JOB_ID:-?} chain ${chain_index}: exit ${status}, steps ${steps_before:-0} -> ${steps:-?}, t = ${simulated:-?} s, completed ${completed:-?}" >>"$output_dir/jobs.log"
echo "mpslosh job: exit status ${status}; steps ${steps_before:-0} -> ${steps:-?}, t = ${simulated:-?} s, completed ${completed:-?}"
[ "$status" -eq 0 ] || exit "$status"
[ "${MPSLOSH_RESUBMIT:-0}" = 1 ] && [ "$completed" = false ] || exit 0

if [ -z "$steps" ] || [ "${steps}" -le "${steps_before:-0}" ]; then
  echo "mpslosh job: no step made in this job (steps ${steps:-?}); not resubmitting: give a longer time limit or a smaller MPSLOSH_STOP_MARGIN"
  exit 1
fi
if [ "$chain_index" -ge "${MPSLOSH_CHAIN_MAX:-50}" ]; then
  echo "mpslosh job: ${chain_index} jobs in the chain, MPSLOSH_CHAIN_MAX; not resubmitting (continue with -restart ${output_dir})"
  exit 1
fi
restart_args=("$@")
[[ " $* " == *" -restart "* ]] || restart_args+=(-restart "$output_dir")
limit="$(squeue -h -j "$SLURM_JOB_ID" -o %l 2>/dev/null | head -n 1)"
time_arg=()
[ -n "$(mpslosh_seconds "$limit")" ] && time_arg=(--time="$limit")
# $0 is SLURM's spooled copy: submit the script from the checkout, with this job's size and limit
next="$(sbatch --parsable --nodes="${SLURM_JOB_NUM_NODES:-1}" --ntasks="${SLURM_NTASKS:-1}" "${time_arg[@]}" \
  --export=ALL,MPSLOSH_CHAIN_INDEX=$((chain_index + 1)) "$MPSLOSH_HOME/slurm/mpslosh.sbatch" "$case_file" "${restart_args[@]}")"
echo "mpslosh job: not finished at t = ${simulated} s; submitted job ${next} (chain job $((chain_index + 1))) with -restart ${output_dir}"

#!/bin/bash
# SLURM batch script for a large mpslosh case.
#   sbatch --nodes=2 --ntasks-per-node=32 slurm/mpslosh.sbatch CASE.yaml -output_dir runs/big [options]
# Build first on the cluster (scripts/build.sh). The job log is mpslosh-<jobid>.out.
#
# Time limit: SLURM sends SIGUSR1 to every task 5 minutes before the limit (--signal below);
# mpslosh then writes a checkpoint and stops with "completed": false in summary.json. With
# -output_dir given and MPSLOSH_RESUBMIT=1 in the environment, the job then submits itself
# again with -restart OUTPUT_DIR, so a long run continues job after job. Set the margin to
# more than one step plus one checkpoint write of the case.
#SBATCH --job-name=mpslosh
#SBATCH --output=mpslosh-%j.out
#SBATCH --time=24:00:00
#SBATCH --signal=USR1@300
set -euo pipefail
case_file="${1:?usage: sbatch slurm/mpslosh.sbatch CASE.yaml [-output_dir DIR] [options]}"
shift
cd "${SLURM_SUBMIT_DIR:-.}"
echo "mpslosh job ${SLURM_JOB_ID:-?}: ${SLURM_NTASKS:-?} ranks on ${SLURM_JOB_NODELIST:-?}, case ${case_file} $*"
srun build/mpslosh "$case_file" "$@"

output_dir=""
args=("$@")
for ((i = 0; i + 1 < ${#args[@]}; i++)); do
  [ "${args[i]}" = "-output_dir" ] && output_dir="${args[i + 1]}"
done
if [ -n "$output_dir" ] && [ "${MPSLOSH_RESUBMIT:-0}" = 1 ] && grep -q '"completed": false' "$output_dir/summary.json"; then
  restart_args=("$@")
  [[ " $* " == *" -restart "* ]] || restart_args+=(-restart "$output_dir")
  echo "mpslosh: not finished; resubmitting with -restart $output_dir"
  # $0 is SLURM's spooled copy: submit the script from the repository, with this job's size
  sbatch --nodes="${SLURM_JOB_NUM_NODES:-1}" --ntasks="${SLURM_NTASKS:-1}" "${MPSLOSH_SBATCH:-slurm/mpslosh.sbatch}" \
    "$case_file" "${restart_args[@]}"
fi

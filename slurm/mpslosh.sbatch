#!/bin/bash
# SLURM batch script for a large mpslosh case.
#   sbatch --nodes=2 --ntasks-per-node=32 slurm/mpslosh.sbatch cases/sway_kanglee_coarse.yaml [options]
# Build first on the cluster (scripts/build.sh). Output goes to the case's output.dir unless
# -output_dir is given; the job log is mpslosh-<jobid>.out.
#SBATCH --job-name=mpslosh
#SBATCH --output=mpslosh-%j.out
#SBATCH --time=24:00:00
set -euo pipefail
case_file="${1:?usage: sbatch slurm/mpslosh.sbatch CASE.yaml [options]}"
shift
cd "${SLURM_SUBMIT_DIR:-.}"
echo "mpslosh job ${SLURM_JOB_ID:-?}: ${SLURM_NTASKS:-?} ranks on ${SLURM_JOB_NODELIST:-?}, case ${case_file}"
srun build/mpslosh "$case_file" "$@"

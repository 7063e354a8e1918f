#!/bin/bash
# The collecting job of a sweep (slurm/submit_sweep.sh submits it with --dependency=afterok on
# the array): scripts/sweep.py collect writes SWEEP_DIR/response.csv (the peak pressure of every
# excitation period of every task) and SWEEP_DIR/response.png (the response curve).
#   sbatch --dependency=afterok:ARRAY_JOB slurm/collect.sbatch SWEEP_DIR [--probe P]
#SBATCH --job-name=mpslosh-collect
#SBATCH --output=mpslosh-collect-%j.out
#SBATCH --ntasks=1
#SBATCH --time=0:30:00
set -euo pipefail
sweep_dir="${1:?usage: sbatch slurm/collect.sbatch SWEEP_DIR [--probe NAME]}"
shift
cd "${SLURM_SUBMIT_DIR:-.}"
# shellcheck source=slurm/site.sh
source "${MPSLOSH_HOME:-$PWD}/slurm/site.sh"
echo "mpslosh collect ${SLURM_JOB_ID:-?}: ${sweep_dir}"
"$MPSLOSH_PYTHON" "$MPSLOSH_HOME/scripts/sweep.py" collect "$sweep_dir" "$@"

#!/bin/bash
# One task of a parameter sweep as a SLURM job array: task i runs row i of SWEEP_DIR/sweep.csv
# (case, option, value) into SWEEP_DIR/task_<i>. slurm/submit_sweep.sh writes sweep.csv and
# submits this array and the collecting job (slurm/collect.sbatch, --dependency=afterok):
#   slurm/submit_sweep.sh cases/sway_kanglee_coarse.yaml runs/sweep --omega-ratios 0.6:1.4:9 \
#       --sbatch "--ntasks=4 --time=2:00:00" -- -time_end 10
# or by hand: sbatch --array=0-8 --ntasks=4 slurm/sweep.sbatch runs/sweep [mpslosh options].
# A task stopped by the time limit (MPSLOSH_STOP_MARGIN, slurm/site.sh) leaves a checkpoint;
# submitting the same task again (--array=3) continues it from there. Logs: mpslosh-sweep-<array>_<task>.out.
#SBATCH --job-name=mpslosh-sweep
#SBATCH --output=mpslosh-sweep-%A_%a.out
#SBATCH --time=24:00:00
set -euo pipefail
sweep_dir="${1:?usage: sbatch --array=0-N slurm/sweep.sbatch SWEEP_DIR [mpslosh options]}"
shift
cd "${SLURM_SUBMIT_DIR:-.}"
# shellcheck source=slurm/site.sh
source "${MPSLOSH_HOME:-$PWD}/slurm/site.sh"
task="${SLURM_ARRAY_TASK_ID:?not an array job: submit with --array}"
row="$(awk -F, -v t="$task" 'NR > 1 && $1 == t' "$sweep_dir/sweep.csv")"
[ -n "$row" ] || { echo "mpslosh sweep: no task ${task} in ${sweep_dir}/sweep.csv"; exit 1; }
IFS=, read -r _ case_file option value <<<"$row"
out="$sweep_dir/$(printf 'task_%03d' "$task")"
restart=()
[ "$(mpslosh_summary_value "$out" completed)" = false ] && restart=(-restart "$out")
echo "mpslosh sweep ${SLURM_ARRAY_JOB_ID:-?}_${task}: ${SLURM_NTASKS:-?} ranks on ${SLURM_JOB_NODELIST:-?}, ${case_file} -${option} ${value} ${restart[*]}"
status=0
mpslosh_launch "$case_file" -output_dir "$out" "-$option" "$value" "${restart[@]}" "$@" || status=$?
echo "mpslosh sweep task ${task}: exit status ${status}, completed $(mpslosh_summary_value "$out" completed), t = $(mpslosh_summary_value "$out" simulated_time) s"
if [ "$status" -eq 0 ] && [ "$(mpslosh_summary_value "$out" completed)" = false ]; then
  echo "mpslosh sweep task ${task}: stopped at the time limit; submit it again (--array=${task}) to continue"
  exit 1 # so that the collecting job (afterok) does not start on an unfinished sweep
fi
exit "$status"

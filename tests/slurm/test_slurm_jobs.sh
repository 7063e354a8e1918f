#!/usr/bin/env bash
# The job scripts of slurm/ on a real SLURM: starts a one-node SLURM by hand
# (tests/slurm/one_node_slurm.sh), submits the scripts unchanged (the site section set by
# environment variables) and checks what they did:
#   1. a small case (2 tasks, the default launcher mpirun), as the issue's new user submitted it:
#      completes; it is also the uninterrupted run the chain is compared with;
#   2. a three-task sweep array (1 task each, the default launcher mpirun) over 0.6, 1.0 and 1.4
#      omega_1 through slurm/submit_sweep.sh, and its collecting job (afterok): response.csv has
#      three rows, response.png and peaks.csv exist;
#   3. the restart chain (2 tasks, MPSLOSH_LAUNCHER=srun, i.e. srun --mpi=pmix, so that SIGUSR1
#      passes through srun as well as mpirun; MPSLOSH_RESUBMIT=1) of the same case with a one-minute
#      limit and a stop margin that leaves each job a fifth of run 1's wall time: at least three
#      jobs (two resumes), and a probe history equal, row for row, to run 1's.
# The daemons it started are stopped by PID on every exit (trap). Exit 77 (ctest skip) only when
# the daemons cannot start, saying why.
#   test_slurm_jobs.sh SOURCE_DIR MPSLOSH_EXE WORK_DIR
set -uo pipefail
src="$(cd "${1:?SOURCE_DIR}" && pwd)"
exe="$(cd "$(dirname "${2:?MPSLOSH_EXE}")" && pwd)/$(basename "$2")"
work="${3:?WORK_DIR}"
started=$(date +%s)
rm -rf "$work"
mkdir -p "$work/jobs"
work="$(cd "$work" && pwd)"

# shellcheck source=tests/slurm/one_node_slurm.sh
source "$src/tests/slurm/one_node_slurm.sh"
trap 'slurm_stop' EXIT
trap 'exit 130' INT TERM
if ! slurm_start "$work/slurm"; then
  echo "SKIP: the SLURM daemons cannot start here: $SLURM_FAILURE"
  exit 77
fi
echo "slurm: munged, slurmctld, slurmd started (PIDs ${SLURM_DAEMON_PIDS[*]}); $(sinfo -h -o '%N %c CPUs %T')"

export MPSLOSH_HOME="$src" MPSLOSH_EXE="$exe"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# ranks that wait yield the core: on a machine whose cores other runs share, Open MPI's busy
# polling otherwise made steps 17 times slower (0.6 s against 0.035 s)
export OMPI_MCA_mpi_yield_when_idle=1
unset MPSLOSH_LAUNCHER MPSLOSH_RESUBMIT MPSLOSH_STOP_MARGIN MPSLOSH_CHAIN_INDEX MPSLOSH_MODULES
cd "$work/jobs"
case_file="$src/cases/sway_kanglee_coarse.yaml"
# l0 = 0.05 m (560 fluid particles), 2.4 s of sloshing: 1 200 steps of 2 ms, seconds on 2 cores
# (0.8 s took 2.8 s with the default scheme on 958b864's build, too short for a chain of three jobs)
run_opts=(-particles_spacing 0.05 -time_end 2.4 -output_every 0 -output_progress_every 50)

failures=0
check() { # check NAME CONDITION-STATUS DETAIL
  if [ "$2" -eq 0 ]; then echo "PASS: $1"; else echo "FAIL: $1 ($3)"; failures=$((failures + 1)); fi
}
wait_for_jobs() { # wait_for_jobs SECONDS: until this SLURM has no job left
  local t0 n
  t0=$(date +%s)
  while :; do
    n="$(squeue -h 2>/dev/null | wc -l)"
    [ "$n" -eq 0 ] && return 0
    [ $(($(date +%s) - t0)) -ge "$1" ] && { echo "still $n jobs after $1 s:"; squeue; return 1; }
    sleep 0.5
  done
}
job_state() { # JobState=... ExitCode=... of a job (slurmctld keeps ended jobs for MinJobAge = 300 s)
  local line
  line="$(scontrol show job -o "$1" 2>/dev/null | head -n 1)"
  echo "$(grep -o 'JobState=[A-Z_]*' <<<"$line") $(grep -o ' ExitCode=[0-9:]*' <<<"$line")"
}
show_log() { # the job log, without the per-step progress lines
  echo "---- $1 ----"
  grep -v '^step ' "$1" | sed 's/^/    /'
  grep '^step ' "$1" | tail -n 1 | sed 's/^/    (last progress line) /'
}

# 1. the small case
small="$(sbatch --parsable --ntasks=2 --time=10 "$src/slurm/mpslosh.sbatch" "$case_file" \
  "${run_opts[@]}" -output_dir "$work/small")"
echo "submitted the small case: job $small"
# 2. the sweep array and its collecting job
sweep_out="$("$src/slurm/submit_sweep.sh" "$case_file" "$work/sweep" --omega-ratios 0.6:1.4:3 \
  --sbatch "--ntasks=1 --time=10" -- -particles_spacing 0.05 -time_end 0.3 -output_every 0)"
echo "$sweep_out"
array="$(sed -n 's/.*array job \([0-9]*\).*/\1/p' <<<"$sweep_out")"
collect="$(sed -n 's/.*collecting job \([0-9]*\).*/\1/p' <<<"$sweep_out")"
wait_for_jobs 240
check "the small case ends COMPLETED, exit 0" "$([[ "$(job_state "$small")" == *"COMPLETED"*"ExitCode=0:0" ]]; echo $?)" "$(job_state "$small")"
check "it is completed in summary.json" "$(grep -q '"completed": true' "$work/small/summary.json"; echo $?)" "no completed summary"
check "mpirun started 2 ranks" "$(grep -q 'launcher mpirun' "mpslosh-$small.out" && grep -q 'on 2 ranks' "mpslosh-$small.out"; echo $?)" "no 'on 2 ranks' line"
for task in 0 1 2; do
  check "sweep task $task ends COMPLETED" "$([[ "$(job_state "${array}_$task")" == *COMPLETED* ]]; echo $?)" "$(job_state "${array}_$task")"
done
check "the collecting job ends COMPLETED" "$([[ "$(job_state "$collect")" == *"COMPLETED"*"ExitCode=0:0" ]]; echo $?)" "$(job_state "$collect")"
rows="$(tail -n +2 "$work/sweep/response.csv" 2>/dev/null | wc -l)"
check "response.csv has 3 rows" "$([ "$rows" -eq 3 ]; echo $?)" "$rows rows"
check "response.png written" "$([ -s "$work/sweep/response.png" ]; echo $?)" "missing"
check "peaks.csv written" "$(head -n 1 "$work/sweep/peaks.csv" 2>/dev/null | grep -q '^task,omega_rad_s'; echo $?)" "missing"
ratios="$(cut -d, -f5 "$work/sweep/response.csv" 2>/dev/null | tail -n +2 | tr '\n' ' ')"
check "the sweep ran 0.6, 1.0, 1.4 omega_1" "$([ "$ratios" = "0.6 1 1.4 " ]; echo $?)" "ratios: $ratios"

# 3. the chain: every job gets a fifth of the small run's wall time (at least 3 s), so that it
#    needs at least three jobs also when the machine's load changes between the two runs
wall="$(sed -n 's/.*"wall_time_s": *\([0-9.]*\).*/\1/p' "$work/small/summary.json")"
budget=$(/usr/bin/python3 -c "import math; print(max(3, math.ceil(${wall:-15} / 5)))")
chain_first="$(MPSLOSH_LAUNCHER=srun MPSLOSH_RESUBMIT=1 MPSLOSH_STOP_MARGIN=$((60 - budget)) MPSLOSH_CHAIN_MAX=15 sbatch --parsable --ntasks=2 \
  --time=1 "$src/slurm/mpslosh.sbatch" "$case_file" "${run_opts[@]}" -output_dir "$work/chain")"
echo "submitted the chain: job $chain_first, time limit 1 min, stop margin $((60 - budget)) s (each job stops after ${budget} s; the small run took ${wall} s)"
wait_for_jobs 300
jobs_run="$(wc -l <"$work/chain/jobs.log" 2>/dev/null || echo 0)"
echo "chain jobs.log:"
sed 's/^/    /' "$work/chain/jobs.log" 2>/dev/null
without_srun=""
for id in $(sed -n 's/^job \([0-9]*\) chain.*/\1/p' "$work/chain/jobs.log" 2>/dev/null); do
  grep -q 'srun --mpi=pmix' "mpslosh-$id.out" || without_srun+=" $id"
done
check "the chain's jobs ran through srun --mpi=pmix" "$([ -z "$without_srun" ]; echo $?)" "jobs without srun:$without_srun"
check "the chain ran at least 3 jobs (2 resumes)" "$([ "$jobs_run" -ge 3 ]; echo $?)" "$jobs_run jobs"
check "the chain's last job completed the case" "$(grep -q '"completed": true' "$work/chain/summary.json"; echo $?)" "not completed"
stops="$(cat mpslosh-*.out | grep -c 'checkpoint (SIGUSR1)')"
check "every job but the last stopped by SIGUSR1 with a checkpoint" "$([ "$stops" -eq $((jobs_run - 1)) ]; echo $?)" "$stops SIGUSR1 checkpoints for $jobs_run jobs"
ref_rows="$(($(wc -l <"$work/small/probes.csv") - 1))"
check "the resumed probe history equals the uninterrupted run's ($ref_rows rows)" \
  "$(cmp -s "$work/small/probes.csv" "$work/chain/probes.csv"; echo $?)" \
  "$(diff "$work/small/probes.csv" "$work/chain/probes.csv" | head -n 4 | tr '\n' ' ')"
ref_steps="$(sed -n 's/.*"steps": *\([0-9]*\).*/\1/p' "$work/small/summary.json")"
chain_steps="$(sed -n 's/.*"steps": *\([0-9]*\).*/\1/p' "$work/chain/summary.json")"
check "the same step count ($ref_steps)" "$([ "${ref_steps:-x}" = "${chain_steps:-y}" ]; echo $?)" "$ref_steps vs $chain_steps"

echo "==== what each job printed (progress lines left out) ===="
for f in $(ls -1 mpslosh-*.out | sort -V); do show_log "$f"; done
echo "slurm test: $failures failed, in $(($(date +%s) - started)) s"
[ "$failures" -eq 0 ]

# mpslosh job scripts: the site section and the launch, sourced by every job script in slurm/.
# Every setting is an environment variable, so a site sets them once (in ~/.bashrc, a module or
# the sbatch command line: `MPSLOSH_LAUNCHER=srun sbatch ...`; sbatch passes the environment on).
#
# ============================== SITE SECTION ==============================
# MPSLOSH_MODULES      modules to load in the job, e.g. "gcc/12 openmpi/4.1 petsc/3.18" (default: none);
#                      the same ones mpslosh was built with.
# MPSLOSH_LAUNCHER     how the MPI ranks start, one per SLURM task:
#                        mpirun (default): the mpirun of the MPI mpslosh was built with, inside the
#                                allocation; it reads the allocation from SLURM and needs no PMI
#                                support in SLURM (works with MpiDefault=none);
#                        srun:   srun --mpi=$MPSLOSH_SRUN_MPI (where the site's SLURM has the plugin);
#                                plain srun without --mpi fails in MPI_Init when SLURM's MpiDefault
#                                is none and Open MPI has no SLURM PMI support;
#                        any other command line, e.g. "mpiexec -n 64", used as given.
# MPSLOSH_SRUN_MPI     srun's --mpi plugin (default pmix; `srun --mpi=list` shows the site's)
# MPSLOSH_HOME         the mpslosh checkout (default: the folder sbatch was called from)
# MPSLOSH_EXE          the executable (default $MPSLOSH_HOME/build/mpslosh)
# MPSLOSH_PYTHON       the Python with numpy and matplotlib for collecting (default /usr/bin/python3)
# MPSLOSH_STOP_MARGIN  seconds before the job's time limit at which mpslosh is told (SIGUSR1) to
#                      write a checkpoint and stop (default 300); more than one step plus one
#                      checkpoint write of the case (scripts/estimate.py gives the step time).
# ==========================================================================

MPSLOSH_HOME="${MPSLOSH_HOME:-${SLURM_SUBMIT_DIR:-$PWD}}"
MPSLOSH_EXE="${MPSLOSH_EXE:-$MPSLOSH_HOME/build/mpslosh}"
MPSLOSH_LAUNCHER="${MPSLOSH_LAUNCHER:-mpirun}"
MPSLOSH_SRUN_MPI="${MPSLOSH_SRUN_MPI:-pmix}"
MPSLOSH_PYTHON="${MPSLOSH_PYTHON:-/usr/bin/python3}"
MPSLOSH_STOP_MARGIN="${MPSLOSH_STOP_MARGIN:-300}"

if [ -n "${MPSLOSH_MODULES:-}" ]; then
  set +u # module scripts read unset variables
  # shellcheck disable=SC2086
  module load $MPSLOSH_MODULES
  set -u
fi

# "D-HH:MM:SS", "HH:MM:SS", "MM:SS" (squeue's %L and %l) to seconds; empty for UNLIMITED and the like
mpslosh_seconds() {
  local t="$1" d=0 h=0 m=0 s=0
  [[ "$t" =~ ^[0-9:-]+$ ]] || return 0
  if [[ "$t" == *-* ]]; then d="${t%%-*}"; t="${t#*-}"; fi
  local -a p
  IFS=: read -r -a p <<<"$t"
  case ${#p[@]} in
    3) h="${p[0]}"; m="${p[1]}"; s="${p[2]}" ;;
    2) m="${p[0]}"; s="${p[1]}" ;;
    1) m="${p[0]}" ;;
  esac
  echo $(((((10#$d * 24) + 10#$h) * 60 + 10#$m) * 60 + 10#$s))
}

# seconds left before this job's time limit (empty when unknown or unlimited)
mpslosh_time_left() {
  [ -n "${SLURM_JOB_ID:-}" ] || return 0
  mpslosh_seconds "$(squeue -h -j "$SLURM_JOB_ID" -o %L 2>/dev/null | head -n 1)"
}

# mpslosh_launch ARGS...: runs $MPSLOSH_EXE ARGS on the job's tasks through the launcher. It sends
# SIGUSR1 MPSLOSH_STOP_MARGIN s before the time limit (mpslosh then writes a checkpoint and stops
# with "completed": false) and passes SIGUSR1 and SIGTERM that reach the batch shell on to the
# ranks as SIGUSR1 (`scancel --batch --signal=USR1 JOB`, or a site's `--signal=B:USR1@N`).
# Returns the launcher's exit status.
mpslosh_launch() {
  local -a launcher
  case "$MPSLOSH_LAUNCHER" in
    mpirun) launcher=(mpirun -np "${SLURM_NTASKS:-1}") ;;
    srun) launcher=(srun --mpi="$MPSLOSH_SRUN_MPI" --ntasks="${SLURM_NTASKS:-1}") ;;
    *) read -r -a launcher <<<"$MPSLOSH_LAUNCHER" ;;
  esac
  local left budget
  left="$(mpslosh_time_left)"
  local -a deadline=()
  if [ -n "$left" ]; then
    budget=$((left - MPSLOSH_STOP_MARGIN))
    if [ "$budget" -lt 1 ]; then
      budget=$((left / 2 > 1 ? left / 2 : 1))
      echo "mpslosh job: warning: the time left (${left} s) is not more than MPSLOSH_STOP_MARGIN (${MPSLOSH_STOP_MARGIN} s); stopping after ${budget} s"
    fi
    deadline=(timeout --preserve-status --signal=USR1 "${budget}s")
    echo "mpslosh job: ${left} s left in the time limit; mpslosh gets SIGUSR1 after ${budget} s (margin ${MPSLOSH_STOP_MARGIN} s)"
  else
    echo "mpslosh job: time limit unknown or unlimited (squeue -j ${SLURM_JOB_ID:-?} -o %L): no SIGUSR1 before it; mpslosh still checkpoints on SLURM's SIGTERM at the limit if KillWait leaves it time"
  fi
  echo "mpslosh job: + ${launcher[*]} $MPSLOSH_EXE $*"
  "${deadline[@]}" "${launcher[@]}" "$MPSLOSH_EXE" "$@" &
  local pid=$!
  # shellcheck disable=SC2064
  trap "echo 'mpslosh job: SIGUSR1 reached the batch shell; passed on'; kill -USR1 $pid 2>/dev/null" USR1
  # shellcheck disable=SC2064
  # SIGTERM goes on as SIGUSR1, which mpslosh takes the same way: Open MPI's mpirun forwards
  # SIGUSR1 at once, but holds a SIGTERM for odls_base_sigkill_timeout (1 s) before it passes it
  # on and kills the ranks another timeout later, so a step longer than that would lose its
  # checkpoint and mpirun would exit 1 (measured: docs/output.md, "Checkpoint and restart")
  trap "echo 'mpslosh job: SIGTERM reached the batch shell; passed on as SIGUSR1'; kill -USR1 $pid 2>/dev/null" TERM
  local status=0
  while :; do
    status=0
    wait "$pid" || status=$?
    kill -0 "$pid" 2>/dev/null || break # wait returned for a trapped signal: the launcher still runs
  done
  trap - USR1 TERM
  return "$status"
}

# mpslosh_summary_value DIR KEY: a number or boolean of DIR/summary.json as JSON writes it (empty
# if none, or if the file is not strict JSON): scripts/summary_value.py, mpslosh-post summary
mpslosh_summary_value() {
  [ -f "$1/summary.json" ] || return 0
  "$MPSLOSH_PYTHON" "$MPSLOSH_HOME/scripts/summary_value.py" "$1" "$2" 2>/dev/null || true
}

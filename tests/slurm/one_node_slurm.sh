#!/usr/bin/env bash
# A one-node SLURM started by hand (no systemd): munged, slurmctld and slurmd with a minimal
# configuration and all state, logs and sockets under one folder. Source this file, then
#   slurm_start DIR   starts the three daemons (returns 1, with the reason in SLURM_FAILURE, when
#                     they cannot start) and exports SLURM_CONF for sbatch, squeue, scontrol;
#   slurm_stop        stops exactly the daemons slurm_start started, by their PIDs.
# The recipe is the one in shared/platform-notes.md: munged as user munge on a private socket,
# the node line from `slurmd -C`, proctrack/linuxproc, task/none, select/cons_tres with CR_Core,
# no accounting, MpiDefault=none (as on many sites); daemons talk over 127.0.0.1 on free ports,
# so neither name resolution nor another SLURM on the machine is in the way.

SLURM_DAEMON_PIDS=()
SLURM_FAILURE=""

_slurm_free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

_slurm_fail() {
  SLURM_FAILURE="$1"
  slurm_stop
  return 1
}

slurm_start() {
  local dir="$1"
  local tool
  for tool in munged slurmctld slurmd sbatch squeue scontrol sinfo setpriv; do
    command -v "$tool" >/dev/null || { SLURM_FAILURE="$tool not found (scripts/install-deps.sh installs slurm-wlm and munge)"; return 1; }
  done
  [ "$(id -u)" -eq 0 ] || { SLURM_FAILURE="starting slurmd by hand needs root"; return 1; }
  id munge >/dev/null 2>&1 || { SLURM_FAILURE="no user munge"; return 1; }
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
  chmod 755 "$dir"
  # munge: a key of its own in the test folder, readable by munge only
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chown -R munge:munge "$dir/munge"
  chmod 755 "$dir/munge"
  chmod 400 "$dir/munge/munge.key"
  local socket="$dir/munge/munge.socket"
  setpriv --reuid=munge --regid=munge --init-groups munged --foreground --socket="$socket" \
    --key-file="$dir/munge/munge.key" --log-file="$dir/munge/munged.log" --pid-file="$dir/munge/munged.pid" \
    --seed-file="$dir/munge/munged.seed" >"$dir/log/munged.out" 2>&1 &
  SLURM_DAEMON_PIDS+=($!)
  local i
  for ((i = 0; i < 50; i++)); do
    [ -S "$socket" ] && break
    kill -0 "${SLURM_DAEMON_PIDS[0]}" 2>/dev/null || _slurm_fail "munged did not start: $(tail -n 3 "$dir/log/munged.out" "$dir/munge/munged.log" 2>/dev/null | tr '\n' ' ')" || return 1
    sleep 0.1
  done
  [ -S "$socket" ] || { _slurm_fail "munged made no socket in 5 s"; return 1; }

  local host node ctld_port slurmd_port
  host="$(hostname -s)"
  node="$(slurmd -C 2>/dev/null | head -n 1)"
  [[ "$node" == NodeName=* ]] || { _slurm_fail "slurmd -C printed no node line"; return 1; }
  ctld_port="$(_slurm_free_port)"
  slurmd_port="$(_slurm_free_port)"
  export SLURM_CONF="$dir/slurm.conf"
  cat >"$SLURM_CONF" <<CONF
ClusterName=mpslosh-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
ReturnToService=2
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1
KillWait=10
MinJobAge=300
InactiveLimit=0
SlurmdTimeout=60
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  slurmctld -D -i -f "$SLURM_CONF" >"$dir/log/slurmctld.out" 2>&1 &
  SLURM_DAEMON_PIDS+=($!)
  slurmd -D -f "$SLURM_CONF" >"$dir/log/slurmd.out" 2>&1 &
  SLURM_DAEMON_PIDS+=($!)
  local state=""
  for ((i = 0; i < 100; i++)); do
    state="$(sinfo -h -o %T 2>/dev/null | head -n 1)"
    [ "$state" = idle ] && return 0
    local pid
    for pid in "${SLURM_DAEMON_PIDS[@]}"; do
      kill -0 "$pid" 2>/dev/null || { _slurm_fail "a daemon (PID $pid) ended at start-up: $(tail -n 2 "$dir"/log/*.log "$dir"/log/*.out 2>/dev/null | tr '\n' ' ')"; return 1; }
    done
    sleep 0.2
  done
  _slurm_fail "the node is '$state', not idle, after 20 s: $(tail -n 2 "$dir"/log/slurmd.log "$dir"/log/slurmctld.log 2>/dev/null | tr '\n' ' ')"
}

# the PIDs of slurmstepd processes (started by this slurmd for the jobs' steps) that hold files of DIR
_slurm_step_daemons() {
  local pid
  for pid in $(pgrep -x slurmstepd 2>/dev/null); do
    ls -l "/proc/$pid/fd" 2>/dev/null | grep -q -- "-> $1/" && echo "$pid"
  done
}

slurm_stop() {
  [ ${#SLURM_DAEMON_PIDS[@]} -gt 0 ] || return 0
  local dir="${SLURM_CONF%/slurm.conf}" pid i waited
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    # this instance's jobs (SLURM_CONF) first, and let slurmd end their step daemons
    scancel --quiet --user=root 2>/dev/null || true
    for ((waited = 0; waited < 60; waited++)); do
      [ -z "$(squeue -h 2>/dev/null)" ] && [ -z "$(_slurm_step_daemons "$dir")" ] && break
      sleep 0.5
    done
    scontrol shutdown >/dev/null 2>&1 || true
  fi
  # slurmctld and slurmd end on `scontrol shutdown` (SIGTERM after 1 s if not); munged gets SIGTERM
  for ((i = ${#SLURM_DAEMON_PIDS[@]} - 1; i >= 0; i--)); do
    pid="${SLURM_DAEMON_PIDS[i]}"
    [ "$i" -eq 0 ] && kill -TERM "$pid" 2>/dev/null
    for ((waited = 0; waited < 50; waited++)); do
      kill -0 "$pid" 2>/dev/null || break
      [ "$waited" -eq 10 ] && kill -TERM "$pid" 2>/dev/null
      sleep 0.1
    done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null || true
  done
  # a step daemon left behind (a job cut off by the shutdown): ended by its PID
  for pid in $(_slurm_step_daemons "$dir"); do
    echo "slurm_stop: ending step daemon $pid left by a job"
    kill -TERM "$pid" 2>/dev/null
    sleep 1
    kill -KILL "$pid" 2>/dev/null
  done
  SLURM_DAEMON_PIDS=()
}

#!/usr/bin/env bash
# Run a case: scripts/run.sh [CASE.yaml] [PETSc/case options, e.g. -time_end 2 -ppe_ksp_rtol 1e-6]
# Installs missing dependencies, builds if needed, runs on MPSLOSH_NP ranks (default 2).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" >/dev/null
# the demo (no case given) reruns into its own folder; a given case is refused in a folder that
# holds a finished run unless -force is among the options
if [ $# -gt 0 ]; then case_file="$1"; shift; else case_file="$root/cases/sway_kanglee_coarse.yaml"; set -- -force; fi
ranks="${MPSLOSH_NP:-2}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
oversubscribe=()
[ "$ranks" -gt "$(nproc)" ] && oversubscribe=(--oversubscribe)
echo "run.sh: mpirun -np $ranks build/mpslosh $case_file $*"
exec mpirun "${oversubscribe[@]}" -np "$ranks" "$root/build/mpslosh" "$case_file" "$@"

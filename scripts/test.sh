#!/usr/bin/env bash
# The test command: installs dependencies, builds (Release, with tests) and runs ctest:
# unit tests, MPI tests under mpirun -np 2, and regression runs of the executable.
# Extra arguments go to ctest (e.g. scripts/test.sh -L unit).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd build
ctest --output-on-failure --timeout 1200 "$@"

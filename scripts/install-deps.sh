#!/usr/bin/env bash
# Install mpslosh's Debian 12 dependencies. Idempotent: runs `apt-get update` once,
# and only when a package is missing, then installs only what is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  petsc-dev libopenmpi-dev openmpi-bin libhdf5-openmpi-dev libmetis-dev
  catch2
  libyaml-dev nlohmann-json3-dev python3 python3-numpy python3-h5py python3-matplotlib python3-yaml python3-pytest
  slurm-wlm munge
  paraview python3-paraview xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"

#!/usr/bin/env bash
# Installs the Debian 12 packages femxdem needs. Idempotent: packages that are
# already installed are skipped, and nothing is done when all are present.
# Usage: scripts/install_dependencies.sh [--with-references]
#   --with-references  also install yade and lammps (reference codes used by
#                      benchmarks/, not needed to build or test).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev
  libdeal.ii-dev
  libhdf5-openmpi-dev
  libopenmpi-dev openmpi-bin
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-numpy python3-matplotlib python3-h5py
  clang-format
  strace        # tests: app.bvp.outputs_renamed (skipped without it)
)
if [[ "${1:-}" == "--with-references" ]]; then
  packages+=(lammps yade)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install_dependencies: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_dependencies: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

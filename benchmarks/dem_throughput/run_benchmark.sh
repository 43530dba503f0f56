#!/usr/bin/env bash
# Runs the DEM throughput benchmark and, if LAMMPS is installed (Debian
# package 'lammps', see scripts/install_dependencies.sh --with-references),
# the LAMMPS pair granular reference on the same packings.
# Usage: benchmarks/dem_throughput/run_benchmark.sh [build dir] [sizes] [particle-steps]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lammps_reference.sh"
build=${1:-$here/../../build}
sizes=${2:-1000,4000,32000}
psteps=${3:-2e7}
cache=${FEMXDEM_BENCH_CACHE:-$build/benchmark_cache}
mkdir -p "$cache"
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
"$build/benchmarks/femxdem-dem-throughput" --sizes "$sizes" --particle-steps "$psteps" \
  --cache "$cache" --write-lammps
if command -v lmp >/dev/null; then
  IFS=, read -ra list <<< "$sizes"
  for n in "${list[@]}"; do
    steps=$(lammps_steps "$psteps" "$n")
    loop=""
    for repeat in 1 2 3; do  # best of 3, as for femxdem
      out=$(lammps_run "$cache" "$n" "$steps")
      t=$(echo "$out" | lammps_loop_time)
      loop=$(/usr/bin/python3 -c "print(min(float('$t'), float('${loop:-inf}')))")
    done
    contacts=$(echo "$out" | awk '/^ +[0-9]+ +[0-9]+ *$/{c=$2} END{print int(c/2)}')
    /usr/bin/python3 -c "n=$n; s=$steps; t=$loop; c=$contacts; print(f'case=lammps_granular particles={n} contacts={c} particle_steps_per_s={n*s/t:.4g} ns_per_contact_step={1e9*t/(s*c):.4g} steps={s}')"
  done
else
  echo "# lmp not found: LAMMPS reference skipped"
fi

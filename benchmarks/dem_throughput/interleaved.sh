#!/usr/bin/env bash
# A fair femxdem / LAMMPS comparison on a noisy shared machine: rounds that
# alternate one femxdem run of a case and one LAMMPS pair granular run of the
# same packing, shear and time step, so that both see the same phases of the
# host; prints every run and the median ratio per size.
# Needs the packings of run_benchmark.sh (build/benchmark_cache) and lmp.
# Usage: benchmarks/dem_throughput/interleaved.sh [build dir] [sizes] [rounds] [case]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lammps_reference.sh"
build=${1:-$here/../../build}
sizes=${2:-1000,4000}
rounds=${3:-5}
case=${4:-full}
psteps=2e7
cache=${FEMXDEM_BENCH_CACHE:-$build/benchmark_cache}
command -v lmp > /dev/null || { echo "$0: lmp (Debian lammps) not found" >&2; exit 1; }
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); $(date -u +%FT%TZ)"
IFS=, read -ra list <<< "$sizes"
results=$(mktemp)
trap 'rm -f "$results"' EXIT
for r in $(seq 1 "$rounds"); do
  for n in "${list[@]}"; do
    [ -f "$cache/dense_$n.data" ] ||
      "$build/benchmarks/femxdem-dem-throughput" --sizes "$n" --case "$case" --repeat 1 \
        --cache "$cache" --write-lammps > /dev/null
    f=$("$build/benchmarks/femxdem-dem-throughput" --sizes "$n" --case "$case" --repeat 1 \
         --particle-steps "$psteps" --cache "$cache" | grep "^case=" |
         sed -n 's/.*particle_steps_per_s=\([^ ]*\).*/\1/p')
    steps=$(lammps_steps "$psteps" "$n")
    t=$(lammps_run "$cache" "$n" "$steps" | lammps_loop_time)
    l=$(/usr/bin/python3 -c "print(f'{$n*$steps/$t:.4g}')")
    echo "round=$r particles=$n femxdem_$case=$f lammps_granular=$l ratio=$(/usr/bin/python3 -c "print(f'{$f/$l:.3f}')")" |
      tee -a "$results"
  done
done
for n in "${list[@]}"; do
  grep "particles=$n " "$results" | /usr/bin/python3 -c "
import sys, statistics as s
rows = [dict(kv.split('=') for kv in line.split()) for line in sys.stdin]
f = [float(r['femxdem_$case']) for r in rows]
l = [float(r['lammps_granular']) for r in rows]
q = [float(r['ratio']) for r in rows]
print(f'summary particles=$n rounds={len(rows)} femxdem_$case median={s.median(f):.4g} max={max(f):.4g} '
      f'lammps median={s.median(l):.4g} max={max(l):.4g} ratio median={s.median(q):.3f} min={min(q):.3f} max={max(q):.3f}')"
done

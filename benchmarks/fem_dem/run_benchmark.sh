#!/usr/bin/env bash
# FEM x DEM cost figures on the small triaxial specimen (80 RVEs of the
# 150-sphere sample, load history to t = 0.2): wall time split into DEM
# (material evaluations) and FEM (assembly + solve), DEM particle-steps/s
# over all Gauss points, memory per Gauss point, and parallel efficiency on
# 2 ranks (1 thread each) and on 2 threads (1 rank, no core binding).
#   benchmarks/fem_dem/run_benchmark.sh <build dir>
# Needs apps/bvp/samples/sample_150.h5 (femxdem-rve sample_150.prm there).
set -euo pipefail
build=$(realpath "${1:?usage: run_benchmark.sh <build dir>}")
root=$(cd "$(dirname "$0")/../.." && pwd)
bvp=$build/apps/femxdem-bvp
sample=$root/apps/bvp/samples/sample_150.h5
[[ -f $sample ]] || { echo "missing $sample: run femxdem-rve sample_150.prm in apps/bvp/samples"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e "s|../../samples/sample_150.h5|$sample|" -e 's/  set End time = 1/  set End time = 0.2/' \
    -e "s|output/triaxial_small|$work/out|" -e '/History points/d' -e '/Gauss point data/d' \
    -e '/Checkpoint every/d' "$root/apps/bvp/cases/triaxial_specimen/small.prm" > "$work/case.prm"
# The baseline: the default elastic box, fixed on one face (a run without a
# Dirichlet boundary is refused).
printf 'subsection Boundary conditions\n set Dirichlet boundaries = 4: xyz\nend\nsubsection Output\n set Directory = %s/elastic\nend\n' "$work" > "$work/elastic.prm"
base=$(/usr/bin/time -f "%M" "$bvp" --threads 1 "$work/elastic.prm" 2>&1 >/dev/null | tail -1)
echo -e "config\twall[s]\tmaterial[s]\tassembly[s]\tsolve[s]\tparticle_steps_per_s\tmax_rss[KB]"
for cfg in "1 1 mpirun" "2 1 mpirun" "1 2 plain"; do
  set -- $cfg
  rm -rf "$work/out"
  if [[ $3 == plain ]]; then cmd=("$bvp" --threads $2 "$work/case.prm")
  else cmd=(mpirun --oversubscribe --bind-to none -np $1 "$bvp" --threads $2 "$work/case.prm"); fi
  log=$(/usr/bin/time -f "RSS %M" "${cmd[@]}" 2>&1)
  done_line=$(echo "$log" | grep "^done:")
  wall=$(echo "$done_line" | sed -n 's/.* Newton iterations in \([0-9.e+-]*\) s.*/\1/p')
  mat=$(echo "$done_line" | sed -n 's/.*(material \([0-9.e+-]*\) s.*/\1/p')
  asm=$(echo "$done_line" | sed -n 's/.*, assembly \([0-9.e+-]*\) s, linear.*/\1/p')
  sol=$(echo "$done_line" | sed -n 's/.*linear solves \([0-9.e+-]*\) s).*/\1/p')
  rate=$(echo "$log" | sed -n 's/^DEM: .* particle-steps, \([0-9.e+-]*\) particle-steps.*/\1/p')
  rss=$(echo "$log" | sed -n 's/^RSS \([0-9]*\)/\1/p' | tail -1)
  echo -e "${1}rank x ${2}thread\t$wall\t$mat\t$asm\t$sol\t$rate\t$rss"
done
echo "baseline RSS of femxdem-bvp without RVEs: $base KB; memory per Gauss point = (RSS - baseline) / 80"

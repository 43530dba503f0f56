#!/usr/bin/env bash
# check_ranks.sh <femxdem-bvp> <case.prm> <sample.h5> <compare_tsv.py> <python>:
# the FEM x DEM problem on 1 rank x 1 thread, 2 ranks x 1 thread and
# 1 rank x 2 threads, and runs stopped after step 3 on 1 (2) ranks and
# resumed on 2 (1), give the same load-displacement, step and summary
# tables, the same Gauss-point fields (every dataset of every step, points
# matched by position) and the same VTU files (every array but 'subdomain'
# of every step, cells matched by position) to round-off; a 2-rank run
# stopped and resumed on 2 ranks is bit-identical to the uninterrupted
# 2-rank run. The VTU files store Float32: observed identical, compared
# within 2.5e-7 of an array's scale (two Float32 units, as differences of
# ~1e-10 in double can round one unit apart).
set -euo pipefail
bvp=$1 prm=$2 sample=$3 compare=$4 python=$5
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d ranks.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
make_prm() {
  sed -e "s|@DIR@|$1|" -e "s|@SAMPLE@|$sample|" \
      -e 's|  set Checkpoint every = 2|  set Checkpoint every = 2\n  set Gauss point data = true\n  set Summary variables = B_sigma_error, B_sigma|' "$prm" > "$1.prm"
}
run() {
  make_prm "$1"
  mpirun --oversubscribe -np "$2" "$bvp" --threads "$3" "$1.prm" > "$1.log"
  grep "^done:" "$1.log"
}
# Stopped after step 3 on $2 ranks, resumed on $3 ranks.
resume_on() {
  make_prm "$1"
  mpirun --oversubscribe -np "$2" "$bvp" --threads 1 --max-steps 3 "$1.prm" > "$1.first.log"
  mpirun --oversubscribe -np "$3" "$bvp" --threads 1 --resume "$1.prm" > "$1.log"
  grep -q "resumed from .* at step 3" "$1.log" || { cat "$1.log"; exit 1; }
  grep "^done:" "$1.log"
}
run np1 1 1
run np2 2 1
run th2 1 2
# Resume on another rank count (the checkpoint holds every point by cell
# key, whichever rank wrote it): 1 -> 2 and 2 -> 1 ranks.
resume_on r1to2 1 2
resume_on r2to1 2 1
# And on the same 2 ranks: bit-identical to the uninterrupted 2-rank run.
resume_on r2to2 2 2
here=$(cd "$(dirname "$0")" && pwd)
for other in np2 th2 r1to2 r2to1; do
  # steps.tsv without the linear-solver iterations and the timings (they
  # depend on the partition and the machine): step, time, dt, Newton and
  # line-search counts, residual.
  for d in np1 "$other"; do cut -f1-5,7 "$d/steps.tsv" > "$d/steps_physics.tsv"; done
  for t in load_displacement.tsv steps_physics.tsv summary.tsv; do
    "$python" "$compare" "np1/$t" "$other/$t" --rtol "${RTOL:-1e-8}" --atol "${ATOL:-1e-12}"
  done
  "$python" "$here/../apps/compare_gauss_points.py" np1 "$other" --rtol "${GP_RTOL:-1e-8}"
  "$python" "$here/../apps/compare_vtu.py" np1 "$other" --rtol "${VTU_RTOL:-2.5e-7}" --ignore subdomain
done
for t in load_displacement.tsv summary.tsv; do cmp "np2/$t" "r2to2/$t"; done
cut -f1-5,7 r2to2/steps.tsv > r2to2/steps_physics.tsv
cmp np2/steps_physics.tsv r2to2/steps_physics.tsv
"$python" "$here/../apps/compare_gauss_points.py" np2 r2to2 --rtol 0
"$python" "$here/../apps/compare_vtu.py" np2 r2to2 --rtol 0
echo "2-rank stop/resume: bit-identical"
echo RANKS_AND_THREADS_AGREE

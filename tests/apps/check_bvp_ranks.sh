#!/usr/bin/env bash
# check_bvp_ranks.sh <femxdem-bvp> <case.prm> <compare_tsv.py> <python>:
# the same problem on 1 rank x 1 thread, 2 ranks x 1 thread and 1 rank x 2
# threads gives the same outputs to the linear solver's round-off (the
# AMG-preconditioned CG differs in the last bits between partitions and
# thread counts): the load-displacement and summary tables, the physics
# columns of steps.tsv, every dataset of every Gauss-point file (points
# matched by position, compare_gauss_points.py) and every array of every
# VTU file (cells matched by position, compare_vtu.py); a run stopped after
# step 3 and resumed is bit-identical to the uninterrupted one on 1 and on
# 2 ranks.
set -euo pipefail
bvp=$1 prm=$2 compare=$3 python=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d bvp_ranks.XXXX)
trap 'rm -rf "$work"' EXIT
cp "$prm" "$work/case.prm"
cd "$work"
run() { # name ranks threads
  sed "s|@DIR@|$1|" case.prm > "$1.prm"
  mpirun --oversubscribe -np "$2" "$bvp" --threads "$3" "$1.prm" > "$1.log"
  grep -q "^done:" "$1.log"
}
run np1 1 1
run np2 2 1
run th2 1 2
here=$(cd "$(dirname "$0")" && pwd)
# The physics columns of steps.tsv, picked by name (the linear-solver
# iterations, the residual after convergence and the timings depend on the
# partition, the thread count and the machine).
source "$here/steps_columns.sh"
physics() { steps_columns "$1" step time dt newton_iterations line_search_steps; } # steps.tsv
# Tolerances, each about 100x the largest difference observed (2 ranks,
# 2 threads; deterministic from run to run): load table 3.9e-12 / 4.6e-12
# of a column's scale; Gauss-point datasets 3.9e-15 / 3.1e-15 of a
# dataset's scale; summary.tsv 0. The VTU files store Float32 and were
# observed identical; differences of ~1e-14 can still round to a Float32
# one unit apart (2^-23 = 1.2e-7 of the value at most), so they are
# compared within 2.5e-7 of an array's scale, 'subdomain' (the rank, by
# design) left out.
for other in np2 th2; do
  echo "np1 against $other:"
  "$python" "$compare" np1/load_displacement.tsv "$other/load_displacement.tsv" --rtol 0 --atol 5e-10
  "$python" "$compare" np1/summary.tsv "$other/summary.tsv" --rtol 0 --atol 5e-13
  physics np1/steps.tsv > a; physics "$other/steps.tsv" > b
  [ "$(wc -l < a)" -gt 1 ] || { echo "np1/steps.tsv has no steps"; exit 1; }
  diff a b
  "$python" "$here/compare_gauss_points.py" np1 "$other" --rtol 5e-13
  "$python" "$here/compare_vtu.py" np1 "$other" --rtol 2.5e-7 --ignore subdomain
done
ls np2/solution_0005.0.vtu np2/solution_0005.1.vtu np2/solution_0005.pvtu np2/solution.pvd > /dev/null
# Stop and resume of the pure FEM problem (no DEM), on 1 and on 2 ranks:
# stopped after step 3 (--max-steps checkpoints there) and resumed, every
# table, Gauss-point file and VTU file is bit-identical to the uninterrupted run of
# the same rank count (steps.tsv without its timing columns).
resume() { # name ranks reference
  sed "s|@DIR@|$1|" case.prm > "$1.prm"
  mpirun --oversubscribe -np "$2" "$bvp" --threads 1 --max-steps 3 "$1.prm" > "$1.first.log"
  mpirun --oversubscribe -np "$2" "$bvp" --threads 1 --resume "$1.prm" > "$1.log"
  grep -q "resumed from .* at step 3" "$1.log" || { cat "$1.log"; exit 1; }
  for t in load_displacement.tsv summary.tsv; do cmp "$3/$t" "$1/$t"; done
  cut -f1-5,7 "$3/steps.tsv" > a; cut -f1-5,7 "$1/steps.tsv" > b; cmp a b
  "$python" "$here/compare_gauss_points.py" "$3" "$1" --rtol 0
  "$python" "$here/compare_vtu.py" "$3" "$1" --rtol 0
}
resume resumed1 1 np1
resume resumed2 2 np2
echo "stop/resume of the pure FEM problem: bit-identical on 1 and 2 ranks"
echo "RANKS_AND_THREADS_AGREE"

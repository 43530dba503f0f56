#!/usr/bin/env bash
# check_bvp_ranks.sh <femxdem-bvp> <case.prm> <compare_tsv.py> <python>:
# the same problem on 1 rank x 1 thread, 2 ranks x 1 thread and 1 rank x 2
# threads gives the same load-displacement series (to the linear solver's
# round-off: the AMG-preconditioned CG differs in the last bits between
# thread counts, ~1e-12 of the column scale) and the same number of steps;
# a run stopped after step 3 and resumed is bit-identical to the
# uninterrupted one on 1 and on 2 ranks.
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
"$python" "$compare" np1/load_displacement.tsv np2/load_displacement.tsv --rtol 1e-8 --atol 1e-10
"$python" "$compare" np1/load_displacement.tsv th2/load_displacement.tsv --rtol 1e-8 --atol 1e-10
cut -f1-4 np1/steps.tsv > a; cut -f1-4 np2/steps.tsv > b
diff a b
ls np2/solution_0005.0.vtu np2/solution_0005.1.vtu np2/solution_0005.pvtu np2/solution.pvd > /dev/null
# Per-step summary (RMS, max, location) and per-Gauss-point HDF5 agree too.
"$python" "$compare" np1/summary.tsv np2/summary.tsv --rtol 1e-7 --atol 1e-9
"$python" - <<'PY'
import h5py
a, b = h5py.File("np1/gauss_points_0005.h5", "r"), h5py.File("np2/gauss_points_0005.h5", "r")
assert a["x"].shape == (192,), a["x"].shape
assert "equivalent_plastic_strain" in a and "stress_zz" in a
# same set of points (order may differ between partitions)
key = lambda f: sorted(zip(f["x"][:].round(12), f["y"][:].round(12), f["z"][:].round(12),
                           f["equivalent_plastic_strain"][:]))
for (x1, y1, z1, e1), (x2, y2, z2, e2) in zip(key(a), key(b)):
    assert (x1, y1, z1) == (x2, y2, z2) and abs(e1 - e2) <= 1e-9 + 1e-7 * abs(e1), (e1, e2)
print("gauss point data agree")
PY
# Stop and resume of the pure FEM problem (no DEM), on 1 and on 2 ranks:
# stopped after step 3 (--max-steps checkpoints there) and resumed, every
# table and Gauss-point file is bit-identical to the uninterrupted run of
# the same rank count (steps.tsv without its timing columns).
here=$(cd "$(dirname "$0")" && pwd)
resume() { # name ranks reference
  sed "s|@DIR@|$1|" case.prm > "$1.prm"
  mpirun --oversubscribe -np "$2" "$bvp" --threads 1 --max-steps 3 "$1.prm" > "$1.first.log"
  mpirun --oversubscribe -np "$2" "$bvp" --threads 1 --resume "$1.prm" > "$1.log"
  grep -q "resumed from .* at step 3" "$1.log" || { cat "$1.log"; exit 1; }
  for t in load_displacement.tsv summary.tsv; do cmp "$3/$t" "$1/$t"; done
  cut -f1-5,7 "$3/steps.tsv" > a; cut -f1-5,7 "$1/steps.tsv" > b; cmp a b
  "$python" "$here/compare_gauss_points.py" "$3" "$1" --rtol 0
}
resume resumed1 1 np1
resume resumed2 2 np2
echo "stop/resume of the pure FEM problem: bit-identical on 1 and 2 ranks"
echo "RANKS_AND_THREADS_AGREE"

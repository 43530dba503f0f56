#!/usr/bin/env bash
# check_ranks.sh <femxdem-bvp> <case.prm> <sample.h5> <compare_tsv.py> <python>:
# the FEM x DEM problem on 1 rank x 1 thread, 2 ranks x 1 thread and
# 1 rank x 2 threads gives the same load-displacement series to round-off.
set -euo pipefail
bvp=$1 prm=$2 sample=$3 compare=$4 python=$5
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d ranks.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
run() {
  sed -e "s|@DIR@|$1|" -e "s|@SAMPLE@|$sample|" "$prm" > "$1.prm"
  mpirun --oversubscribe -np "$2" "$bvp" --threads "$3" "$1.prm" > "$1.log"
  grep "^done:" "$1.log"
}
run np1 1 1
run np2 2 1
run th2 1 2
"$python" "$compare" np1/load_displacement.tsv np2/load_displacement.tsv --rtol 1e-6 --atol 1e-8
"$python" "$compare" np1/load_displacement.tsv th2/load_displacement.tsv --rtol 1e-6 --atol 1e-8
echo RANKS_AND_THREADS_AGREE

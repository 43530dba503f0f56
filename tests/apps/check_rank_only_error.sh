#!/usr/bin/env bash
# An error thrown on rank 1 alone (its VTU piece cannot be written: a
# directory stands where the file goes) must be printed, naming the rank and
# the file, before the abort, and the run must end with exit code 1 (it used
# to abort with no message at all: rank 0 printed only errors of its own).
# Usage: check_rank_only_error.sh <femxdem-bvp> <valid.prm> <expect_failure.sh>
set -euo pipefail
bvp=$1 prm=$2 expect=$3
work=$(mktemp -d rank_error.XXXX)
sed -e 's|set Subdivisions = 1, 1, 1|set Subdivisions = 2, 1, 1|' \
    -e 's|set VTU       = false|set VTU       = true|' "$prm" > "$work/case.prm"
grep -q "Subdivisions = 2, 1, 1" "$work/case.prm"
grep -q "VTU       = true" "$work/case.prm"
mkdir -p "$work/out/solution_0000.1.vtu"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
bash "$expect" mpirun --oversubscribe -np 2 "$bvp" --output "$work/out" "$work/case.prm" > "$work/log" ||
  { cat "$work/log"; echo "not refused with exit code 1"; exit 1; }
cat "$work/log"
grep -q "femxdem-bvp: error on rank 1 of 2: .*solution_0000.1.vtu" "$work/log" ||
  { echo "rank 1's error was not printed"; exit 1; }
rm -rf "$work"
echo RANK_ERROR_PRINTED

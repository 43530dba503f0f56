#!/usr/bin/env bash
# Instruction counts of two builds of femxdem-dem-throughput on the same
# packing and steps (valgrind --tool=callgrind counts instructions, which
# the load of a shared machine does not move): for a change that must keep
# the DEM throughput (issue 16: within 2 %).
# Usage: benchmarks/dem_throughput/callgrind_compare.sh <build before> <build after>
#          [cases, default full,no_bonds,plain] [particle-steps, default 1e6]
# Prints one line per case: instructions before, after, and after/before.
# The whole program is counted (set-up, 200 warm-up steps, the timed steps):
# both builds do the same set-up, so the difference is the step loop's.
set -euo pipefail
before=${1:?usage: callgrind_compare.sh <build before> <build after> [cases] [particle-steps]}
after=${2:?usage: callgrind_compare.sh <build before> <build after> [cases] [particle-steps]}
cases=${3:-full,no_bonds,plain}
psteps=${4:-1e6}
command -v valgrind > /dev/null || { echo "$0: valgrind not found" >&2; exit 1; }
for b in "$before" "$after"; do
  [ -x "$b/benchmarks/femxdem-dem-throughput" ] ||
    { echo "$0: no $b/benchmarks/femxdem-dem-throughput" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# One packing for both (made by the second build, outside the count).
"$after/benchmarks/femxdem-dem-throughput" --sizes 1000 --case plain --repeat 1 \
  --particle-steps 1e4 --cache "$work/cache" > /dev/null
count() { # build, case
  valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" \
    "$1/benchmarks/femxdem-dem-throughput" --sizes 1000 --case "$2" --repeat 1 \
    --particle-steps "$psteps" --cache "$work/cache" > /dev/null 2> "$work/cg.log"
  sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$work/cg.log"
}
echo "# callgrind, 1000 spheres, $psteps particle-steps; before = $before, after = $after; $(date -u +%FT%TZ)"
IFS=, read -ra list <<< "$cases"
for c in "${list[@]}"; do
  a=$(count "$before" "$c"); b=$(count "$after" "$c")
  echo "$c before=$a after=$b ratio=$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.4f", b / a }')"
done

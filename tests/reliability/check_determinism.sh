#!/usr/bin/env bash
# check_determinism.sh <femxdem-bvp> <case.prm> <sample.h5> <compare_gauss_points.py> <python> [shipped]:
# identical inputs give bitwise identical outputs (issue 13, determinism):
# the FEM x DEM problem run on 2 threads into a fresh output directory, again
# into the same (used) directory, and into another fresh one. The load,
# summary and step tables (wall-time columns left out) and every Gauss-point
# dataset of every step must be identical (compare_gauss_points.py --rtol 0).
# <case.prm> is a test template (@DIR@, @SAMPLE@), or with "shipped" a
# shipped case (cube_element/ctt.prm, whose 277 / 275 iterations the issue
# reported) with its Sample files and Output/Directory replaced.
set -euo pipefail
bvp=$1 prm=$2 sample=$3 compare=$4 python=$5 kind=${6:-template}
work=$(mktemp -d determinism.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
if [ "$kind" = shipped ]; then
  sed -e "s|^\( *\)set Sample files = .*|\1set Sample files = $sample|" \
      -e "s|^  set Directory = .*|  set Directory = out|" "$prm" > case.prm
  grep -q "set Sample files = $sample" case.prm && grep -q "set Gauss point data = true" case.prm
else
  sed -e "s|@DIR@|out|" -e "s|@SAMPLE@|$sample|" \
      -e 's|  set Checkpoint every = 2|  set Checkpoint every = 2\n  set Gauss point data = true\n  set Summary variables = B_sigma_error, B_sigma|' \
      "$prm" > case.prm
fi
sed -e "s|^  set Directory = out|  set Directory = other|" case.prm > other.prm
grep -q "set Directory = other" other.prm
"$bvp" --threads 2 case.prm > first.log
mkdir first && cp out/*.tsv out/gauss_points_*.h5 first/
"$bvp" --threads 2 case.prm > second.log
"$bvp" --threads 2 other.prm > other.log
# steps.tsv without its timing columns (the same run twice: every other
# column must be equal).
source "$(cd "$(dirname "$0")" && pwd)/../apps/steps_columns.sh"
physics() { steps_columns "$1" step time dt newton_iterations line_search_steps linear_iterations residual; }
status=0
for d in out other; do
  for t in load_displacement.tsv summary.tsv; do
    cmp -s "first/$t" "$d/$t" || { echo "$d/$t differs from the first run's" >&2; status=1; }
  done
  cmp -s <(physics first/steps.tsv) <(physics "$d/steps.tsv") ||
    { echo "$d/steps.tsv differs from the first run's" >&2; status=1; }
  "$python" "$compare" first "$d" --rtol 0 || status=1
done
grep "^done:" first.log second.log other.log
[ $status -eq 0 ] && echo "IDENTICAL_INPUTS_IDENTICAL_OUTPUTS"
exit $status

#!/usr/bin/env bash
# check_rve_snapshots_fresh_run.sh <femxdem-bvp> <two_cells.prm> <sample.h5>:
# a fresh run into the directory of an earlier, longer run leaves none of
# the earlier run's RVE snapshots (rve_history/rve_<cell>_<q>_NNNN.vtu of
# steps it did not reach), and its history tables hold its own steps only
# (issue 13: the snapshots of steps 3-5 stayed beside the new run's).
set -euo pipefail
bvp=$1 prm=$2 sample=$3
work=$(mktemp -d snapshots.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
history='    set Tangent = sample moduli\n    set History points = 0.5, 0.5, 0.5\n    set History radius = 0.6\n    set Snapshot every = 1'
sed -e "s|@DIR@|out|" -e "s|@SAMPLE@|$sample|" -e "s|    set Tangent = sample moduli|$history|" "$prm" > long.prm
sed -e "s|set End time = 0.1|set End time = 0.04|" long.prm > short.prm
"$bvp" --threads 1 long.prm > long.log
ls out/rve_history/*_0005.vtu > /dev/null || { echo "the long run wrote no step-5 snapshot"; exit 1; }
n_points=$(ls out/rve_history/*.tsv | wc -l)
[ "$n_points" -ge 1 ] || { echo "no history point selected"; exit 1; }
"$bvp" --threads 1 short.prm > short.log
left=$(ls out/rve_history/ | grep -E '_000[3-9]\.vtu$' || true)
[ -z "$left" ] || { echo "SNAPSHOTS_OF_THE_EARLIER_RUN_LEFT: $left"; exit 1; }
[ "$(ls out/rve_history/*_0002.vtu | wc -l)" = "$n_points" ] || { echo "the short run's own snapshots are missing"; exit 1; }
for f in out/rve_history/*.tsv; do
  last=$(grep -v '^#' "$f" | tail -1 | cut -f1)
  [ "$last" = 2 ] || { echo "$f ends at commit $last, expected 2"; exit 1; }
done
echo FRESH_RUN_SNAPSHOTS_OK

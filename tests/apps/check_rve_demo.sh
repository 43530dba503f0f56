#!/usr/bin/env bash
# Regression run of femxdem-rve-demo: a 150-particle bonded sample, sheared
# to 0.4 % axial strain. Checks the series file (header, row count, columns in
# range) and compares the whole series with tests/apps/rve_demo.series
# (compare_series.py: every row and column within 1e-6 of the column's
# scale; the run is deterministic, so this allows round-off only).
set -euo pipefail
app=$1
reference=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$app" --particles 150 --seed 5 --strain 0.004 --rate 100 --quiet --output "$work/series.tsv" > "$work/log"
[[ -f "$work/series.tsv" ]] || { echo "no series written"; exit 1; }
[[ ! -f "$work/series.tsv.part" ]] || { echo "temporary file left behind"; exit 1; }
# The header row (docs/outputs.md): the sixth column is B_N.
[[ "$(awk -F'\t' '!/^#/ {print $6; exit}' "$work/series.tsv")" == "B_N (-)" ]] || { echo "header missing B_N"; exit 1; }
rows=$(( $(grep -vc '^#' "$work/series.tsv") - 1 ))
(( rows >= 20 )) || { echo "only $rows rows"; exit 1; }
/usr/bin/python3 "$(dirname "$0")/compare_series.py" "$work/series.tsv" "$reference"

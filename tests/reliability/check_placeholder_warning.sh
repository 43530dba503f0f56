#!/usr/bin/env bash
# check_placeholder_warning.sh <femxdem-bvp> <two_cells.prm> <sample.h5>: a
# 'dem rve' material left at the placeholder eq-27/28 defaults prints a
# warning (its B_sigma_error compares with them), and one with a fitted
# envelope and law does not (issue 13, "the first thing a user sees").
set -euo pipefail
bvp=$1 prm=$2 sample=$3
work=$(mktemp -d placeholder.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
sed -e "s|@DIR@|placeholder|" -e "s|@SAMPLE@|$sample|" -e "s|End time = 0.1|End time = 0.02|" "$prm" > placeholder.prm
sed -e "s|@DIR@|fitted|" -e "s|@SAMPLE@|$sample|" -e "s|End time = 0.1|End time = 0.02|" \
    -e "s|    set Tangent = sample moduli|    set Tangent = sample moduli\n    set Evolution law = hyperbolic\n    set Law parameter a = 0.0148347\n    set Law parameter b = 0.418307|" \
    "$prm" > fitted.prm
grep -q "Evolution law = hyperbolic" fitted.prm
"$bvp" --threads 1 placeholder.prm > placeholder.log
"$bvp" --threads 1 fitted.prm > fitted.log
grep -q "^warning: a 'dem rve' material uses the default Envelope" placeholder.log ||
  { echo "no placeholder warning"; cat placeholder.log; exit 1; }
if grep -q "^warning:" fitted.log; then echo "warning for a fitted law"; cat fitted.log; exit 1; fi
echo PLACEHOLDER_WARNING_OK

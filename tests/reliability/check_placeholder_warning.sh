#!/usr/bin/env bash
# check_placeholder_warning.sh <femxdem-bvp> <two_cells.prm> <sample.h5>: a
# 'dem rve' material prints a warning naming each eq-27 envelope and eq-28/29
# law parameter left at its placeholder default, compared as a number (its
# B_sigma and B_sigma_error use them; issue 13, "the first thing a user
# sees"), and none when every one is set.
set -euo pipefail
bvp=$1 prm=$2 sample=$3
work=$(mktemp -d placeholder.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
law='    set Evolution law = hyperbolic\n    set Law parameter a = 0.0148347\n    set Law parameter b = 0.418307'
envelope='    set Envelope M = 0.965548\n    set Envelope p_t = 35810.8\n    set Envelope p_c = 4.57574e+07\n    set Envelope n = 6.80816e+08'
# make <name> <lines added after 'Tangent'>
make() {
  sed -e "s|@DIR@|$1|" -e "s|@SAMPLE@|$sample|" -e "s|End time = 0.1|End time = 0.02|" \
      -e "s|    set Tangent = sample moduli|    set Tangent = sample moduli\n$2|" "$prm" > "$1.prm"
  "$bvp" --threads 1 "$1.prm" > "$1.log"
}
make placeholder ''
make fitted "$law\n$envelope"
# The law fitted, the envelope left (M written as 1.20: the same number).
make law_only "$law\n    set Envelope M = 1.20"
grep -q "Evolution law = hyperbolic" fitted.prm
fail() { echo "$1"; cat "$2"; exit 1; }
w="^warning: a 'dem rve' material leaves"
grep -q "$w Envelope M = 1.2, Envelope p_t = 1e5, Envelope p_c = 1e7, Envelope n = 2, Law parameter a = 30, Law parameter b = 1 at the default" placeholder.log ||
  fail "no warning naming all six placeholders" placeholder.log
grep -q "$w Envelope M = 1.2, Envelope p_t = 1e5, Envelope p_c = 1e7, Envelope n = 2 at the default" law_only.log ||
  fail "no warning naming the four envelope entries alone" law_only.log
if grep -q "^warning:" fitted.log; then fail "warning for a fitted law" fitted.log; fi
echo PLACEHOLDER_WARNING_OK

#!/usr/bin/env bash
# check_placeholder_warning.sh <femxdem-bvp> <two_cells.prm> <sample.h5>: a
# 'dem rve' material prints a warning naming the eq-27 envelope and each eq-28/29
# law parameter left at its placeholder default, compared as a number (its
# B_sigma and B_sigma_error use them; issue 13, "the first thing a user
# sees"), and none when every one is set.
set -euo pipefail
bvp=$1 prm=$2 sample=$3
work=$(mktemp -d placeholder.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
law='    set Evolution law = hyperbolic\n    set Law parameter a = 0.0148347\n    set Law parameter b = 0.418307'
envelope='    set Strength envelope = 0.965548, 35810.8, 4.57574e+07, 6.80816e+08'
# write <name> <lines added after 'Tangent'>; make: write and run
write() {
  sed -e "s|@DIR@|$1|" -e "s|@SAMPLE@|$sample|" -e "s|End time = 0.1|End time = 0.02|" \
      -e "s|    set Tangent = sample moduli|    set Tangent = sample moduli\n$2|" "$prm" > "$1.prm"
}
make() {
  write "$1" "$2"
  "$bvp" --threads 1 "$1.prm" > "$1.log"
}
make placeholder ''
make fitted "$law\n$envelope"
# The law fitted, the envelope left (written as 1.20, 100000, 1e7, 2.0:
# the same numbers).
make law_only "$law\n    set Strength envelope = 1.20, 100000, 1e7, 2.0"
grep -q "Evolution law = hyperbolic" fitted.prm
fail() { echo "$1"; cat "$2"; exit 1; }
w="^warning: a 'dem rve' material leaves"
grep -q "$w Strength envelope = 1.2, 1e5, 1e7, 2, Law parameter a = 30, Law parameter b = 1 at the default" placeholder.log ||
  fail "no warning naming all three placeholders" placeholder.log
grep -q "$w Strength envelope = 1.2, 1e5, 1e7, 2 at the default" law_only.log ||
  fail "no warning naming the envelope alone" law_only.log
if grep -q "^warning:" fitted.log; then fail "warning for a fitted law" fitted.log; fi
# The envelope's one schema (femxdem-rve's Degradation/Strength envelope):
# a wrong one is refused naming the entry, with a non-zero exit.
write bad_envelope "    set Strength envelope = 1, 2, 3"
if "$bvp" --threads 1 bad_envelope.prm > bad_envelope.log 2>&1; then
  fail "an envelope of three numbers ran" bad_envelope.log
fi
grep -q "dem rve: 'Strength envelope' = '1, 2, 3' must be four numbers M, p_t, p_c, n" bad_envelope.log ||
  fail "no error naming the bad envelope" bad_envelope.log
# The four entries of before are named with their replacement.
write old_envelope "    set Envelope M = 1.2"
if "$bvp" --threads 1 old_envelope.prm > old_envelope.log 2>&1; then
  fail "the old entry Envelope M ran" old_envelope.log
fi
grep -q "'Material 0/dem rve/Envelope M' is no longer an entry: the eq-27 envelope is one entry, 'Strength envelope = M, p_t, p_c, n'" old_envelope.log ||
  fail "no error naming the replacement of Envelope M" old_envelope.log
echo PLACEHOLDER_WARNING_OK

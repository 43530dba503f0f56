#!/usr/bin/env bash
# app.sample_library: make_library.sh prepares a library of two seeds from a
# copy of apps/bvp/samples/dense_II_150.prm, the samples differ, a second
# call keeps them, a template without 'set Seed = 1' is refused, relative
# paths work, and fit_library.sh fits the eq-27 envelope and the eq-28 law
# of the library (short CTT runs) and prints the .prm lines.
#   check_sample_library.sh <femxdem-rve> <make_library.sh> <template.prm>
set -euo pipefail
rve=$1
script=$2
template=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$template" "$work/lib.prm"
sed -i -e 's/dense_II_150_s1.h5/lib_s1.h5/' "$work/lib.prm"
bash "$script" "$rve" "$work/lib.prm" 2 > "$work/out.txt"
cat "$work/out.txt"
test -f "$work/lib_s1.h5" && test -f "$work/lib_s2.h5"
e1=$(grep -o 'e = [0-9.]*' "$work/lib_s1.log")
e2=$(grep -o 'e = [0-9.]*' "$work/lib_s2.log")
[ "$e1" != "$e2" ] || { echo "seeds 1 and 2 gave the same sample ($e1)"; exit 1; }
before=$(stat -c %Y "$work/lib_s1.h5")
bash "$script" "$rve" "$work/lib.prm" 2 > "$work/again.txt"
[ ! -s "$work/again.txt" ] && [ "$(stat -c %Y "$work/lib_s1.h5")" = "$before" ] ||
  { echo "second call did not keep the samples"; exit 1; }
sed -e 's/set Seed *= *1/set Seed = 7/' "$work/lib.prm" > "$work/bad.prm"
if bash "$script" "$rve" "$work/bad.prm" 1 2> "$work/err.txt"; then
  echo "a template without 'set Seed = 1' was accepted"; exit 1
fi
grep -q "has no line 'set Seed = 1'" "$work/err.txt"
# Relative paths to the executable and the template.
mkdir "$work/rel"
cp "$work/lib.prm" "$work/rel/lib.prm"
(cd "$work" && bash "$script" "$(realpath --relative-to=. "$rve")" rel/lib.prm 1 > /dev/null)
test -f "$work/rel/lib_s1.h5"
# The fit of the two-seed library: 8 CTT runs to 1 %.
fit=$(dirname "$script")/fit_library.sh
FINAL_STRAIN=0.01 bash "$fit" "$(dirname "$(dirname "$rve")")" "$work/lib" 2 "$work/fit" > "$work/fit.txt"
cat "$work/fit.txt"
grep -Eq "fitted on 8 CTT runs" "$work/fit.txt"
for key in "Envelope M" "Envelope p_t" "Law parameter a" "Law parameter b"; do
  grep -Eq "set $key *= *[0-9][0-9.e+-]*$" "$work/fit.txt" ||
    { echo "fit_library.sh printed no number for '$key'"; exit 1; }
done
if bash "$fit" "$(dirname "$(dirname "$rve")")" "$work/lib" 3 2> "$work/err.txt"; then
  echo "a library with a missing seed was accepted"; exit 1
fi
grep -q "lib_s3.h5 is missing" "$work/err.txt"
echo LIBRARY_OK

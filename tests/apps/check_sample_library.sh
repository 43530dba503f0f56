#!/usr/bin/env bash
# app.sample_library: make_library.sh prepares a library of two seeds from a
# copy of apps/bvp/samples/dense_II_150.prm, the samples differ, a second
# call keeps them, and a template without 'set Seed = 1' is refused.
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
echo LIBRARY_OK

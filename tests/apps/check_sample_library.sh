#!/usr/bin/env bash
# app.sample_library: make_library.sh prepares a library of two seeds from a
# copy of apps/bvp/samples/dense_II_150.prm, the samples differ, a second
# call keeps them, a template without 'set Seed = 1' is refused, relative
# paths work, and fit_library.sh fits the eq-27 envelope and the eq-28/29
# law of the library (CTT runs past their peaks) to a checked quality and
# prints the .prm lines.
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
# The fit of seed 1: 4 CTT runs to 5 % (past their peaks: the analysis
# refuses a CTT that shows none), and its quality: the envelope fits the
# four peaks (R^2 >= 0.99) with admissible parameters (0.3 <= M <= 3,
# 0 <= p_t < p_c), the law's R^2 >= 0.5. (To 1 %, as this test ran before,
# the "peaks" were not peaks and the fit was degenerate: M = 0.052,
# p_c = 9.9e11 Pa.)
fit=$(dirname "$script")/fit_library.sh
FINAL_STRAIN=0.05 bash "$fit" "$(dirname "$(dirname "$rve")")" "$work/lib" 1 "$work/fit" > "$work/fit.txt"
cat "$work/fit.txt"
grep -Eq "fitted on 4 CTT runs" "$work/fit.txt"
num='[0-9][0-9.e+-]*'
grep -Eq "set Strength envelope *= *$num, $num, $num, $num$" "$work/fit.txt" ||
  { echo "fit_library.sh printed no four numbers for 'Strength envelope'"; exit 1; }
for key in "Law parameter a" "Law parameter b"; do
  grep -Eq "set $key *= *$num$" "$work/fit.txt" ||
    { echo "fit_library.sh printed no number for '$key'"; exit 1; }
done
/usr/bin/python3 - "$work/fit/analysis/analysis.txt" << 'PY' || exit 1
import sys
v = {}
for line in open(sys.argv[1]):
    if "=" in line and not line.startswith("#"):
        k, _, x = line.partition("=")
        try:
            v[k.strip()] = float(x.split()[0])
        except ValueError:
            pass
M, pt, pc, r2 = v["envelope_M"], v["envelope_p_t"], v["envelope_p_c"], v["envelope_r_squared"]
law = max(v["eq28_r_squared"], v["eq29_r_squared"])
bad = [w for w, ok in [("envelope R^2 %g < 0.99" % r2, r2 >= 0.99),
                        ("M = %g outside [0.3, 3]" % M, 0.3 <= M <= 3),
                        ("p_t = %g, p_c = %g: not 0 <= p_t < p_c" % (pt, pc), 0 <= pt < pc),
                        # A cap above 100 MPa, 500x the largest confining
                        # stress fitted (200 kPa), is not constrained by the
                        # runs (the degenerate fit had 9.9e11 Pa).
                        ("p_c = %g Pa above 1e8" % pc, pc <= 1e8),
                        # Observed 0.87 (eq. 28) / 0.83 (eq. 29).
                        ("law R^2 %g < 0.75" % law, law >= 0.75)] if not ok]
print("fit quality:", "; ".join(bad) if bad else "M %g, p_t %g, p_c %g, R^2 %g, law R^2 %g" % (M, pt, pc, r2, law))
sys.exit(1 if bad else 0)
PY
if bash "$fit" "$(dirname "$(dirname "$rve")")" "$work/lib" 3 2> "$work/err.txt"; then
  echo "a library with a missing seed was accepted"; exit 1
fi
grep -q "lib_s3.h5 is missing" "$work/err.txt"
echo LIBRARY_OK

#!/usr/bin/env bash
# Regression run of femxdem-rve-demo: a 150-particle bonded sample, sheared
# to 0.4 % axial strain. Checks the series file (header, row count, columns in
# range) and compares the final p, q and intact-bond count with the
# reference tests/apps/rve_demo.reference within the stated tolerances
# (tolerant to round-off differences between compilers, not to model changes).
set -euo pipefail
app=$1
reference=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$app" --particles 150 --seed 5 --strain 0.004 --rate 100 --quiet --output "$work/series.tsv" > "$work/log"
[[ -f "$work/series.tsv" ]] || { echo "no series written"; exit 1; }
[[ ! -f "$work/series.tsv.part" ]] || { echo "temporary file left behind"; exit 1; }
grep -q '^# 6: B_N (-)' "$work/series.tsv" || { echo "header missing B_N"; exit 1; }
rows=$(grep -vc '^#' "$work/series.tsv")
(( rows >= 20 )) || { echo "only $rows rows"; exit 1; }
last=$(grep -v '^#' "$work/series.tsv" | tail -1)
/usr/bin/python3 - "$last" "$reference" <<'PY'
import sys
values = [float(x) for x in sys.argv[1].split()]
axial, ev, p, q, e, bn, b0, z, bonds = values[:9]
ref = {}
for line in open(sys.argv[2]):
    if line.strip() and not line.startswith('#'):
        k, v, tol = line.split()
        ref[k] = (float(v), float(tol))
ok = True
for name, value in (('p', p), ('q', q), ('intact_bonds', bonds), ('void_ratio', e)):
    v, tol = ref[name]
    good = abs(value - v) <= tol * abs(v)
    ok &= good
    print(f"{name}: {value:.6g} reference {v:.6g} (tolerance {tol:.0%}) {'ok' if good else 'FAIL'}")
for name, value in (('B_N', bn), ('B_0', b0)):
    good = 0.0 <= value <= 1.0
    ok &= good
    print(f"{name}: {value:.4g} in [0, 1] {'ok' if good else 'FAIL'}")
sys.exit(0 if ok else 1)
PY

#!/usr/bin/env bash
# Regression run of femxdem-rve on tests/apps/rve_ctt_small.prm:
#  1. the series has its header and rows, the final p, q and intact bonds
#     match tests/apps/rve_ctt_small.reference within the stated tolerances,
#     and the prepared sample was saved as HDF5;
#  2. the same test started from the saved sample (Source = hdf5) writes a
#     bit-identical series (save/load continues exactly).
set -euo pipefail
app=$1
prm=$2
reference=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
here=$(cd "$(dirname "$0")" && pwd)
cd "$work"
"$app" "$prm" > log1
[[ -f series.tsv && -f sample.h5 ]] || { echo "missing output"; cat log1; exit 1; }
[[ ! -f series.tsv.part ]] || { echo "temporary file left behind"; exit 1; }
grep -q '^# 13: q (Pa)' series.tsv || { echo "header missing q"; exit 1; }
mv series.tsv series_generated.tsv
sed -e 's/set Source *= generate/set Source = hdf5\n  set Input file = sample.h5/' \
    -e 's/set Save sample *= sample.h5/set Save sample =/' "$prm" > from_sample.prm
"$app" from_sample.prm > log2
# Row 0 is written before stage 1 in both runs; all rows must agree exactly.
if ! cmp -s series_generated.tsv series.tsv; then
  echo "run from the saved sample differs from the run that generated it:"
  diff series_generated.tsv series.tsv | head -5
  exit 1
fi
# The plot script (Debian's matplotlib) reads the series and writes a PNG.
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$here/../../scripts/plot_series.py" series.tsv plot.png > /dev/null
  [[ -s plot.png ]] || { echo "plot_series.py wrote no PNG"; exit 1; }
fi
last=$(grep -v '^#' series.tsv | tail -1)
/usr/bin/python3 - "$last" "$reference" <<'PY'
import sys
v = [float(x) for x in sys.argv[1].split()]
values = {'p': v[11], 'q': v[12], 'void_ratio': v[13], 'intact_bonds': v[17], 'axial_strain': v[3]}
ok = True
for line in open(sys.argv[2]):
    if line.strip() and not line.startswith('#'):
        name, ref, tol = line.split()
        ref, tol = float(ref), float(tol)
        good = abs(values[name] - ref) <= tol * abs(ref)
        ok &= good
        print(f"{name}: {values[name]:.6g} reference {ref:.6g} (tolerance {tol:.1%}) {'ok' if good else 'FAIL'}")
sys.exit(0 if ok else 1)
PY

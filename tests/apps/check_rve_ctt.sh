#!/usr/bin/env bash
# Regression run of femxdem-rve on tests/apps/rve_ctt_small.prm:
#  1. the series has its header and rows, and all of it matches
#     tests/apps/rve_ctt_small.series (compare_series.py: every row and
#     column within 1e-6 of the column's scale), and the prepared sample
#     was saved as HDF5;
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
# A copy here: the .prm's relative outputs start at its folder.
cp "$prm" case.prm
"$app" case.prm > log1
[[ -f series.tsv && -f sample.h5 ]] || { echo "missing output"; cat log1; exit 1; }
[[ ! -f series.tsv.part ]] || { echo "temporary file left behind"; exit 1; }
# The header row (docs/outputs.md), column k its k-th heading.
heading() { awk -F'\t' -v k="$2" '!/^#/ {print $k; exit}' "$1"; }
[[ "$(heading series.tsv 13)" == "q (Pa)" ]] || { echo "header missing q"; exit 1; }
mv series.tsv series_generated.tsv
sed -e 's/set Source *= generate/set Source = hdf5\n  set Input file = sample.h5/' \
    -e 's/set Save sample *= sample.h5/set Save sample =/' case.prm > from_sample.prm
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
# The whole trajectory against the reference (deterministic to round-off
# of the same compiler; every row and column within 1e-6 of its column's
# scale).
/usr/bin/python3 "$here/compare_series.py" series.tsv "$reference"
# 3. With an eq. 27 envelope the series gains eta_f and B_sigma (eq. 26),
#    the other columns unchanged; B_sigma recomputed here from p, q, B_0.
cat from_sample.prm > with_envelope.prm
printf 'subsection Degradation\n  set Strength envelope = 1.2, 1e5, 1e7, 2\nend\n' >> with_envelope.prm
mv series.tsv series_plain.tsv
"$app" with_envelope.prm > log3
[[ "$(heading series.tsv 26)" == "eta_f (-)" && "$(heading series.tsv 27)" == "B_sigma (-)" ]] \
  || { echo "envelope columns missing"; exit 1; }
/usr/bin/python3 - series_plain.tsv series.tsv <<'PY'
import math, sys
rows = lambda f: [l.rstrip("\n").split("\t") for l in open(f) if not l.startswith('#')][1:]  # after the header row
plain, full = rows(sys.argv[1]), rows(sys.argv[2])
assert len(plain) == len(full) > 2, (len(plain), len(full))
for a, b in zip(plain, full):
    assert a == b[:25], "columns 1-25 differ with the envelope"
    p, q, b0, eta_f, bs = float(b[11]), float(b[12]), float(b[15]), float(b[25]), float(b[26])
    M, pt, pc, n = 1.2, 1e5, 1e7, 2.   # eq. 27, as in dem/degradation_fits.h
    base = pc / (p + pt) - 1
    expect_eta_f = max(M * (p + pt) / p * base**(1 / n), M) if base > 0 else M
    assert abs(eta_f - expect_eta_f) <= 1e-6 * expect_eta_f, (eta_f, expect_eta_f)
    expect = 2 * b0 / (1 + (q / p / eta_f)**2)
    assert abs(bs - expect) <= 1e-6 * max(1e-12, abs(expect)) + 1e-12, (bs, expect)
print("envelope columns ok:", len(full), "rows")
PY

#!/usr/bin/env python3
"""compare_tsv.py A.tsv B.tsv [--rtol R] [--atol A]: the two tab-separated
files have the same header and the same numbers within tolerances
(|a - b| <= atol * scale + rtol * max(|a|, |b|), scale the largest finite
magnitude in the column). Exit 1 with the first differing cell named
otherwise. Every cell is compared: a row with more or fewer cells than the
header, a NaN or Inf against anything but the same NaN or Inf, a non-numeric
cell that differs, and a table without data rows all fail. Lines starting
with '#' are comments."""
import math
import sys

from tolerance_option import pop_float_option


def read(path):
    with open(path) as f:
        rows = [line.rstrip("\n").split("\t") for line in f
                if line.strip() and not line.startswith("#")]
    if not rows:
        raise ValueError(f"{path}: no header")
    return rows[0], rows[1:]


def number(v):
    try:
        return float(v)
    except ValueError:
        return None


def main(argv):
    args = [a for a in argv[1:]]
    rtol = pop_float_option(args, "--rtol", 1e-9)
    atol = pop_float_option(args, "--atol", 1e-12)
    if len(args) != 2:
        print(__doc__); return 2
    try:
        ha, a = read(args[0])
        hb, b = read(args[1])
    except (OSError, ValueError) as e:
        print(e); return 1
    if ha != hb:
        print("headers differ:\n  %s\n  %s" % (ha, hb)); return 1
    for path, rows in ((args[0], a), (args[1], b)):
        if not rows:
            print(f"{path}: no data rows (an empty table compares nothing)"); return 1
        for i, r in enumerate(rows):
            if len(r) != len(ha):
                print(f"{path}: row {i + 1} has {len(r)} cells, the header {len(ha)}"); return 1
    if len(a) != len(b):
        print("row counts differ: %d vs %d" % (len(a), len(b))); return 1
    worst = 0.0
    for c, name in enumerate(ha):
        finite = [abs(x) for x in (number(r[c]) for r in a + b)
                  if x is not None and math.isfinite(x)]
        scale = max(finite + [0.0])
        for i, (ra, rb) in enumerate(zip(a, b)):
            x, y = number(ra[c]), number(rb[c])
            if x is None or y is None:
                if ra[c] != rb[c]:
                    print("row %d column %s: '%s' vs '%s'" % (i + 1, name, ra[c], rb[c])); return 1
                continue
            if not (math.isfinite(x) and math.isfinite(y)):
                same = (math.isnan(x) and math.isnan(y)) or x == y
                if not same:
                    print("row %d column %s: %r vs %r (not finite)" % (i + 1, name, x, y)); return 1
                continue
            d = abs(x - y)
            allowed = atol * scale + rtol * max(abs(x), abs(y))
            if d > allowed:
                print("row %d column %s: %r vs %r (difference %g > %g)" % (i + 1, name, x, y, d, allowed))
                return 1
            if scale > 0:
                worst = max(worst, d / scale)
    print("same within rtol %g, atol %g (largest difference / column scale: %.3g)" % (rtol, atol, worst))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/python3
"""compare_series.py RUN REFERENCE [--rtol R]: a whole RVE series (the
rows of femxdem-rve / femxdem-rve-demo, read by scripts/series_io.py: '#'
comment lines, the header row, or the numbered comment lines of an older
series) against its reference: the same column names, the same number of
rows (at least one) and of columns in every row, and every value within R
(default 1e-6) times the largest magnitude of its column in the reference;
NaN only against NaN. Exit 1 naming the first differing cell; an empty or
missing reference fails."""
import math
import os
import sys

from tolerance_option import pop_float_option

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from series_io import read_table  # noqa: E402

names = {}


def rows(path):
    names[path], table = read_table(path)
    return table


def main(argv):
    args = list(argv[1:])
    rtol = pop_float_option(args, "--rtol", 1e-6)
    if len(args) != 2:
        print(__doc__)
        return 2
    run, ref = rows(args[0]), rows(args[1])
    if not ref:
        print(f"reference {args[1]} has no rows")
        return 1
    if len(run) != len(ref):
        print(f"{len(run)} rows, the reference {len(ref)}")
        return 1
    if names[args[0]] != names[args[1]]:
        print(f"columns {names[args[0]]}, the reference {names[args[1]]}")
        return 1
    width = len(ref[0])
    for k, (a, b) in enumerate(zip(run, ref)):
        if len(a) != width or len(b) != width:
            print(f"row {k}: {len(a)} columns, the reference {len(b)} "
                  f"(header width {width})")
            return 1
    scale = [max((abs(float(r[c])) for r in ref
                  if math.isfinite(float(r[c]))), default=0.)
             for c in range(width)]
    worst = 0.
    for k, (a, b) in enumerate(zip(run, ref)):
        for c in range(width):
            x, y = float(a[c]), float(b[c])
            if math.isnan(x) or math.isnan(y) or math.isinf(x) or math.isinf(y):
                if not (x == y or (math.isnan(x) and math.isnan(y))):
                    print(f"row {k} column {c + 1}: {a[c]} against {b[c]}")
                    return 1
                continue
            d = abs(x - y)
            if d > rtol * scale[c]:
                print(f"row {k} column {c + 1}: {a[c]} against the "
                      f"reference {b[c]} (allowed {rtol:g} x {scale[c]:g})")
                return 1
            if scale[c] > 0:
                worst = max(worst, d / scale[c])
    print(f"series matches its reference: {len(ref)} rows x {width} "
          f"columns, largest difference {worst:.2g} of a column's scale")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/env python3
"""compare_tsv.py A.tsv B.tsv [--rtol R] [--atol A]: the two tab-separated
files have the same header and the same numbers within tolerances
(|a - b| <= atol + rtol * max(|a|, |b|), column scale taken into account:
atol is multiplied by the largest magnitude in the column). Exit 1 with the
first differing cell named otherwise."""
import sys


def read(path):
    with open(path) as f:
        rows = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    return rows[0], [[float(v) for v in r] for r in rows[1:]]


def main(argv):
    args = [a for a in argv[1:]]
    rtol, atol = 1e-9, 1e-12
    if "--rtol" in args:
        i = args.index("--rtol"); rtol = float(args[i + 1]); del args[i:i + 2]
    if "--atol" in args:
        i = args.index("--atol"); atol = float(args[i + 1]); del args[i:i + 2]
    if len(args) != 2:
        print(__doc__); return 2
    ha, a = read(args[0])
    hb, b = read(args[1])
    if ha != hb:
        print("headers differ:\n  %s\n  %s" % (ha, hb)); return 1
    if len(a) != len(b):
        print("row counts differ: %d vs %d" % (len(a), len(b))); return 1
    worst = 0.0
    for c, name in enumerate(ha):
        scale = max([abs(r[c]) for r in a] + [abs(r[c]) for r in b] + [0.0])
        for i, (ra, rb) in enumerate(zip(a, b)):
            d = abs(ra[c] - rb[c])
            allowed = atol * scale + rtol * max(abs(ra[c]), abs(rb[c]))
            if d > allowed:
                print("row %d column %s: %r vs %r (difference %g > %g)" % (i + 1, name, ra[c], rb[c], d, allowed))
                return 1
            if scale > 0:
                worst = max(worst, d / scale)
    print("same within rtol %g, atol %g (largest difference / column scale: %.3g)" % (rtol, atol, worst))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

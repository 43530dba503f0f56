#!/usr/bin/python3
"""compare_tsv.py must fail on every kind of difference and pass on tables
within tolerance (issue 17: NaN never failed, a NaN in a first row switched
a column off, an Inf made the tolerance infinite, extra cells and
header-only files passed). Usage: check_compare_tsv.py <compare_tsv.py>"""
import os
import subprocess
import sys
import tempfile

tool = sys.argv[1]
work = tempfile.mkdtemp()
H = "step\ttime\tF\n"


def verdict(a, b, *extra):
    pa, pb = os.path.join(work, "a.tsv"), os.path.join(work, "b.tsv")
    open(pa, "w").write(a)
    open(pb, "w").write(b)
    r = subprocess.run([sys.executable, tool, pa, pb, *extra],
                       capture_output=True, text=True)
    # A crash (a Python traceback) is not a verdict.
    return -1 if "Traceback" in r.stderr else r.returncode


cases = [  # (name, a, b, expected exit code)
    ("identical", H + "0\t0\t1.5\n1\t0.5\t2.5\n", H + "0\t0\t1.5\n1\t0.5\t2.5\n", 0),
    ("within rtol", H + "0\t0\t1.0\n", H + "0\t0\t1.0000000000001\n", 0),
    ("beyond rtol", H + "0\t0\t1.0\n", H + "0\t0\t1.001\n", 1),
    ("NaN against a number", H + "0\t0\tnan\n", H + "0\t0\t1.0\n", 1),
    ("NaN in the first row switches nothing off",
     H + "0\t0\tnan\n1\t0.5\t2.0\n", H + "0\t0\tnan\n1\t0.5\t3.0\n", 1),
    ("both NaN", H + "0\t0\tnan\n", H + "0\t0\tnan\n", 0),
    ("the same Inf", H + "0\t0\tinf\n1\t0\t1\n", H + "0\t0\tinf\n1\t0\t1\n", 0),
    ("Inf against a number", H + "0\t0\tinf\n1\t0\t1\n", H + "0\t0\t5\n1\t0\t1\n", 1),
    ("Inf does not widen the tolerance",
     H + "0\t0\tinf\n1\t0\t1\n", H + "0\t0\tinf\n1\t0\t2\n", 1),
    ("a cell beyond the header", H + "0\t0\t1\t7\n", H + "0\t0\t1\t8\n", 1),
    ("a missing cell", H + "0\t0\n", H + "0\t0\n", 1),
    ("header only", H, H, 1),
    ("row counts", H + "0\t0\t1\n", H + "0\t0\t1\n1\t1\t1\n", 1),
    ("header", H + "0\t0\t1\n", "step\ttime\tG\n0\t0\t1\n", 1),
    ("text cell", H + "0\tx\t1\n", H + "0\ty\t1\n", 1),
]
bad = [n for n, a, b, want in cases if verdict(a, b) != want]
if bad:
    print("compare_tsv.py wrong on:", ", ".join(bad))
    sys.exit(1)
print(f"COMPARE_TSV_OK ({len(cases)} cases)")

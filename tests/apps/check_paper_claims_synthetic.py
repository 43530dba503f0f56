#!/usr/bin/python3
"""check_paper_claims_synthetic.py <check_paper_claims.py> <work dir>: the
paper-claims checker's holds/fails logic on a tiny synthetic campaign whose
verdicts are known: 1D compression series of samples I and II (with B_0 and
B_N) and the two samples' analysis.txt. Two such campaigns: six claims
(structural yield of I, gradual yield of II, B_0 below B_N in compression
of I and of II, the B_sigma collapse of I and of II) hold in one and fail
in the other, with the numbers printed; every other claim is 'not-run'.
The checker's exit code must be 0 (a crash is not a verdict), read
directly, not through a pipe. Prints PAPER_CLAIMS_SYNTHETIC_OK."""
import os
import shutil
import subprocess
import sys

checker, root = sys.argv[1], sys.argv[2]
shutil.rmtree(root, ignore_errors=True)


def series(work, name, void_ratios, b0, bn):
    """A 1D compression series: stage 0 (compaction, ignored), then stages
    1..4 at p = 1e4..1e7 Pa ending at the given void ratios."""
    os.makedirs(os.path.join(work, name))
    rows = [(0, 5e3, 0.85, 0.0, 0.0)]
    for k, e in enumerate(void_ratios, start=1):
        p = 10.0 ** (3 + k)
        rows += [(k, 0.5 * p, e + 0.001, b0, bn), (k, p, e, b0, bn)]
    with open(os.path.join(work, name, "series.tsv"), "w") as f:
        for i, n in enumerate(["stage ()", "p (Pa)", "void_ratio ()", "B_0 ()", "B_N ()"], 1):
            f.write(f"# {i}: {n}\n")
        f.writelines("\t".join(repr(float(v)) for v in r) + "\n" for r in rows)


def analysis(work, sample, spread_b0, spread_bs):
    os.makedirs(os.path.join(work, f"analysis_{sample}"))
    with open(os.path.join(work, f"analysis_{sample}", "analysis.txt"), "w") as f:
        f.write(f"# synthetic\nspread_B_0 = {spread_b0}\nspread_B_sigma = {spread_bs}\n"
                "eq28_r_squared = 0.99\neq29_r_squared = 0.98\n")


def check(work, want):
    """Runs the checker on work; a list of what is wrong."""
    out_path = os.path.join(work, "claims.txt")
    with open(out_path, "w") as out:
        rc = subprocess.run([sys.executable, checker, work], stdout=out,
                            stderr=subprocess.STDOUT).returncode
    text = open(out_path).read()
    print(f"{os.path.basename(work)}:\n{text}", end="")
    if rc != 0:
        return [f"check_paper_claims.py exited with code {rc}"]
    verdicts = {}
    for line in text.splitlines():
        fields = dict(f.split("=", 1) for f in line.split()[:2] if "=" in f)
        if "claim" in fields:
            verdicts[fields["claim"]] = (fields.get("verdict"), line)
    bad = []
    for claim, (verdict, numbers) in want.items():
        got, line = verdicts.get(claim, (None, ""))
        if got != verdict or numbers not in line:
            bad.append(f"{claim}: expected verdict={verdict} with '{numbers}', got '{line}'")
    others = {c: v for c, (v, _) in verdicts.items() if c not in want}
    if len(verdicts) != 15 or any(v != "not-run" for v in others.values()):
        bad.append(f"expected 15 claims, the other 9 not-run: got {len(verdicts)}, {others}")
    return bad


# Campaign a: compression indices de/dlog10(p) between the stage ends of
# I 0.01, 0.01, 0.08 (last / first = 8 > 2: a structural yield), of II
# 0.005, 0.005, 0.19 (ratio 38, not below I's 8: "II bends more gradually"
# fails); B_0 < B_N in I's 1D test, not in II's; the B_sigma spread below
# 0.8 x the B_0 spread in I, not in II.
a = os.path.join(root, "campaign_a")
series(a, "I_1d", [0.80, 0.79, 0.78, 0.70], b0=0.2, bn=0.5)
series(a, "II_1d", [0.80, 0.795, 0.79, 0.60], b0=0.6, bn=0.4)
analysis(a, "I", 0.5, 0.1)
analysis(a, "II", 0.5, 0.45)
# Campaign b: every one of these verdicts the other way round: I without
# a yield (ratio 1), II more gradual still (ratio 0.25), B_0 > B_N in I
# only, the B_sigma spread small in II only.
b = os.path.join(root, "campaign_b")
series(b, "I_1d", [0.80, 0.79, 0.78, 0.77], b0=0.6, bn=0.4)
series(b, "II_1d", [0.80, 0.78, 0.77, 0.765], b0=0.2, bn=0.5)
analysis(b, "I", 0.5, 0.45)
analysis(b, "II", 0.5, 0.1)
bad = check(a, {"structural_yield_I": ("holds", "ratio=8 "),
                "gradual_yield_II": ("fails", "II=38 vs I=8 "),
                "compression_B0_below_BN_I": ("holds", "1d:B0=0.2,BN=0.5"),
                "compression_B0_below_BN_II": ("fails", "1d:B0=0.6,BN=0.4"),
                "bsigma_collapse_I": ("holds", "spread B_0=0.5 B_sigma=0.1 "),
                "bsigma_collapse_II": ("fails", "spread B_0=0.5 B_sigma=0.45 ")})
bad += check(b, {"structural_yield_I": ("fails", "ratio=1 "),
                 "gradual_yield_II": ("holds", "II=0.25 vs I=1 "),
                 "compression_B0_below_BN_I": ("fails", "1d:B0=0.6,BN=0.4"),
                 "compression_B0_below_BN_II": ("holds", "1d:B0=0.2,BN=0.5"),
                 "bsigma_collapse_I": ("fails", "spread B_0=0.5 B_sigma=0.45 "),
                 "bsigma_collapse_II": ("holds", "spread B_0=0.5 B_sigma=0.1 ")})
if bad:
    print("\n".join(bad))
    sys.exit(1)
print("PAPER_CLAIMS_SYNTHETIC_OK (two campaigns: six claims hold in one and fail "
      "in the other, nine not run)")

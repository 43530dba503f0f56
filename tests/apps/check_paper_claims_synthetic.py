#!/usr/bin/python3
"""check_paper_claims_synthetic.py <check_paper_claims.py> <work dir>: the
paper-claims checker's holds/fails logic on tiny synthetic campaigns whose
verdicts are known: 1D and CSR 0.4 compression series and two CTTs of
samples I and II (with B_0 and B_N), and the two samples' analysis.txt.
Every one of the 15 claims holds in one campaign and fails in another, with
its numbers printed, and each case is built so that inverting the claim's
comparison (or dropping one of its conditions) changes its verdict:
structural yield of I, gradual yield of II, the CSR 0.4 separation of I and
II (too early, too late, never), B -> 1 in shearing (the largest final B_N
counts), B_0 below B_N in compression (CSR 0.4 of I left out, of II not),
B_0 reaching B_N at the end of shearing (every CTT), more softening and
more dilation with stronger bonds (strictly), the same critical state (q
and e each checked), the B_sigma collapse of I and of II. A third campaign
has no analysis: its two collapse claims are 'not-run'.
The checker's exit code must be 0 (a crash is not a verdict), read
directly, not through a pipe. Prints PAPER_CLAIMS_SYNTHETIC_OK."""
import os
import shutil
import subprocess
import sys

checker, root = sys.argv[1], sys.argv[2]
shutil.rmtree(root, ignore_errors=True)


def write_series(work, name, header, rows):
    os.makedirs(os.path.join(work, name))
    with open(os.path.join(work, name, "series.tsv"), "w") as f:
        for i, n in enumerate(header, 1):
            f.write(f"# {i}: {n}\n")
        f.writelines("\t".join(repr(float(v)) for v in r) + "\n" for r in rows)


def series(work, name, void_ratios, b0, bn):
    """A compression series (1D or CSR): stage 0 (compaction, ignored), then
    stages 1..4 at p = sigma_1 = 1e4..1e7 Pa ending at the given void
    ratios."""
    rows = [(0, 5e3, 5e3, 0.85, 0.0, 0.0)]
    for k, e in enumerate(void_ratios, start=1):
        p = 10.0 ** (3 + k)
        rows += [(k, 0.5 * p, 0.5 * p, e + 0.001, b0, bn), (k, p, p, e, b0, bn)]
    write_series(work, name, ["stage ()", "p (Pa)", "sigma_1 (Pa)", "void_ratio ()", "B_0 ()", "B_N ()"],
                 rows)


def ctt(work, name, q, e, b0, bn):
    """A CTT series: q and e along the shearing (one stage); B_0 and B_N rise
    linearly to their final values."""
    n = len(q)
    rows = [(1, q[i], e[i], b0 * i / (n - 1), bn * i / (n - 1)) for i in range(n)]
    write_series(work, name, ["stage ()", "q (Pa)", "void_ratio ()", "B_0 ()", "B_N ()"], rows)


def analysis(work, sample, spread_b0, spread_bs):
    os.makedirs(os.path.join(work, f"analysis_{sample}"))
    with open(os.path.join(work, f"analysis_{sample}", "analysis.txt"), "w") as f:
        f.write(f"# synthetic\nspread_B_0 = {spread_b0}\nspread_B_sigma = {spread_bs}\n"
                "eq28_r_squared = 0.99\neq29_r_squared = 0.98\n")


def check(work, want):
    """Runs the checker on work; a list of what is wrong. want: claim ->
    (verdict, substrings its line must hold, substrings it must not hold);
    every claim not in want must be 'not-run'."""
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
    for claim, (verdict, present, *absent) in want.items():
        got, line = verdicts.get(claim, (None, ""))
        present = [present] if isinstance(present, str) else present
        absent = absent[0] if absent else []
        if got != verdict or any(s not in line for s in present) or any(s in line for s in absent):
            bad.append(f"{os.path.basename(work)}: {claim}: expected verdict={verdict} with "
                       f"{present}{' and without ' + str(absent) if absent else ''}, got '{line}'")
    others = {c: v for c, (v, _) in verdicts.items() if c not in want}
    if len(verdicts) != 15 or any(v != "not-run" for v in others.values()):
        bad.append(f"{os.path.basename(work)}: expected 15 claims, the {15 - len(want)} not listed "
                   f"not-run: got {len(verdicts)}, {others}")
    return bad


# Campaign a. 1D: compression indices de/dlog10(p) between the stage ends of
# I 0.01, 0.01, 0.08 (last / first = 8 > 2: a structural yield), of II
# 0.005, 0.005, 0.19 (ratio 38, not below I's 8: "II bends more gradually"
# fails). CSR 0.4 against 1D: I separates (|de| > 0.005) first at
# sigma_1 = 1e5 Pa, within x4 of 65 kPa (holds; with the |de| test inverted
# it would be 1e4, outside); II at 1e4, below 400 kPa / 4 (fails). B_0 < B_N
# in I's 1D test (holds; I's CSR 0.4 has B_0 > B_N and is left out), not in
# II's 1D test (fails). CTTs (final B_0, B_N): I (0.9, 0.92), (0.6, 0.5): the
# largest B_N 0.92 >= 0.8 (holds; the smallest would fail), B_0 >= B_N - 0.05
# in both (holds); II (0.95, 0.9), (0.85, 0.85) likewise. q_peak / q_end
# 1.5, 1.5 in I, 2.381, 2.439 in II (II softens more: holds); e_end - e_min
# 0.02, 0.01 in I, 0.04, 0.025 in II (holds); final q 200, 400 in I, 210,
# 410 in II (|dq|/q 0.05 < 0.15), final e differ by 0.01, 0.005 (< 0.02):
# the same critical state holds. The B_sigma spread below 0.8 x the B_0
# spread in I (holds), not in II (fails).
a = os.path.join(root, "campaign_a")
series(a, "I_1d", [0.80, 0.79, 0.78, 0.70], b0=0.2, bn=0.5)
series(a, "II_1d", [0.80, 0.795, 0.79, 0.60], b0=0.6, bn=0.4)
series(a, "I_csr_0.4", [0.80, 0.78, 0.77, 0.69], b0=0.7, bn=0.3)
series(a, "II_csr_0.4", [0.79, 0.785, 0.78, 0.59], b0=0.3, bn=0.6)
ctt(a, "I_ctt_100", q=[0, 300, 200], e=[0.80, 0.75, 0.77], b0=0.9, bn=0.92)
ctt(a, "I_ctt_200", q=[0, 600, 400], e=[0.78, 0.74, 0.75], b0=0.6, bn=0.5)
ctt(a, "II_ctt_100", q=[0, 500, 210], e=[0.80, 0.74, 0.78], b0=0.95, bn=0.9)
ctt(a, "II_ctt_200", q=[0, 1000, 410], e=[0.78, 0.73, 0.755], b0=0.85, bn=0.85)
analysis(a, "I", 0.5, 0.1)
analysis(a, "II", 0.5, 0.45)
# Campaign b: every one of these verdicts the other way round. 1D: I without
# a yield (ratio 1), II more gradual still (ratio 0.25). CSR 0.4: I never
# separates by more than 0.005 (fails), II first at 1e6 Pa, within x4 of
# 400 kPa (holds; with the |de| test inverted it would be 1e4). B_0 > B_N in
# I only (II's CSR 0.4 holds as well). CTTs: the largest final B_N 0.7 in
# I, 0.79 in II (< 0.8: both fail); B_0 0.5 < B_N 0.7 - 0.05 in one CTT of
# I and of II (fails, though the other CTT of II reaches it). Softening and
# dilation of a's I and II swapped (II less: both fail); final q of II 1.5x
# that of I, final e the same (the q condition alone fails the critical
# state).
b = os.path.join(root, "campaign_b")
series(b, "I_1d", [0.80, 0.79, 0.78, 0.77], b0=0.6, bn=0.4)
series(b, "II_1d", [0.80, 0.78, 0.77, 0.765], b0=0.2, bn=0.5)
series(b, "I_csr_0.4", [0.801, 0.792, 0.777, 0.774], b0=0.3, bn=0.6)
series(b, "II_csr_0.4", [0.80, 0.778, 0.76, 0.75], b0=0.3, bn=0.6)
ctt(b, "I_ctt_100", q=[0, 500, 200], e=[0.80, 0.74, 0.78], b0=0.5, bn=0.7)
ctt(b, "I_ctt_200", q=[0, 1000, 400], e=[0.78, 0.73, 0.755], b0=0.6, bn=0.6)
ctt(b, "II_ctt_100", q=[0, 450, 300], e=[0.82, 0.77, 0.78], b0=0.5, bn=0.79)
ctt(b, "II_ctt_200", q=[0, 900, 600], e=[0.76, 0.745, 0.755], b0=0.79, bn=0.7)
analysis(b, "I", 0.5, 0.45)
analysis(b, "II", 0.5, 0.1)
# Campaign c (no analysis: the collapse claims are not run): a's 1D series
# with other B's. CSR 0.4 separates too late in I (1e6 Pa > 4 x 65 kPa) and
# in II (1e7 Pa > 4 x 400 kPa): both fail. B_0 < B_N in both 1D tests, I's
# CSR 0.4 B_0 > B_N left out (holds), II's counted (fails). CTTs: final
# B_N exactly 0.8 in I (holds: >= 0.8), 0.5 in II (fails); B_0 = B_N - 0.04
# in I (holds), 0.1 below in II (fails). The same softening and dilation in
# I and II (not more: fails; e in binary fractions, so that the two
# e_end - e_min are exactly equal); final q equal but final e 0.0625 apart
# (the e condition alone fails the critical state).
c = os.path.join(root, "campaign_c")
series(c, "I_1d", [0.80, 0.79, 0.78, 0.70], b0=0.2, bn=0.5)
series(c, "II_1d", [0.80, 0.795, 0.79, 0.60], b0=0.2, bn=0.5)
series(c, "I_csr_0.4", [0.80, 0.79, 0.77, 0.69], b0=0.9, bn=0.1)
series(c, "II_csr_0.4", [0.80, 0.795, 0.79, 0.58], b0=0.7, bn=0.3)
ctt(c, "I_ctt_100", q=[0, 300, 200], e=[0.75, 0.5, 0.625], b0=0.76, bn=0.8)
ctt(c, "II_ctt_100", q=[0, 300, 200], e=[0.8125, 0.5625, 0.6875], b0=0.4, bn=0.5)
bad = check(a, {"structural_yield_I": ("holds", "ratio=8 "),
                "gradual_yield_II": ("fails", "II=38 vs I=8 "),
                "csr04_separation_I": ("holds", "separates at sigma_1=1e+05 Pa"),
                "csr04_separation_II": ("fails", "separates at sigma_1=1e+04 Pa"),
                "degradation_to_one_I": ("holds", "max final B_N=0.92 "),
                "degradation_to_one_II": ("holds", "max final B_N=0.9 "),
                "compression_B0_below_BN_I": ("holds", "1d:B0=0.2,BN=0.5", ["csr_0.4"]),
                "compression_B0_below_BN_II": ("fails", ["1d:B0=0.6,BN=0.4", "csr_0.4:B0=0.3,BN=0.6"]),
                "shearing_B0_reaches_BN_I": ("holds", "ctt_100:B0=0.9,BN=0.92 ctt_200:B0=0.6,BN=0.5"),
                "shearing_B0_reaches_BN_II": ("holds", "ctt_100:B0=0.95,BN=0.9 ctt_200:B0=0.85,BN=0.85"),
                "softening_increases_with_strength": ("holds", "I=1.5 II=2.41"),
                "dilation_increases_with_strength": ("holds", "I=0.015 II=0.0325"),
                "same_critical_state": ("holds", "max |dq|/q=0.05 (< 0.15) max |de|=0.01 (< 0.02)"),
                "bsigma_collapse_I": ("holds", "spread B_0=0.5 B_sigma=0.1 "),
                "bsigma_collapse_II": ("fails", "spread B_0=0.5 B_sigma=0.45 ")})
bad += check(b, {"structural_yield_I": ("fails", "ratio=1 "),
                 "gradual_yield_II": ("holds", "II=0.25 vs I=1 "),
                 "csr04_separation_I": ("fails", "no separation up to sigma_1=1e+07 Pa"),
                 "csr04_separation_II": ("holds", "separates at sigma_1=1e+06 Pa"),
                 "degradation_to_one_I": ("fails", "max final B_N=0.7 "),
                 "degradation_to_one_II": ("fails", "max final B_N=0.79 "),
                 "compression_B0_below_BN_I": ("fails", "1d:B0=0.6,BN=0.4", ["csr_0.4"]),
                 "compression_B0_below_BN_II": ("holds", ["1d:B0=0.2,BN=0.5", "csr_0.4:B0=0.3,BN=0.6"]),
                 "shearing_B0_reaches_BN_I": ("fails", "ctt_100:B0=0.5,BN=0.7 ctt_200:B0=0.6,BN=0.6"),
                 "shearing_B0_reaches_BN_II": ("fails", "ctt_100:B0=0.5,BN=0.79 ctt_200:B0=0.79,BN=0.7"),
                 "softening_increases_with_strength": ("fails", "I=2.5 II=1.5"),
                 "dilation_increases_with_strength": ("fails", "I=0.0325 II=0.01"),
                 "same_critical_state": ("fails", "max |dq|/q=0.5 (< 0.15) max |de|=0 (< 0.02)"),
                 "bsigma_collapse_I": ("fails", "spread B_0=0.5 B_sigma=0.45 "),
                 "bsigma_collapse_II": ("holds", "spread B_0=0.5 B_sigma=0.1 ")})
bad += check(c, {"structural_yield_I": ("holds", "ratio=8 "),
                 "gradual_yield_II": ("fails", "II=38 vs I=8 "),
                 "csr04_separation_I": ("fails", "separates at sigma_1=1e+06 Pa"),
                 "csr04_separation_II": ("fails", "separates at sigma_1=1e+07 Pa"),
                 "degradation_to_one_I": ("holds", "max final B_N=0.8 "),
                 "degradation_to_one_II": ("fails", "max final B_N=0.5 "),
                 "compression_B0_below_BN_I": ("holds", "1d:B0=0.2,BN=0.5", ["csr_0.4"]),
                 "compression_B0_below_BN_II": ("fails", ["1d:B0=0.2,BN=0.5", "csr_0.4:B0=0.7,BN=0.3"]),
                 "shearing_B0_reaches_BN_I": ("holds", "ctt_100:B0=0.76,BN=0.8"),
                 "shearing_B0_reaches_BN_II": ("fails", "ctt_100:B0=0.4,BN=0.5"),
                 "softening_increases_with_strength": ("fails", "I=1.5 II=1.5"),
                 "dilation_increases_with_strength": ("fails", "I=0.125 II=0.125"),
                 "same_critical_state": ("fails", "max |dq|/q=0 (< 0.15) max |de|=0.0625 (< 0.02)")})
if bad:
    print("\n".join(bad))
    sys.exit(1)
print("PAPER_CLAIMS_SYNTHETIC_OK (three campaigns: each of the 15 claims holds in one and "
      "fails in another; the collapse claims not run without analysis)")

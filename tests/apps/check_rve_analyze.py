#!/usr/bin/python3
"""Synthetic campaign for femxdem-rve-analyze: CTT series whose peaks lie on a
known eq-27 envelope and whose B_0 follows a known eq-28 law of B_sigma
(B_0 = B_sigma (1 + (eta/eta_f)^2) / 2), plus a constant-eta path. The
analysis must recover the law and find B_sigma less path-dependent than B_0.
Also: the 'no peak' check by the last tenth of the strain; --predict (a
path left out of the fits is predicted exactly for B_sigma and not for B_0,
a path of another law not at all, the fit unchanged); --b0-column (B_0 from
another column: its law recovered; a missing column refused by name);
--output (a folder that cannot be made refused by name, none left by a
refused input, missing parents made).
Usage: check_rve_analyze.py <femxdem-rve-analyze> <work dir>"""
import glob
import math
import os
import subprocess
import sys

app, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
M, pt, pc, n = 1.1, 15e3, 600e3, 1.8
ca, cb = 30.0, 0.9


def eta_f(p):
    base = pc / (p + pt) - 1.0
    return M if base <= 0 else max(M * (p + pt) / p * base ** (1.0 / n), M)


def write(name, rows):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write("# 1: p (Pa)\n# 2: q (Pa)\n# 3: B_0 (-)\n# 4: epsilon_d_p (-)\n")
        for r in rows:
            f.write("\t".join(f"{v:.10g}" for v in r) + "\n")
    return path


ctt = []
for s3 in (25e3, 50e3, 100e3, 200e3, 300e3):
    # Peak on the envelope: q = eta_f(p) p with p = s3 + q/3 (solve by iteration).
    q = s3
    for _ in range(200):
        p = s3 + q / 3.0
        q = eta_f(p) * p
    rows = []
    for k in range(1, 101):
        eps = 0.001 * k
        qk = q * min(1.0, k / 30.0)
        pk = s3 + qk / 3.0
        bs = 1.0 - math.exp(-ca * eps ** cb)
        b0 = bs * (1.0 + (qk / pk / eta_f(pk)) ** 2) / 2.0
        rows.append((pk, qk, b0, eps))
    ctt.append(write(f"ctt_{int(s3)}.tsv", rows))

# A compression path at eta = 0.3.
rows = []
for k in range(1, 101):
    eps = 0.001 * k
    pk = 50e3 + 3e6 * eps
    bs = 1.0 - math.exp(-ca * eps ** cb)
    rows.append((pk, 0.3 * pk, bs * (1.0 + (0.3 / eta_f(pk)) ** 2) / 2.0, eps))
path = write("csr.tsv", rows)

out = os.path.join(work, "analysis")
subprocess.run([app, "--output", out, "--ctt", *ctt, "--paths", path], check=True)
result = {}
for line in open(os.path.join(out, "analysis.txt")):
    if "=" in line and not line.startswith("#"):
        k, v = line.split("=", 1)
        result[k.strip()] = v.strip()
checks = [
    ("eq28_c_a", abs(float(result["eq28_c_a"]) - ca) < 0.01 * ca),
    ("eq28_c_b", abs(float(result["eq28_c_b"]) - cb) < 0.01),
    ("eq28_r_squared", float(result["eq28_r_squared"]) > 0.9999),
    ("envelope_M", abs(float(result["envelope_M"]) - M) < 0.02),
    ("spread", float(result["spread_B_sigma"]) < 0.2 * float(result["spread_B_0"])),
]
ok = True
for name, good in checks:
    print(f"{name}: {'ok' if good else 'FAIL'} ({result.get(name, '')})")
    ok &= good
print("spread B_0", result["spread_B_0"], "B_sigma", result["spread_B_sigma"])


# The "no peak" check judges the last tenth of the strain, not of the rows.
def ctt_rows(strains, peak_strain, s3=100e3):
    q = s3
    for _ in range(200):
        p = s3 + q / 3.0
        q = eta_f(p) * p
    rows = []
    for eps in strains:
        qk = q * min(1.0, eps / peak_strain)
        pk = s3 + qk / 3.0
        bs = 1.0 - math.exp(-ca * eps ** cb)
        rows.append((pk, qk, bs * (1.0 + (qk / pk / eta_f(pk)) ** 2) / 2.0, eps))
    return rows


def analyse(name, replaced):
    files = [replaced if "100000" in c else c for c in ctt]
    return subprocess.run([app, "--output", os.path.join(work, name), "--ctt", *files],
                          capture_output=True, text=True)


# Peak at 5 % strain, then a plateau to 10 %, written with 95 rows before
# the peak and 5 after: the last tenth of the rows is still rising, that of
# the strain is flat. A strength: accepted.
dense_early = write("ctt_dense_early.tsv", ctt_rows(
    [0.05 * k / 95 for k in range(1, 96)] + [0.05 + 0.01 * k for k in range(1, 6)], 0.05))
r = analyse("dense_early", dense_early)
checks_peak = [("plateau written densely before its peak accepted", r.returncode == 0)]
# Still rising at its end (peak strain 20 % beyond the 10 % reached), with
# 50 of its 100 rows in the last 0.5 % of strain: the last tenth of the rows
# gains under 1 %, that of the strain 10 %. No peak: refused.
dense_late = write("ctt_dense_late.tsv", ctt_rows(
    [0.0995 * k / 50 for k in range(1, 51)] + [0.0995 + 0.0005 * k / 50 for k in range(1, 51)], 0.2))
r = analyse("dense_late", dense_late)
checks_peak.append(("rising end written densely refused",
                    r.returncode != 0 and "shows no peak" in r.stderr + r.stdout
                    and "90 % of its epsilon_d_p" in r.stderr + r.stdout))
# A femxdem-rve series (stage and epsilon_1 columns): a long isotropic
# stage to epsilon_1 = 0.5, then a shearing stage from 0.5 to 0.6 whose q
# peaks at 0.55 and stays: the last tenth of the *shearing* strain
# (0.59-0.6) is flat, so it is a strength (over all rows, 0.54-0.6 would
# take in the rise and refuse it).
def femxdem_series(name, rows):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write("# 1: stage (-)\n# 2: epsilon_1 (-)\n# 3: p (Pa)\n# 4: q (Pa)\n"
                "# 5: B_0 (-)\n# 6: epsilon_d_p (-)\n")
        for row in rows:
            f.write("\t".join(f"{v:.10g}" for v in row) + "\n")
    return path


s3 = 100e3
q_peak = s3
for _ in range(200):
    q_peak = eta_f(s3 + q_peak / 3.0) * (s3 + q_peak / 3.0)
staged = [(1, 0.5 * k / 50, s3, 0.0, 0.0, 0.0) for k in range(51)]
for k in range(1, 101):
    e1 = 0.5 + 0.1 * k / 100
    qk = q_peak * min(1.0, (e1 - 0.5) / 0.05)
    pk = s3 + qk / 3.0
    eps = e1 - 0.5
    bs = 1.0 - math.exp(-ca * eps ** cb)
    staged.append((2, e1, pk, qk, bs * (1.0 + (qk / pk / eta_f(pk)) ** 2) / 2.0, eps))
r = analyse("staged", femxdem_series("ctt_staged.tsv", staged))
if r.returncode != 0:
    print(r.stdout + r.stderr)
checks_peak.append(("plateau of the last stage (epsilon_1) accepted", r.returncode == 0))
for name, good in checks_peak:
    print(f"{name}: {'ok' if good else 'FAIL'}")
    ok &= good

# --predict: series left out of the fits and predicted by eq. 28 fitted to
# the others. A path at eta = 0.6 whose B_sigma follows the same law is
# predicted exactly for B_sigma, not for B_0 (whose law differs by path).
def compression(eta, name, law_ca=ca):
    rows = []
    for k in range(1, 101):
        eps = 0.001 * k
        pk = 50e3 + 3e6 * eps
        bs = 1.0 - math.exp(-law_ca * eps ** cb)
        rows.append((pk, eta * pk, bs * (1.0 + (eta / eta_f(pk)) ** 2) / 2.0, eps))
    return write(name, rows)


predicted = compression(0.6, "csr_predicted.tsv")
out_predict = os.path.join(work, "predict")
r = subprocess.run([app, "--output", out_predict, "--ctt", *ctt, "--paths", path,
                    "--predict", predicted], capture_output=True, text=True)
pred = {}
if r.returncode == 0:
    for line in open(os.path.join(out_predict, "analysis.txt")):
        if "=" in line and not line.startswith("#"):
            k, v = line.split("=", 1)
            pred[k.strip()] = v.strip()
else:
    print(r.stdout + r.stderr)
get = lambda k: float(pred.get(k, "nan"))
checks_predict = [
    ("predicted B_sigma exact (rms < 1e-3)", get("predict_rms_B_sigma") < 1e-3),
    ("predicted B_0 off (rms > 0.02)", get("predict_rms_B_0") > 0.02),
    ("100 predicted points", pred.get("predict_points") == "100"),
    # The predicted rows stay out of the fit: it still recovers the law.
    ("fit unchanged by --predict", abs(get("eq28_c_a") - float(result["eq28_c_a"])) < 1e-6 * ca),
    ("one line per predicted series", pred.get("predict_0", "").startswith(predicted)),
    ("summary printed", "--predict series: B_sigma" in r.stdout),
]
# A predicted path whose B_sigma follows another law (c_a = 10) is not
# predicted: its B_sigma error is large.
r2 = subprocess.run([app, "--output", os.path.join(work, "predict_other"), "--ctt", *ctt,
                     "--paths", path, "--predict", compression(0.6, "csr_other.tsv", 10.0)],
                    capture_output=True, text=True)
other = dict(l.split(" = ", 1) for l in open(os.path.join(work, "predict_other", "analysis.txt"))
             if " = " in l) if r2.returncode == 0 else {}
checks_predict.append(("other law: B_sigma prediction off (rms > 0.05)",
                       float(other.get("predict_rms_B_sigma", "0")) > 0.05))
# --b0-column: B_0 read from another column. The same CTT series with a
# column B_0_alt built from the law with c_a = 10: the fit recovers 10.
alt = []
for c in ctt:
    rows = [[float(v) for v in l.split()] for l in open(c) if not l.startswith("#")]
    name = os.path.basename(c).replace(".tsv", "_alt.tsv")
    with open(os.path.join(work, name), "w") as f:
        f.write("# 1: p (Pa)\n# 2: q (Pa)\n# 3: B_0 (-)\n# 4: epsilon_d_p (-)\n# 5: B_0_alt (-)\n")
        for pk, qk, b0, eps in rows:
            bs = 1.0 - math.exp(-10.0 * eps ** cb)
            f.write("\t".join(f"{v:.10g}" for v in (pk, qk, b0, eps,
                                                    bs * (1.0 + (qk / pk / eta_f(pk)) ** 2) / 2.0)) + "\n")
    alt.append(os.path.join(work, name))
r3 = subprocess.run([app, "--output", os.path.join(work, "alt"), "--ctt", *alt, "--b0-column", "B_0_alt"],
                    capture_output=True, text=True)
alt_result = dict(l.strip().split(" = ", 1) for l in open(os.path.join(work, "alt", "analysis.txt"))
                  if " = " in l) if r3.returncode == 0 else {}
checks_predict.append(("--b0-column B_0_alt: c_a = 10 recovered",
                       abs(float(alt_result.get("eq28_c_a", "0")) - 10.0) < 0.1))
checks_predict.append(("--b0-column named in analysis.txt", alt_result.get("b0_column") == "B_0_alt"))
r4 = subprocess.run([app, "--output", os.path.join(work, "alt_missing"), "--ctt", *ctt, "--b0-column", "B_0_axial"],
                    capture_output=True, text=True)
checks_predict.append(("missing --b0-column refused, column named",
                       r4.returncode != 0 and "no column 'B_0_axial'" in r4.stderr))
# --loading-rows: a predicted TTT-like series whose consolidation stage
# (stage 1) is off the law and whose shearing (stage 2) follows it is
# predicted exactly with the option (only the shearing counts), not without.
# The initial row (stage 0), as femxdem-rve writes it, is not a stage: with
# it the series still has two stages (it once made the TTTs and CTTs of the
# campaign count as compressions, two rows each).
two_stage = [(0, 0.0, 50e3, 0.0, 0.4, 0.0)]
two_stage += [(1, 0.0, 50e3, 0.0, 0.4, 0.001 * k) for k in range(1, 21)]
for k in range(1, 101):
    eps = 0.02 + 0.001 * k
    pk = 50e3 + 3e6 * eps
    bs = 1.0 - math.exp(-ca * eps ** cb)
    two_stage.append((2, eps, pk, 0.6 * pk, bs * (1.0 + (0.6 / eta_f(pk)) ** 2) / 2.0, eps))
staged_predict = femxdem_series("ttt_two_stages.tsv", two_stage)
def predict_rms(name, extra):
    r = subprocess.run([app, "--output", os.path.join(work, name), "--ctt", *ctt, "--paths", path,
                        "--predict", staged_predict, *extra], capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout + r.stderr)
        return math.nan, ""
    a = dict(l.strip().split(" = ", 1) for l in open(os.path.join(work, name, "analysis.txt")) if " = " in l)
    return float(a["predict_rms_B_sigma"]), a["predict_points"], a.get("predict_0", "")
with_rows, points, first = predict_rms("loading_rows", ["--loading-rows"])
checks_predict.append(("--loading-rows: the 100 shearing rows of the staged series counted",
                       " points 100 " in first))
without_rows, _, _ = predict_rms("all_rows", [])
checks_predict.append(("--loading-rows: only the shearing predicted (rms < 1e-3)", with_rows < 1e-3))
checks_predict.append(("--loading-rows: one path counted", points.startswith("1 (paths")))
checks_predict.append(("without it the consolidation rows count (rms > 0.05)", without_rows > 0.05))
for name, good in checks_predict:
    print(f"{name}: {'ok' if good else 'FAIL'}")
    ok &= good

# --output: a folder that cannot be made (below a regular file) is refused
# naming the entry, and a refused input (a series with no peak) leaves no
# output folder behind; parents of a new folder are made.
import shutil  # noqa: E402
for stale in ("a_file", "refused_out", "new_parent"):
    path = os.path.join(work, stale)
    shutil.rmtree(path, ignore_errors=True)
    if os.path.isfile(path):
        os.remove(path)
blocked = os.path.join(work, "a_file")
open(blocked, "w").write("not a folder\n")
r = subprocess.run([app, "--output", os.path.join(blocked, "out"), "--ctt", *ctt],
                   capture_output=True, text=True)
good = r.returncode != 0 and "--output '" in r.stderr and "cannot create the directory" in r.stderr
print(f"--output below a file refused by name: {'ok' if good else 'FAIL'} ({r.stderr.strip()[:160]})")
ok &= good
refused = os.path.join(work, "refused_out")
# A CTT at sigma_3 = 100 kPa (p = sigma_3 + q/3) whose q still rises at its
# end: refused as "shows no peak", after the series are read.
rising = write("ctt_rising.tsv", ctt_rows([0.001 * k for k in range(1, 101)], 0.2))
r = subprocess.run([app, "--output", refused, "--ctt", *ctt[:3], rising],
                   capture_output=True, text=True)
good = (r.returncode != 0 and "shows no peak" in r.stderr
        and not os.path.exists(refused))
print(f"a refused input leaves no output folder: {'ok' if good else 'FAIL'} ({r.stderr.strip()[:120]})")
ok &= good
nested = os.path.join(work, "new_parent", "child")
r = subprocess.run([app, "--output", nested, "--ctt", *ctt], capture_output=True, text=True)
good = r.returncode == 0 and os.path.exists(os.path.join(nested, "analysis.txt"))
print(f"--output with a missing parent is made: {'ok' if good else 'FAIL'} ({r.stderr.strip()[:120]})")
ok &= good

# The same series in the header-row layout of docs/outputs.md ('name (unit)'
# cells, as femxdem-rve writes them now) and with femxdem-bvp's older
# 'name[unit]' headings: read by column name, the same analysis.
for layout, heading in (("header_row", "{} ({})"), ("brackets", "{}[{}]")):
    files = []
    for c in ctt + [os.path.join(work, "csr.tsv")]:
        rows_c = [l for l in open(c) if not l.startswith("#")]
        name = os.path.join(work, f"{layout}_{os.path.basename(c)}")
        with open(name, "w") as f:
            f.write("# the same rows, another header layout\n")
            f.write("\t".join(heading.format(n, u) for n, u in
                              (("p", "Pa"), ("q", "Pa"), ("B_0", "-"), ("epsilon_d_p", "-"))) + "\n")
            f.writelines(rows_c)
        files.append(name)
    other_out = os.path.join(work, f"analysis_{layout}")
    r = subprocess.run([app, "--output", other_out, "--ctt", *files[:-1], "--paths", files[-1]],
                       capture_output=True, text=True)
    same = r.returncode == 0 and all(
        line.split("=", 1)[1].strip() == result.get(line.split("=", 1)[0].strip())
        for line in open(os.path.join(other_out, "analysis.txt"))
        if "=" in line and not line.startswith("#") and line.split("=", 1)[0].strip().startswith(("eq28", "envelope")))
    print(f"{layout} layout read by column name, same fits: {'ok' if same else 'FAIL'} "
          f"({(r.stderr or '').strip()[:160]})")
    ok &= same
    if r.returncode == 0:
        table = glob.glob(os.path.join(other_out, f"*{layout}_csr_bsigma.tsv"))
        bsigma = [l for l in open(table[0]) if not l.startswith("#")] if table else ["(no table)"]
        good = bsigma[0].startswith("epsilon_d_p (-)\teta (-)\teta_f (-)\tB_0 (-)\tB_sigma (-)\tstage (-)")
        print(f"B_sigma table with its header row: {'ok' if good else 'FAIL'} ({bsigma[0].strip()[:80]})")
        ok &= good

# The Figure 10-12 plot script reads the analysis directory.
try:
    import matplotlib  # noqa: F401
    plot = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "plot_degradation.py")
    subprocess.run([sys.executable, plot, out, os.path.join(out, "degradation.png")], check=True)
    ok &= os.path.getsize(os.path.join(out, "degradation.png")) > 0
except ImportError:
    print("matplotlib missing: plot_degradation.py not checked")
sys.exit(0 if ok else 1)

#!/usr/bin/python3
"""check_paper_claims_synthetic.py <check_paper_claims.py> <work dir>: the
paper-claims checker on synthetic campaigns whose verdicts are known.

A baseline campaign (two seeds, samples I and II, every run of
scripts/paper_campaign.py, analytic series built to agree with the paper:
a sharp yield of I and a gradual one of II, coincident 1D/CSR 1.0/0.7
curves, CSR 0.4 separating at 1.5x the paper's p, B rising at a decreasing
rate after a threshold strain, B_0 < B_N in compression but not in sample
I's CSR 0.4, softening and dilation stronger in II, the same critical
state, ...) must give 'holds' for every claim. Then each perturbation
changes one feature of the baseline and must turn the claims it names to
'fails' (or 'not-run'), and no other claim than those it lists as sharing
the feature, so that every claim is seen to fail when its feature is
absent, and the rule's direction is checked. An empty campaign
gives 'not-run' for every claim. The checker's exit code must be 0, and
scripts/plot_paper_figures.py must draw the baseline's nine figures.
Prints PAPER_CLAIMS_SYNTHETIC_OK."""
import copy
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

checker, root = sys.argv[1], sys.argv[2]
shutil.rmtree(root, ignore_errors=True)
os.makedirs(root)

COLUMNS = ["stage", "epsilon_1", "epsilon_v", "epsilon_s", "sigma_1", "p", "q", "void_ratio",
           "B_N", "B_0", "epsilon_d_p"]
K_PROBE, G_PROBE = 5e7, 4e7
LEVELS = [25e3 * 2 ** (k / 2) for k in range(15)]
CTT = (25e3, 50e3, 100e3, 200e3, 400e3)

BASE = {
    # compression: e = e0 - pre log10(p/p0) - (post-pre) max(0, log10(p/p_y))
    "I": dict(pre=0.01, post=0.2, p_y=100e3, csr_factor={"csr_0.4": 1.3, "csr_0.7": 1.15, "csr_1.0": 1.0, "1d": 1.1},
              sep=65e3, threshold=0.001, a_comp=120.0, b0_power=1.5, b0_power_csr04=0.8,
              curve_offset=0.0, concave=True,
              # shearing
              q_peak=lambda s3: 1.6 * s3 + 20e3, q_cs=lambda s3: 1.5 * s3, soft_length=0.02,
              dilation=0.0, b_start=lambda s3: 0.1 if s3 > 50e3 else 0.0,
              a_shear=lambda k: 40.0 * (1 + 0.02 * k), b0_shear_power=1.5, b0_end_shift=0.0,
              ttt_q=lambda b: 200e3 * (1 - 0.2 * b), ttt_e=lambda b: 0.85 + 0.01 * b,
              ttt_a=lambda b: 40.0 * (1 - 0.02 * b), ttt_soft=0.1, e_drift=0.0, q_drift=0.0,
              half_rate_q=1.0, cycle_G=1.0, cycle_K=1.0,
              rms=(0.05, 0.15), rms_axial=(0.06, 0.14), r2=0.95, h_b=1.0, bsigma_max=1.0),
    "II": dict(pre=0.01, post=0.03, p_y=200e3, csr_factor={"csr_0.4": 1.6, "csr_0.7": 1.3, "csr_1.0": 1.0, "1d": 1.2},
               sep=400e3, threshold=0.005, a_comp=120.0, b0_power=1.5, b0_power_csr04=1.5,
               curve_offset=0.0, concave=True,
               q_peak=lambda s3: 2.0 * s3 + 150e3, q_cs=lambda s3: 1.5 * s3, soft_length=0.02,
               dilation=0.02, b_start=lambda s3: 0.0,
               a_shear=lambda k: 20.0 * (1 + 0.3 * k), b0_shear_power=1.5, b0_end_shift=0.0,
               ttt_q=lambda b: 300e3 * (1 - 0.2 * b), ttt_e=lambda b: 0.86 + 0.01 * b,
               ttt_a=lambda b: 40.0 * (1 - 0.3 * b), ttt_soft=0.3, e_drift=0.0, q_drift=0.0,
               half_rate_q=1.0, cycle_G=1.0, cycle_K=1.0,
               rms=(0.05, 0.15), rms_axial=(0.06, 0.14), r2=0.95, h_b=1.0, bsigma_max=1.0),
}


def write(folder, rows, moduli=True):
    os.makedirs(folder)
    with open(os.path.join(folder, "series.tsv"), "w") as f:
        if moduli:
            f.write(f"# plastic strains ...; unload-reload probe moduli K = {K_PROBE:g} Pa, G = {G_PROBE:g} Pa; p0 = 0 Pa\n")
        for i, n in enumerate(COLUMNS, 1):
            f.write(f"# {i}: {n} (-)\n")
        for r in rows:
            f.write("\t".join(repr(float(r[c])) for c in COLUMNS) + "\n")


def compression(k, case, seed, cycles=False):
    """Stage-end rows (one row per level, stage = level number)."""
    csr = case != "1d" and float(case.split("_")[1])
    e0, rows, stage = 0.95 + 0.001 * seed, [], 0
    ev = 0.0
    for j, p in enumerate(LEVELS):
        e = e0 - k["pre"] * math.log10(p / LEVELS[0]) - (k["post"] - k["pre"]) * max(0.0, math.log10(p / k["p_y"]))
        if case == "csr_0.7":
            e += k["curve_offset"]
        if case == "csr_0.4" and p > k["sep"]:
            e -= 0.1 * math.log10(p / k["sep"])
        eps = 0.001 * (j + 1) ** 1.5
        a = k["a_comp"] * k["csr_factor"][case]
        x = max(0.0, eps - k["threshold"])
        bn = 1 - math.exp(-a * x) if k["concave"] else min(1.0, (a * x / 6) ** 2)
        power = k["b0_power_csr04"] if case == "csr_0.4" else k["b0_power"]
        ev += 0.01
        row = dict(epsilon_1=ev, epsilon_v=ev, epsilon_s=0.0, sigma_1=p, p=p, q=(0.5 * p if csr and csr < 1 else 0.0),
                   void_ratio=e, B_N=bn, B_0=bn ** power, epsilon_d_p=eps)
        stage += 1
        rows.append(dict(row, stage=stage))
        if cycles:
            stage += 1
            rows.append(dict(row, stage=stage, p=p / 2, epsilon_v=ev - (p / 2) / (K_PROBE * k["cycle_K"])))
            stage += 1
            rows.append(dict(row, stage=stage))
    return rows


def shear(k, s3, level, seed, marks=(), q_scale=1.0):
    """Stage 1 (isotropic, two rows), then the shearing to 20 % (stage 2, or
    split at the marks with an unloading stage after each)."""
    iso = dict(epsilon_1=0.0, epsilon_v=0.0, epsilon_s=0.0, sigma_1=s3, p=s3, q=0.0, void_ratio=0.93)
    b_start = k["b_start"](s3)
    eps_start = 0.02 if b_start > 0 else 0.0
    rows = [dict(iso, stage=1, B_N=0.0, B_0=0.0, epsilon_d_p=0.0),
            dict(iso, stage=1, B_N=b_start, B_0=b_start ** k["b0_shear_power"], epsilon_d_p=eps_start)]
    e_cs = 0.9 - 0.05 * math.log2(s3 / 25e3)
    qp, qcs = k["q_peak"](s3) * q_scale, k["q_cs"](s3)
    a = k["a_shear"](level)
    stage = 2
    for e1 in np.linspace(0.0, 0.2, 201):
        q = qp * e1 / 0.01 if e1 < 0.01 else qcs + (qp - qcs) * math.exp(-(e1 - 0.01) / k["soft_length"])
        q *= 1 - k["q_drift"] * max(0.0, e1 - 0.1)
        e = (e_cs + (0.93 - e_cs) * math.exp(-e1 / 0.02) - k["dilation"] * math.exp(-((e1 - 0.05) / 0.02) ** 2)
             + k["e_drift"] * e1)
        eps = eps_start + e1
        bn = 1 - (1 - b_start) * math.exp(-a * e1)
        b0 = bn ** k["b0_shear_power"]
        if e1 > 0.15:
            b0 = min(1.0, b0 + k["b0_end_shift"] * (e1 - 0.15) / 0.05)
        row = dict(stage=stage, epsilon_1=e1, epsilon_v=0.0, epsilon_s=e1, sigma_1=s3 + q, p=s3 + q / 3, q=q,
                   void_ratio=e + 0.001 * seed, B_N=bn, B_0=b0, epsilon_d_p=eps)
        rows.append(row)
        if any(abs(e1 - m) < 1e-9 for m in marks):
            stage += 1
            rows.append(dict(row, stage=stage, q=q / 2, p=s3 + q / 6,
                             epsilon_s=e1 - (q / 2) / (3 * G_PROBE * k["cycle_G"])))
            stage += 1
    return rows


def ttt(k, b, seed):
    rows = [dict(stage=1, epsilon_1=0.0, epsilon_v=0.0, epsilon_s=0.0, sigma_1=1e5, p=1e5, q=0.0, void_ratio=0.93,
                 B_N=0.0, B_0=0.0, epsilon_d_p=0.0)]
    qp, a = k["ttt_q"](b), k["ttt_a"](b)
    for e1 in np.linspace(0.0, 0.2, 101):
        q = qp * e1 / 0.01 if e1 < 0.01 else qp * (1 - k["ttt_soft"] * (1 - math.exp(-(e1 - 0.01) / 0.02)))
        e = k["ttt_e"](b) + 0.08 * math.exp(-e1 / 0.02) - k["dilation"] * math.exp(-((e1 - 0.05) / 0.02) ** 2)
        bn = 1 - math.exp(-a * e1)
        rows.append(dict(stage=2, epsilon_1=e1, epsilon_v=0.0, epsilon_s=e1, sigma_1=1e5 + q, p=1e5, q=q,
                         void_ratio=e + 0.001 * seed, B_N=bn, B_0=bn ** k["b0_shear_power"], epsilon_d_p=e1))
    return rows


def analysis(folder, k, seed, kind):
    os.makedirs(folder)
    with open(os.path.join(folder, "analysis.txt"), "w") as f:
        es, e0 = k["rms_axial" if kind == "prediction_axial" else "rms"]
        if isinstance(e0, tuple):  # a per-seed value
            e0 = e0[seed - 1]
        f.write(f"# synthetic\neq28_r_squared = {k['r2']}\neq29_r_squared = {k['r2']}\neq29_h_b = {k['h_b']}\n"
                f"predict_rms_B_sigma = {es}\npredict_rms_B_0 = {e0}\n")
    if kind == "analysis":
        for name in ("ctt_100000", "csr_1.0"):
            with open(os.path.join(folder, f"x_{name}_series_bsigma.tsv"), "w") as f:
                f.write("# 1: epsilon_d_p (-)\n# 2: eta (-)\n# 3: eta_f (-)\n# 4: B_0 (-)\n# 5: B_sigma (-)\n# 6: stage (-)\n")
                for j in range(1, 51):
                    eps = 0.002 * j
                    bs = k["bsigma_max"] * (1 - math.exp(-50 * eps))
                    f.write(f"{eps}\t0.5\t1.0\t{bs * 0.9}\t{bs}\t2\n")


def make(work, knobs, seeds=(1, 2)):
    for seed in seeds:
        d = os.path.join(work, f"seed_{seed}")
        for s, k in knobs.items():
            for case in ("1d", "csr_1.0", "csr_0.7", "csr_0.4"):
                write(os.path.join(d, f"{s}_{case}"), compression(k, case, seed))
                write(os.path.join(d, f"{s}_{case}_cycles"), compression(k, case, seed, cycles=True))
            for level, s3 in enumerate(CTT):
                write(os.path.join(d, f"{s}_ctt_{s3:g}"), shear(k, s3, level, seed))
            write(os.path.join(d, f"{s}_ctt_100000_half"), shear(k, 100e3, 2, seed, q_scale=k["half_rate_q"]))
            for s3 in (50e3, 200e3):
                write(os.path.join(d, f"{s}_ctt_{s3:g}_cycles"), shear(k, s3, CTT.index(s3), seed, marks=(0.02, 0.05, 0.1)))
            for b in ("0", "0.5", "1"):
                write(os.path.join(d, f"{s}_ttt_b{b}"), ttt(k, float(b), seed))
            for kind in ("analysis", "prediction", "prediction_axial"):
                analysis(os.path.join(d, f"{kind}_{s}"), k, seed, kind)


def verdicts(work):
    out = os.path.join(work, "claims.txt")
    with open(out, "w") as f:
        rc = subprocess.run([sys.executable, checker, work], stdout=f, stderr=subprocess.STDOUT).returncode
    text = open(out).read()
    if rc != 0:
        print(text)
        sys.exit(f"check_paper_claims.py exited with {rc} on {work}")
    v = {}
    for line in text.splitlines():
        if line.startswith("claim="):
            fields = dict(x.split("=", 1) for x in line.split()[:2])
            v[fields["claim"]] = (fields["verdict"], line)
    return v, text


bad = []
base = os.path.join(root, "baseline")
make(base, BASE)
baseline, text = verdicts(base)
print(text, end="")
for claim, (verdict, line) in baseline.items():
    if verdict != "holds":
        bad.append(f"baseline: {line}")
if len(baseline) < 50:
    bad.append(f"baseline: only {len(baseline)} claims")

empty = os.path.join(root, "empty")
os.makedirs(empty)
none, _ = verdicts(empty)
if set(none) != set(baseline) or any(v != "not-run" for v, _ in none.values()):
    bad.append(f"empty campaign: not every claim not-run: {[l for v, l in none.values() if v != 'not-run']}")


def perturb(name, changes, expect, verdict="fails", also=()):
    """changes: (sample, knob, value); expect: claims that must change to
    the verdict; also: claims that may change with them (a feature that two
    claims share); every other claim must keep its baseline verdict."""
    knobs = copy.deepcopy(BASE)
    for sample, key, value in changes:
        if isinstance(knobs[sample][key], dict) and isinstance(value, dict):
            knobs[sample][key] = dict(knobs[sample][key], **value)
        else:
            knobs[sample][key] = value
    work = os.path.join(root, name)
    make(work, knobs)
    got, _ = verdicts(work)
    expect = [expect] if isinstance(expect, str) else expect
    for claim in expect:
        if got.get(claim, ("missing",))[0] != verdict:
            bad.append(f"{name}: {claim} expected {verdict}, got {got.get(claim, ('missing', ''))[1]}")
    changed = [c for c in got if c not in expect and got[c][0] != baseline[c][0]]
    print(f"{name}: {', '.join(expect)} -> {verdict}" + (f"; also changed: {changed}" if changed else ""))
    for c in changed:
        if c not in also:
            bad.append(f"{name}: {c} changed too: {got[c][1]}")
    return got


P = perturb
P("no_yield_I", [("I", "post", 0.02)], ["structural_yield_I", "gradual_yield_II"])
P("curves_apart", [("I", "curve_offset", 0.05)], "compression_curves_coincide_I")
P("no_separation_I", [("I", "sep", 1e9)], ["csr04_separation_I", "csr04_separation_later_in_II"])
P("early_separation_I", [("I", "sep", 20e3)], "csr04_separation_I")
P("early_separation_II", [("II", "sep", 50e3)], ["csr04_separation_II", "csr04_separation_later_in_II"])
P("compression_not_to_one", [("I", "a_comp", 25.0)], "compression_B_to_one_I", also=["csr_effect_larger_in_II"])
P("compression_convex", [("II", "concave", False)], "compression_B_decreasing_rate_II")
P("csr_order_inverted", [("I", "csr_factor", {"csr_0.4": 1.0, "csr_1.0": 1.3})],
  "compression_B_falls_with_csr_I")
P("csr_effect_weak_in_II", [("II", "csr_factor", {"csr_0.4": 1.1, "csr_0.7": 1.05})], "csr_effect_larger_in_II")
P("B0_above_BN_compression", [("II", "b0_power", 0.8)], "compression_B0_below_BN_II",
  also=["compression_B_falls_with_csr_II", "csr_effect_larger_in_II"])
P("no_exception_I", [("I", "b0_power_csr04", 1.5)], "compression_csr04_exception_I")
P("threshold_I_large", [("I", "threshold", 0.02)], "compression_threshold_strain_larger_in_II")
# A sample degraded from the first level on shows no threshold strain.
P("no_threshold_II", [("II", "threshold", 0.0)], "compression_threshold_strain_larger_in_II", verdict="not-run")
P("ctt_q_not_rising", [("I", "q_peak", lambda s3: 300e3)], "ctt_sigma3_trend_I")
P("softening_equal", [("II", "q_peak", lambda s3: 1.6 * s3 + 20e3)], "ctt_softening_increases_with_strength")
P("dilation_equal", [("II", "dilation", 0.0)], ["ctt_dilation_increases_with_strength",
                                               "ttt_dilation_increases_with_strength"])
P("no_critical_state_II", [("II", "e_drift", 0.5)], ["ctt_critical_state_reached_II"],
  also=["same_critical_state"])
P("critical_state_differs", [("II", "q_cs", lambda s3: 2.0 * s3)], "same_critical_state")
P("no_initial_degradation_I", [("I", "b_start", lambda s3: 0.0)], "ctt_initial_degradation_I")
P("initial_degradation_II", [("II", "b_start", lambda s3: 0.1)], "ctt_initial_degradation_II")
P("sigma3_effect_reversed_II", [("II", "a_shear", lambda k: 20.0 * (1 + 0.3 * (4 - k)))], "ctt_B_rises_with_sigma3_II")
P("sigma3_effect_strong_I", [("I", "a_shear", lambda k: 20.0 * (1 + 1.5 * k))], "ctt_sigma3_effect_weaker_in_I")
P("ttt_q_rising", [("II", "ttt_q", lambda b: 300e3 * (1 + 0.2 * b))], "ttt_b_trend_II")
P("ttt_B_rising_II", [("II", "ttt_a", lambda b: 40.0 * (1 + 0.3 * b))], "ttt_B_falls_with_b_II")
P("ttt_b_strong_I", [("I", "ttt_a", lambda b: 40.0 * (1 - 0.45 * b))], "ttt_b_effect_weaker_in_I")
P("B0_above_BN_midway", [("I", "b0_shear_power", 0.7)], "shearing_B0_below_BN_midway_I")
P("B0_below_BN_at_end", [("II", "b0_end_shift", -0.3)], "shearing_B0_reaches_BN_II",
  also=["shearing_B_to_one_II"])
P("shearing_not_to_one", [("I", "a_shear", lambda k: 8.0)], "shearing_B_to_one_I",
  also=["shearing_B0_reaches_BN_I"])
P("no_collapse", [("I", "rms", (0.15, 0.15))], "bsigma_collapse_I")
P("no_collapse_axial", [("I", "rms_axial", (0.15, 0.15))], "bsigma_collapse_axial_B0_I")
# The gain of 0.1 is within twice its seed spread (0.1 +- 0.095).
P("collapse_within_seed_spread", [("II", "rms", (0.05, (0.055, 0.245)))], "bsigma_collapse_II")
P("ttt_softening_equal", [("II", "ttt_soft", 0.1)], "ttt_softening_increases_with_strength")
P("bsigma_above_one", [("I", "bsigma_max", 1.5)], "bsigma_bounds_I")
P("ultimate_not_one", [("II", "h_b", 0.5)], "bsigma_bounds_II")
P("poor_fit", [("I", "r2", 0.5)], "bsigma_fits_I")
P("rate_dependent", [("II", "half_rate_q", 0.9)], "rate_independent_II")
P("cycle_moduli_differ", [("I", "cycle_G", 2.0)], "probe_moduli_describe_cycles_I")
P("cycle_bulk_differs", [("II", "cycle_K", 0.5)], "probe_moduli_describe_cycles_II")
# Without any critical state in sample II, the same critical state cannot
# be judged: not-run.
P("no_critical_state_not_run", [("II", "e_drift", 0.5)], "same_critical_state", verdict="not-run",
  also=["ctt_critical_state_reached_II"])
# Still softening (q) at the end: no critical state either.
P("softening_at_end_II", [("II", "q_drift", 2.0)], "ctt_critical_state_reached_II",
  also=["ctt_softening_increases_with_strength", "same_critical_state"])
# Apart from the first common p on: no separation point (fails), and the
# comparison of the two samples cannot be made (not-run).
got = P("apart_from_start_I", [("I", "sep", 10e3)], "csr04_separation_I", also=["csr04_separation_later_in_II"])
if got["csr04_separation_later_in_II"][0] != "not-run":
    bad.append(f"apart_from_start_I: csr04_separation_later_in_II not not-run: {got['csr04_separation_later_in_II'][1]}")

# The report's verdict table (claims_table.py) of a perturbed campaign:
# one row per claim, the count line matching the verdicts, a failing claim
# in bold; a file without claims is refused.
table_script = os.path.join(os.path.dirname(os.path.abspath(checker)), "claims_table.py")
perturbed = os.path.join(root, "apart_from_start_I", "claims.txt")
if os.path.exists(perturbed):
    r = subprocess.run([sys.executable, table_script, perturbed], capture_output=True, text=True)
    lines = open(perturbed).read().splitlines()
    claims = [l for l in lines if l.startswith("claim=")]
    n = {v: sum(f" verdict={v} " in l + " " for l in claims) for v in ("holds", "fails", "not-run")}
    rows = [l for l in r.stdout.splitlines() if l.startswith("| `")]
    head = f"{len(claims)} claims: {n['holds']} hold, {n['fails']} fail, {n['not-run']} not run."
    if r.returncode != 0 or len(rows) != len(claims) or not r.stdout.startswith(head) \
            or "| `csr04_separation_I` | **fails** |" not in r.stdout:
        bad.append(f"claims_table.py on {perturbed}: exit {r.returncode}, {len(rows)} rows for "
                   f"{len(claims)} claims, head '{r.stdout.splitlines()[0] if r.stdout else ''}'")
    r = subprocess.run([sys.executable, table_script, os.path.join(root, "baseline", "claims_none.txt")],
                       capture_output=True, text=True)
    if r.returncode == 0:
        bad.append("claims_table.py accepted a missing file")
else:
    bad.append(f"no {perturbed} for the claims_table.py check")

# The seed robustness table (claims_by_seed.py): the baseline's two seeds
# agree on every claim; a campaign of the baseline's seed 1 and the
# apart_from_start_I campaign's seed 2 differs in exactly the claims that
# perturbation turns (csr04_separation_I and csr04_separation_later_in_II).
by_seed = os.path.join(os.path.dirname(os.path.abspath(checker)), "claims_by_seed.py")
r = subprocess.run([sys.executable, by_seed, base], capture_output=True, text=True)
if r.returncode != 0 or not re.match(r"(\d+) of \1 claims have the same verdict in each of the 2 seeds", r.stdout):
    bad.append(f"claims_by_seed.py on the baseline: exit {r.returncode}: {r.stdout[:200]} {r.stderr[:200]}")
mixed = os.path.join(root, "mixed_seeds")
if os.path.exists(os.path.join(root, "apart_from_start_I", "seed_2")):
    shutil.rmtree(mixed, ignore_errors=True)
    os.makedirs(mixed)
    shutil.copytree(os.path.join(base, "seed_1"), os.path.join(mixed, "seed_1"))
    shutil.copytree(os.path.join(root, "apart_from_start_I", "seed_2"), os.path.join(mixed, "seed_2"))
    r = subprocess.run([sys.executable, by_seed, mixed], capture_output=True, text=True)
    rows = sorted(re.findall(r"^\| `(\S+)` \|", r.stdout, re.M))
    if r.returncode != 0 or rows != ["csr04_separation_I", "csr04_separation_later_in_II"]:
        bad.append(f"claims_by_seed.py on mixed seeds: exit {r.returncode}, rows {rows}")
else:
    bad.append("no apart_from_start_I/seed_2 for the claims_by_seed.py check")
r = subprocess.run([sys.executable, by_seed, os.path.join(mixed, "seed_1")], capture_output=True, text=True)
if r.returncode == 0:
    bad.append("claims_by_seed.py accepted a folder without two seed folders")

# The larger RVE against the seeds (rve_size_effect.py): refused without
# a seed_1_n4000 folder; with seed 1 copied as the larger RVE, each of its
# 20 quantities (CTT: 6, CSR 1.0 and 1D: 2, two samples) is seed 1's value,
# so it lies exactly one (population) standard deviation of the two seeds
# from their mean, or on it where they agree. A --series that names no
# case, no file, or a compression as a CTT is refused.
size_script = os.path.join(os.path.dirname(os.path.abspath(checker)), "rve_size_effect.py")
r = subprocess.run([sys.executable, size_script, base], capture_output=True, text=True)
if r.returncode == 0:
    bad.append("rve_size_effect.py accepted a campaign without seed_1_n4000")
sized = os.path.join(root, "size_effect")
shutil.rmtree(sized, ignore_errors=True)
os.makedirs(sized)
for name in ("seed_1", "seed_2"):
    shutil.copytree(os.path.join(base, name), os.path.join(sized, name))
shutil.copytree(os.path.join(base, "seed_1"), os.path.join(sized, "seed_1_n4000"))
r = subprocess.run([sys.executable, size_script, sized], capture_output=True, text=True)
zs = [float(line.rsplit("|", 2)[1]) for line in r.stdout.splitlines()
      if line.startswith("| I |") or line.startswith("| II |")]
if r.returncode != 0 or len(zs) != 20 or any(abs(abs(z) - 1) > 0.05 and abs(z) > 0.05 for z in zs):
    bad.append(f"rve_size_effect.py on seed 1 as the larger RVE: exit {r.returncode}, "
               f"{len(zs)} rows, z = {zs}")
# --series with seed 2's CTT of sample I: the value column is that file's
# own peak q, peak strain (from the end of the stage before the shearing)
# and e at the peak, computed here from the series; the seeds differ in e,
# so seed 1's file in its place fails.
sys.path.insert(0, os.path.dirname(os.path.abspath(checker)))
from series_io import read_series  # noqa: E402
one = os.path.join(base, "seed_2", "I_ctt_100000", "series.tsv")
s2 = read_series(one)
shear = s2["stage"] == s2["stage"].max()
k = int(np.argmax(np.where(shear, s2["q"], -np.inf)))
first = int(np.nonzero(shear)[0][0])
want = {"peak q [kPa]": s2["q"][k] / 1e3,
        "axial strain at the peak [%]": 100 * (s2["epsilon_1"][k] - s2["epsilon_1"][first - 1]),
        "e at the peak": s2["void_ratio"][k]}
r = subprocess.run([sys.executable, size_script, base, "--series", "I_ctt_100000=" + one,
                    "--label", "one series"], capture_output=True, text=True)
cells = {line.split("|")[3].strip(): float(line.split("|")[5]) for line in r.stdout.splitlines()
         if line.startswith("| I |")}
if r.returncode != 0 or len(cells) != 6 or "| one series |" not in r.stdout \
        or any(abs(cells.get(name, math.nan) - v) > 1e-3 * abs(v) for name, v in want.items()):
    bad.append(f"rve_size_effect.py --series on seed 2's CTT: exit {r.returncode}, "
               f"cells {cells}, want {want}")
for spec in ("I_ctt=" + one, "I_ctt_100000=" + os.path.join(root, "no_such.tsv"),
             "I_ctt_100000=" + os.path.join(base, "seed_1", "I_1d", "series.tsv")):
    r = subprocess.run([sys.executable, size_script, base, "--series", spec],
                       capture_output=True, text=True)
    if r.returncode == 0 or "--series" not in r.stderr:
        bad.append(f"rve_size_effect.py accepted --series '{spec}'")

# The critical-state windows of one CTT (critical_state_windows.py): the
# baseline's CTT is at a critical state over its last 3 %, the
# softening_at_end_II campaign's CTT of sample II is not (its q still falls
# by more than 5 %); a window beyond the run is left out; an unreadable file
# is refused.
cs_script = os.path.join(os.path.dirname(os.path.abspath(checker)), "critical_state_windows.py")
for folder, sample, verdict in ((base, "I", "yes"), (os.path.join(root, "softening_at_end_II"), "II", "no")):
    series = os.path.join(folder, "seed_1", f"{sample}_ctt_100000", "series.tsv")
    r = subprocess.run([sys.executable, cs_script, series], capture_output=True, text=True)
    rows = [line for line in r.stdout.splitlines() if line.startswith("| 20 % |")]
    if r.returncode != 0 or len(rows) != 1 or not rows[0].endswith(f"| {verdict} |") \
            or "| 25 % |" in r.stdout:
        bad.append(f"critical_state_windows.py on {series}: exit {r.returncode}: {r.stdout[-300:]}")
r = subprocess.run([sys.executable, cs_script, os.path.join(root, "no_such.tsv")], capture_output=True, text=True)
if r.returncode == 0:
    bad.append("critical_state_windows.py accepted a missing series")
# --against: the baseline's two samples at the same critical state; the
# critical_state_differs campaign's at another q; against a sample II still
# softening, no verdict; a missing second series refused.
for campaign, other, verdict in (("baseline", "baseline", "| yes |"),
                                 ("critical_state_differs", "critical_state_differs", "| no |"),
                                 ("baseline", "softening_at_end_II", "| (not both at a critical state) |")):
    mine = os.path.join(root, campaign, "seed_1", "I_ctt_100000", "series.tsv")
    theirs = os.path.join(root, other, "seed_1", "II_ctt_100000", "series.tsv")
    r = subprocess.run([sys.executable, cs_script, mine, "--against", theirs],
                       capture_output=True, text=True)
    rows = [line for line in r.stdout.splitlines() if line.startswith("| 20 % |")]
    if r.returncode != 0 or len(rows) != 1 or not rows[0].endswith(verdict):
        bad.append(f"critical_state_windows.py --against ({campaign}, {other}): exit "
                   f"{r.returncode}: {r.stdout[-300:]}")
r = subprocess.run([sys.executable, cs_script, os.path.join(base, "seed_1", "I_ctt_100000", "series.tsv"),
                    "--against", os.path.join(root, "no_such.tsv")], capture_output=True, text=True)
if r.returncode == 0 or "no_such.tsv" not in r.stderr:
    bad.append("critical_state_windows.py --against accepted a missing series")

# The figures of the campaign (Debian's matplotlib): nine PNGs (Figs. 4-12).
try:
    import matplotlib  # noqa: F401
    plot = os.path.join(os.path.dirname(os.path.abspath(checker)), "plot_paper_figures.py")
    figures = os.path.join(root, "figures")
    rc = subprocess.run([sys.executable, plot, base, figures]).returncode
    pngs = [f for f in os.listdir(figures) if f.endswith(".png") and os.path.getsize(os.path.join(figures, f))] \
        if os.path.isdir(figures) else []
    if rc != 0 or len(pngs) != 9:
        bad.append(f"plot_paper_figures.py: exit {rc}, {len(pngs)} PNGs (9 expected)")
except ImportError:
    print("matplotlib missing: plot_paper_figures.py not checked")

if bad:
    print("\n".join(bad))
    sys.exit(1)
print("PAPER_CLAIMS_SYNTHETIC_OK")

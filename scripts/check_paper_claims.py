#!/usr/bin/python3
"""Decide each claim of the paper (He, Li & Rui 2024) on a campaign of
scripts/paper_campaign.py, one line per claim:

    claim=<id> verdict=<holds|fails|not-run> <numbers> seeds=<n> (<rule>)

Every number is the mean over the seeds of the campaign (folders seed_<k>
of the campaign directory; seed_1_n<N>, the larger RVEs, is read by the
report, not here), with its seed-to-seed standard deviation after '+-'
(population deviation, ddof = 0; with one seed it is 0, so a rule "by more
than 2 standard deviations" reduces to "> 0" and the line says seeds=1). A
claim is decided on those means, by the rule printed on its line; the rules
and their thresholds are those of docs/paper_reproduction.md (taken from
the paper's words where it gives numbers, otherwise stated there before the
campaign ran, never tuned to the outcome). 'not-run': the runs a claim needs
are missing, or what it presupposes (a critical state, some degradation) is
not there. Deviations are findings to report, not to tune away. Lines
starting 'report=' carry numbers that decide nothing (binned spreads).

Usage: /usr/bin/python3 scripts/check_paper_claims.py <campaign dir>
"""
import glob
import math
import os
import re
import sys

import numpy as np

from series_io import read_array, read_series

# Thresholds (docs/paper_reproduction.md, "The claims and their rules").
E_COINCIDE = 0.02        # |de| of "fairly coincident" compression curves
SEPARATION_FACTOR = 2.0  # "approximately" p: within a factor 2 (our levels are sqrt(2) apart)
PAPER_SEPARATION = {"I": 65e3, "II": 400e3}  # Pa, mean stress (section 3.2)
YIELD_RATIO = 3.0        # "obvious" structural yield: post/pre compression index
B_STARTED = 0.05         # degradation has started
B_NEAR_ZERO = 0.02       # "almost zero"
B_ONE = 0.9              # "until they reach 1.0"
B_NEAR = 0.05            # B_0 "near or higher than" B_N
THROUGHOUT = 0.9         # share of compression states for "throughout"
CS_WINDOW = 0.03         # last 3 % of axial strain for a critical state
CS_DQ, CS_DE = 0.05, 0.005   # q and e "constant" over that window
SAME_DQ, SAME_DE = 0.10, 0.02  # "almost the same" critical state
RANK_RISE = 0.9          # Spearman rank correlation of a trend over 5 levels
BSIGMA_BOUNDS = (-0.02, 1.02)
BSIGMA_INSIDE = 0.99
ULTIMATE = (0.9, 1.1)    # 1/h_b, the ultimate value of B_sigma
FIT_R2 = 0.9             # "effectively fitted"
RATE_DQ, RATE_DB = 0.05, 0.05  # half the rate changes nothing beyond these
MODULI_RATIO = (0.8, 1.25)     # cycle moduli against the once-probed ones

CTT = (25e3, 50e3, 100e3, 200e3, 400e3)
TTT_B = ("0", "0.5", "1")
COMPRESSION = ("1d", "csr_1.0", "csr_0.7", "csr_0.4")
SAMPLES = ("I", "II")


def state_difference(q_a, e_a, q_b, e_b):
    """Two states' relative q difference (over their mean q) and their void
    ratios' difference, as claim same_critical_state compares them."""
    return abs(q_a - q_b) / (0.5 * (q_a + q_b)), abs(e_a - e_b)


# ---------------------------------------------------------------- reading

def seed_folders(root):
    """The campaign's seed folders seed_<k>, sorted; not seed_1_n<N> (the
    larger RVEs)."""
    return [d for d in sorted(glob.glob(os.path.join(root, "seed_*")))
            if os.path.isdir(d) and not re.search(r"_n\d+$", d)]


def load_campaign(root):
    """seed folder -> sample -> case -> series; the analyses beside them."""
    seeds = {}
    for d in seed_folders(root):
        data = {"series": {s: {} for s in SAMPLES}, "analysis": {}}
        for sd in glob.glob(os.path.join(d, "*_*")):
            name = os.path.basename(sd)
            sample, _, case = name.partition("_")
            path = os.path.join(sd, "series.tsv")
            if sample in SAMPLES and os.path.exists(path):
                data["series"][sample][case] = read_series(path) | {"_path": path}
        for kind in ("analysis", "prediction", "prediction_axial"):
            for s in SAMPLES:
                path = os.path.join(d, f"{kind}_{s}", "analysis.txt")
                if os.path.exists(path):
                    data["analysis"][(kind, s)] = parse_analysis(path)
        seeds[os.path.basename(d)] = data
    return seeds


def parse_analysis(path):
    out = {"_dir": os.path.dirname(path)}
    for line in open(path):
        if "=" in line and not line.startswith("#"):
            k, v = line.split("=", 1)
            out[k.strip()] = v.strip()
    return out


def probe_moduli(path):
    """K and G of the once-probed unload-reload moduli (series header)."""
    for line in open(path):
        m = re.search(r"probe moduli K = ([-+.\deE]+) Pa, G = ([-+.\deE]+) Pa", line)
        if m:
            return float(m.group(1)), float(m.group(2))
        if not line.startswith("#"):
            break
    return None


def ctt_name(s3):
    return f"ctt_{s3:g}"


def stage_ends(s):
    """Rows at the end of each stage > 0 (equilibrium states)."""
    st = s["stage"]
    idx = [i for i in range(len(st) - 1) if st[i + 1] != st[i]] + [len(st) - 1]
    return np.array([i for i in idx if st[i] > 0], dtype=int)


def shearing(s):
    """Rows of the last stage (the shearing of a CTT or TTT)."""
    return s["stage"] == s["stage"].max()


def compression_curve(s):
    e = stage_ends(s)
    return {k: s[k][e] for k in ("p", "void_ratio", "B_N", "B_0", "epsilon_d_p")}


def e_at(curve, p):
    return np.interp(np.log(p), np.log(curve["p"]), curve["void_ratio"])


def common_p(a, b, n=200):
    lo, hi = max(a["p"].min(), b["p"].min()), min(a["p"].max(), b["p"].max())
    return np.geomspace(lo, hi, n) if hi > lo else None


def mean_on_common_strain(paths, var, n=100):
    """Mean of var over a grid of eps_d^p common to all paths (each path's
    points sorted by eps_d^p), or None without a common range."""
    lo = max(p["epsilon_d_p"].min() for p in paths)
    hi = min(p["epsilon_d_p"].max() for p in paths)
    if not hi > lo:
        return None
    grid = np.linspace(lo, hi, n)
    out = []
    for p in paths:
        order = np.argsort(p["epsilon_d_p"], kind="stable")
        out.append(float(np.mean(np.interp(grid, p["epsilon_d_p"][order], p[var][order]))))
    return out


def shear_part(s):
    m = shearing(s)
    return {k: s[k][m] for k in ("epsilon_1", "epsilon_d_p", "q", "void_ratio", "B_N", "B_0")}


def cs_window(v, end=None):
    """The critical-state changes of a shearing @p v (shear_part) over the
    CS_WINDOW of axial strain ending at @p end (default: its last row):
    (dq/q, de, rows), dq and de from linear fits over the window; None with
    fewer than 3 rows in it."""
    eps = v["epsilon_1"]
    end = eps[-1] if end is None else end
    w = (eps >= end - CS_WINDOW) & (eps <= end)
    if w.sum() < 3:
        return None
    x = eps[w]
    dq = np.polyfit(x, v["q"][w], 1)[0] * CS_WINDOW / np.mean(v["q"][w])
    de = np.polyfit(x, v["void_ratio"][w], 1)[0] * CS_WINDOW
    return dq, de, w


def spearman(x, y):
    rx, ry = np.argsort(np.argsort(x)), np.argsort(np.argsort(y))
    return float(np.corrcoef(rx, ry)[0, 1]) if np.std(rx) > 0 and np.std(ry) > 0 else 0.0


def min_step(values, increasing=True, relative=False):
    v = np.asarray(values, dtype=float)
    d = np.diff(v) if increasing else -np.diff(v)
    if relative:
        d = d / np.abs(v[:-1])
    return float(d.min())


def bilinear_ratio(curve):
    """Post-yield over pre-yield compression index -de/dlog10 p of the best
    two-segment fit (the break at a measured level) to e against log10 p."""
    x, y = np.log10(curve["p"]), curve["void_ratio"]
    best = None
    for k in range(2, len(x) - 2):
        a = np.polyfit(x[:k + 1], y[:k + 1], 1)
        b = np.polyfit(x[k:], y[k:], 1)
        r = (np.sum((np.polyval(a, x[:k + 1]) - y[:k + 1]) ** 2) +
             np.sum((np.polyval(b, x[k:]) - y[k:]) ** 2))
        if best is None or r < best[0]:
            best = (r, -a[0], -b[0])
    if best is None:
        return None
    return min(best[2] / max(best[1], 1e-12), 1e3)


# ---------------------------------------------------------------- verdicts
def fmt(values):
    v = np.asarray(values, dtype=float)
    return f"{np.mean(v):.4g}+-{np.std(v):.2g}" if len(v) > 1 else f"{v[0]:.4g}"


def decide(claim, per_seed, rule, text):
    """per_seed: list of metric dicts (None where a seed lacks the runs);
    rule(means) -> bool; text: the rule as printed."""
    have = [m for m in per_seed if m is not None]
    if not have:
        print(f"claim={claim} verdict=not-run missing runs ({text})")
        return
    skip = [m.get("_not_run") for m in have if m.get("_not_run")]
    if skip and len(skip) == len(have):
        print(f"claim={claim} verdict=not-run {skip[0]} seeds={len(have)} ({text})")
        return
    have = [m for m in have if not m.get("_not_run")]
    # The metrics every seed has (a seed may lack one, e.g. a failed run).
    keys = [k for k in have[0] if not k.startswith("_") and all(k in m for m in have)]
    means = {k: float(np.mean([m[k] for m in have])) for k in keys}
    stds = {k: float(np.std([m[k] for m in have])) for k in keys}
    means.update({f"std_{k}": v for k, v in stds.items()})
    ok = rule(means)
    nums = " ".join(f"{k}={fmt([m[k] for m in have])}" for k in keys)
    print(f"claim={claim} verdict={'holds' if ok else 'fails'} {nums} seeds={len(have)} ({text})")


def per_seed(seeds, fn):
    """fn of every seed; None where a seed lacks a run (or its numbers)."""
    out = []
    for data in seeds.values():
        try:
            out.append(fn(data))
        except (KeyError, TypeError, ValueError, IndexError):
            out.append(None)
    return out


def both_samples(per_seed_I, per_seed_II, fn):
    """Per seed, fn(metrics of I, metrics of II) for a claim that compares
    the samples: None where a seed lacks either, the not-run reason of
    either where one is not-run."""
    out = []
    for a, b in zip(per_seed_I, per_seed_II):
        if a is None or b is None:
            out.append(None)
        elif a.get("_not_run") or b.get("_not_run"):
            out.append({"_not_run": a.get("_not_run") or b.get("_not_run")})
        else:
            out.append(fn(a, b))
    return out


# ---------------------------------------------------------------- claims
def compression_claims(seeds):
    def curves(d, s, names=COMPRESSION):
        return {n: compression_curve(d["series"][s][n]) for n in names}

    coincident = ("1d", "csr_1.0", "csr_0.7")
    ratio = {}
    for s in SAMPLES:
        def yield_ratio(d, s=s):
            c = curves(d, s, coincident)
            r = [bilinear_ratio(v) for v in c.values()]
            r = [x for x in r if x is not None]
            return {"post_over_pre": float(np.mean(r))} if r else None
        ratio[s] = per_seed(seeds, yield_ratio)
    decide("structural_yield_I", ratio["I"], lambda m: m["post_over_pre"] >= YIELD_RATIO,
           f"post/pre-yield compression index of 1D, CSR 1.0, 0.7 >= {YIELD_RATIO:g}")
    both = both_samples(ratio["I"], ratio["II"],
                        lambda a, b: {"I": a["post_over_pre"], "II": b["post_over_pre"]})
    decide("gradual_yield_II", both, lambda m: m["II"] < m["I"],
           "post/pre-yield index of II below that of I")

    for s in SAMPLES:
        def coincide(d, s=s):
            c = curves(d, s, coincident)
            worst = 0.0
            for i, a in enumerate(coincident):
                for b in coincident[i + 1:]:
                    grid = common_p(c[a], c[b])
                    if grid is not None:
                        worst = max(worst, float(np.max(np.abs(e_at(c[a], grid) - e_at(c[b], grid)))))
            return {"max_de": worst}
        decide(f"compression_curves_coincide_{s}", per_seed(seeds, coincide),
               lambda m: m["max_de"] <= E_COINCIDE,
               f"1D, CSR 1.0 and 0.7: max |de| at equal p <= {E_COINCIDE:g}")

    sep = {}
    for s in SAMPLES:
        def separation(d, s=s):
            c = curves(d, s, ("csr_1.0", "csr_0.4"))
            grid = common_p(c["csr_1.0"], c["csr_0.4"])
            if grid is None:
                return {"_not_run": "no common p range"}
            de = np.abs(e_at(c["csr_1.0"], grid) - e_at(c["csr_0.4"], grid))
            hit = np.nonzero(de > E_COINCIDE)[0]
            if not len(hit):
                return {"p_sep": math.inf, "p_max": float(grid[-1])}
            if hit[0] == 0:
                # Apart from the first common p on: no separation point.
                return {"p_sep": float(grid[0]), "p_max": float(grid[-1]), "_from_start": True}
            return {"p_sep": float(grid[hit[0]]), "p_max": float(grid[-1])}
        sep[s] = per_seed(seeds, separation)
        for m in sep[s]:
            if m is not None and not m.get("_not_run"):
                m["from_start"] = 1.0 if m.get("_from_start") else 0.0
        paper = PAPER_SEPARATION[s]
        decide(f"csr04_separation_{s}", sep[s],
               lambda m, paper=paper: math.isfinite(m["p_sep"]) and m["from_start"] == 0 and
               abs(math.log(m["p_sep"] / paper)) <= math.log(SEPARATION_FACTOR),
               f"CSR 0.4 leaves CSR 1.0 (|de| > {E_COINCIDE:g}) at p within x{SEPARATION_FACTOR:g} "
               f"of the paper's {paper:g} Pa; p_sep=inf: not up to p_max; from_start=1: apart "
               "from the first common p, no separation point")
    pair = both_samples(
        sep["I"], sep["II"],
        lambda a, b: {"_not_run": "a sample's CSR 0.4 is apart from CSR 1.0 from the first common p on"}
        if a.get("_from_start") or b.get("_from_start") else
        {"p_sep_I": a["p_sep"], "p_sep_II": b["p_sep"], "p_max_II": b["p_max"]})
    decide("csr04_separation_later_in_II", pair,
           lambda m: math.isfinite(m["p_sep_I"]) and m["p_sep_II"] > m["p_sep_I"],
           "II separates at a higher p than I (or not up to its p_max)")

    thresholds = {}
    for s in SAMPLES:
        def to_one(d, s=s):
            c = curves(d, s)
            return {"min_final_B_N": min(float(v["B_N"][-1]) for v in c.values()),
                    "min_final_B_0": min(float(v["B_0"][-1]) for v in c.values())}
        decide(f"compression_B_to_one_{s}", per_seed(seeds, to_one),
               lambda m: m["min_final_B_N"] >= B_ONE and m["min_final_B_0"] >= B_ONE,
               f"B_N and B_0 >= {B_ONE:g} at the last level of every compression")

        def decreasing_rate(d, s=s):
            c = curves(d, s)
            good = total = 0
            for v in c.values():
                for var in ("B_N", "B_0"):
                    m = v[var] >= B_STARTED
                    eps, b = v["epsilon_d_p"][m], v[var][m]
                    if len(eps) < 3 or eps.max() <= eps.min():
                        continue
                    order = np.argsort(eps, kind="stable")
                    eps, b = eps[order], b[order]
                    mid = 0.5 * (eps[0] + eps[-1])
                    bm = np.interp(mid, eps, b)
                    early = (bm - b[0]) / (mid - eps[0])
                    late = (b[-1] - bm) / (eps[-1] - mid)
                    total += 1
                    good += late < early
            if total == 0:
                return {"_not_run": f"no compression reached B >= {B_STARTED:g}"}
            return {"share_decreasing": good / total, "paths": total}
        decide(f"compression_B_decreasing_rate_{s}", per_seed(seeds, decreasing_rate),
               lambda m: m["share_decreasing"] >= 1.0 - 1e-9,
               "every compression's B_N and B_0 (from B >= 0.05) rise slower over the second half of their eps_d^p")

        def threshold(d, s=s):
            c = curves(d, s)
            t = []
            for v in c.values():
                hit = np.nonzero(v["B_N"] >= B_STARTED)[0]
                # A path degraded from its first state on shows no threshold.
                if len(hit) and hit[0] > 0:
                    t.append(float(v["epsilon_d_p"][hit[0]]))
            return ({"eps_threshold": float(np.mean(t))} if t else
                    {"_not_run": "no compression crosses B_N = 0.05 after its first level"})
        thresholds[s] = per_seed(seeds, threshold)

        def falls_with_csr(d, s=s):
            c = curves(d, s, ("csr_0.4", "csr_0.7", "csr_1.0"))
            steps, ranges = [], []
            for var in ("B_N", "B_0"):
                means = mean_on_common_strain(list(c.values()), var)
                if means is None:
                    return {"_not_run": "no common eps_d^p range"}
                steps.append(min_step(means, increasing=False))
                ranges.append(means[0] - means[-1])
            return {"min_step": min(steps), "B_04_minus_B_10": float(np.mean(ranges))}
        thresholds[s + "_csr"] = per_seed(seeds, falls_with_csr)
        decide(f"compression_B_falls_with_csr_{s}", thresholds[s + "_csr"],
               lambda m: m["min_step"] > 0,
               "mean B_N and B_0 at equal eps_d^p: CSR 0.4 > 0.7 > 1.0")

        def below(d, s=s):
            names = ("1d", "csr_1.0", "csr_0.7") + (("csr_0.4",) if s == "II" else ())
            c = curves(d, s, names)
            below = total = 0
            for v in c.values():
                m = (v["B_N"] >= B_STARTED) & (v["B_N"] <= 1 - B_STARTED)
                total += int(m.sum())
                below += int((v["B_0"][m] < v["B_N"][m]).sum())
            if total == 0:
                return {"_not_run": "no compression state with 0.05 <= B_N <= 0.95"}
            return {"share_B0_below": below / total, "states": total}
        decide(f"compression_B0_below_BN_{s}", per_seed(seeds, below),
               lambda m: m["share_B0_below"] >= THROUGHOUT,
               f"B_0 < B_N in >= {THROUGHOUT:g} of the equilibrium states with 0.05 <= B_N <= 0.95 "
               "(1D, CSR 1.0, 0.7" + (", 0.4)" if s == "II" else "; CSR 0.4 is the paper's exception)"))
    pair = both_samples(thresholds["I"], thresholds["II"],
                        lambda a, b: {"eps_I": a["eps_threshold"], "eps_II": b["eps_threshold"]})
    decide("compression_threshold_strain_larger_in_II", pair, lambda m: m["eps_II"] > m["eps_I"],
           "eps_d^p where B_N first reaches 0.05, mean over the compressions: II > I")
    pair = both_samples(thresholds["I_csr"], thresholds["II_csr"],
                        lambda a, b: {"I": a["B_04_minus_B_10"], "II": b["B_04_minus_B_10"]})
    decide("csr_effect_larger_in_II", pair, lambda m: m["II"] > m["I"],
           "mean B(CSR 0.4) - B(CSR 1.0) at equal eps_d^p: II > I")

    def exception(d):
        v = compression_curve(d["series"]["I"]["csr_0.4"])
        m = (v["B_N"] >= B_STARTED) & (v["B_N"] <= 1 - B_STARTED)
        if not m.any():
            return {"_not_run": "no state with 0.05 <= B_N <= 0.95"}
        return {"share_B0_below": float(np.mean(v["B_0"][m] < v["B_N"][m]))}
    decide("compression_csr04_exception_I", per_seed(seeds, exception),
           lambda m: m["share_B0_below"] < THROUGHOUT,
           f"sample I, CSR 0.4: B_0 < B_N in < {THROUGHOUT:g} of its states (the paper's exception)")


def shear_claims(seeds):
    ctt = lambda d, s: [shear_part(d["series"][s][ctt_name(p)]) for p in CTT]
    ttt = lambda d, s: [shear_part(d["series"][s][f"ttt_b{b}"]) for b in TTT_B]
    soft = lambda v: float((v["q"].max() - v["q"][-1]) / v["q"].max())
    dil = lambda v: float(v["void_ratio"][-1] - v["void_ratio"].min())

    for s in SAMPLES:
        def trend(d, s=s):
            c = ctt(d, s)
            return {"min_rise_q_peak": min_step([v["q"].max() for v in c], relative=True),
                    "min_fall_e_end": min_step([v["void_ratio"][-1] for v in c], increasing=False)}
        decide(f"ctt_sigma3_trend_{s}", per_seed(seeds, trend),
               lambda m: m["min_rise_q_peak"] > 0 and m["min_fall_e_end"] > 0,
               "peak q rises and final e falls with sigma_3 (every step)")
    for name, fn, what in (("softening", soft, "(q_peak - q_end)/q_peak"),
                           ("dilation", dil, "e_end - e_min")):
        for test, paths in (("ctt", ctt), ("ttt", ttt)):
            def metric(d, fn=fn, paths=paths):
                return {s: float(np.mean([fn(v) for v in paths(d, s)])) for s in SAMPLES}
            decide(f"{test}_{name}_increases_with_strength", per_seed(seeds, metric),
                   lambda m: m["II"] > m["I"], f"mean {what} over the {test.upper()}s: II > I")

    cs = {}
    for s in SAMPLES:
        def at_cs(d, s=s):
            out = []
            for v in ctt(d, s):
                changes = cs_window(v)
                if changes is None:
                    out.append(None)
                    continue
                dq, de, w = changes
                out.append((abs(dq) <= CS_DQ and abs(de) <= CS_DE,
                            float(np.mean(v["q"][w])), float(np.mean(v["void_ratio"][w]))))
            return out
        cs[s] = per_seed(seeds, at_cs)
        decide(f"ctt_critical_state_reached_{s}",
               [None if c is None else {"share_at_cs": float(np.mean([bool(x and x[0]) for x in c]))}
                for c in cs[s]],
               lambda m: m["share_at_cs"] >= 1.0 - 1e-9,
               f"every CTT: |dq|/q <= {CS_DQ:g} and |de| <= {CS_DE:g} over its last {CS_WINDOW:g} of axial strain")
    same = []
    for a, b in zip(cs["I"], cs["II"]):
        if a is None or b is None:
            same.append(None)
            continue
        both = [(x, y) for x, y in zip(a, b) if x and y and x[0] and y[0]]
        if not both:
            same.append({"_not_run": "no sigma_3 at which both samples reach a critical state"})
            continue
        differences = [state_difference(x[1], x[2], y[1], y[2]) for x, y in both]
        same.append({"max_dq": max(dq for dq, _ in differences),
                     "max_de": max(de for _, de in differences), "pressures": len(both)})
    decide("same_critical_state", same, lambda m: m["max_dq"] <= SAME_DQ and m["max_de"] <= SAME_DE,
           f"at every sigma_3 where both are at a critical state: |q_I - q_II|/q <= {SAME_DQ:g}, "
           f"|e_I - e_II| <= {SAME_DE:g}")

    def initial_I(d):
        start = {p: float(shear_part(d["series"]["I"][ctt_name(p)])["B_N"][0]) for p in CTT}
        eps = {p: float(shear_part(d["series"]["I"][ctt_name(p)])["epsilon_d_p"][0]) for p in CTT}
        return {"min_B_N_above_50kPa": min(v for p, v in start.items() if p > 50e3),
                "max_B_N_up_to_50kPa": max(v for p, v in start.items() if p <= 50e3),
                "min_eps_d_p_above_50kPa": min(v for p, v in eps.items() if p > 50e3)}
    decide("ctt_initial_degradation_I", per_seed(seeds, initial_I),
           lambda m: m["min_B_N_above_50kPa"] >= B_STARTED and m["max_B_N_up_to_50kPa"] < B_STARTED,
           f"sample I at the start of shearing: B_N >= {B_STARTED:g} for sigma_3 > 50 kPa, below it up to 50 kPa")

    def initial_II(d):
        return {"max_B_N": max(float(shear_part(d["series"]["II"][ctt_name(p)])["B_N"][0]) for p in CTT)}
    decide("ctt_initial_degradation_II", per_seed(seeds, initial_II),
           lambda m: m["max_B_N"] < B_NEAR_ZERO,
           f"sample II at the start of shearing: B_N < {B_NEAR_ZERO:g} at every sigma_3")

    effect = {}
    for test, paths, levels in (("ctt", ctt, CTT), ("ttt", ttt, [float(b) for b in TTT_B])):
        for s in SAMPLES:
            def b_effect(d, s=s, paths=paths, levels=levels):
                rho, spread = [], []
                for var in ("B_N", "B_0"):
                    means = mean_on_common_strain(paths(d, s), var)
                    if means is None:
                        return {"_not_run": "no common eps_d^p range"}
                    rho.append(spearman(levels, means))
                    spread.append(max(means) - min(means))
                return {"rank_correlation": float(np.mean(rho)), "spread": float(np.mean(spread))}
            effect[(test, s)] = per_seed(seeds, b_effect)
    decide("ctt_B_rises_with_sigma3_II", effect[("ctt", "II")], lambda m: m["rank_correlation"] >= RANK_RISE - 1e-9,
           f"sample II: rank correlation of sigma_3 and mean B (B_N, B_0) at equal eps_d^p >= {RANK_RISE:g}")
    decide("ttt_B_falls_with_b_II", effect[("ttt", "II")], lambda m: m["rank_correlation"] <= -RANK_RISE + 1e-9,
           f"sample II: rank correlation of b and mean B at equal eps_d^p <= -{RANK_RISE:g}")
    for test, what in (("ctt", "sigma_3"), ("ttt", "b")):
        pair = both_samples(effect[(test, "I")], effect[(test, "II")],
                            lambda a, b: {"spread_I": a["spread"], "spread_II": b["spread"]})
        decide(f"{test}_{'sigma3' if test == 'ctt' else 'b'}_effect_weaker_in_I", pair,
               lambda m: m["spread_I"] < m["spread_II"],
               f"spread of mean B at equal eps_d^p across {what}: I < II")

    for s in SAMPLES:
        def ttt_trend(d, s=s):
            t = ttt(d, s)
            return {"min_fall_q_peak": min_step([v["q"].max() for v in t], increasing=False, relative=True),
                    "min_rise_e_end": min_step([v["void_ratio"][-1] for v in t])}
        decide(f"ttt_b_trend_{s}", per_seed(seeds, ttt_trend),
               lambda m: m["min_fall_q_peak"] > 0 and m["min_rise_e_end"] > 0,
               "peak q falls and final e rises with b (every step)")

        def midway(d, s=s):
            below = total = 0
            for v in ctt(d, s) + ttt(d, s):
                mid = 0.5 * (v["B_N"][0] + v["B_N"][-1])
                if v["B_N"][-1] - v["B_N"][0] < 2 * B_STARTED:
                    continue
                k = int(np.argmax(v["B_N"] >= mid))
                total += 1
                below += bool(v["B_0"][k] < v["B_N"][k])
            if total == 0:
                return {"_not_run": "no shearing degraded by >= 0.1 in B_N"}
            return {"share_B0_below_midway": below / total, "paths": total}
        decide(f"shearing_B0_below_BN_midway_{s}", per_seed(seeds, midway),
               lambda m: m["share_B0_below_midway"] >= 1.0 - 1e-9,
               "every CTT and TTT: B_0 < B_N where B_N is halfway between its start and end values")

        def at_end(d, s=s):
            v = ctt(d, s) + ttt(d, s)
            return {"min_B0_minus_BN_end": min(float(x["B_0"][-1] - x["B_N"][-1]) for x in v)}
        decide(f"shearing_B0_reaches_BN_{s}", per_seed(seeds, at_end),
               lambda m: m["min_B0_minus_BN_end"] >= -B_NEAR,
               f"every CTT and TTT at its end: B_0 >= B_N - {B_NEAR:g}")

        def to_one(d, s=s):
            v = ctt(d, s) + ttt(d, s)
            return {"min_final_B_N": min(float(x["B_N"][-1]) for x in v),
                    "min_final_B_0": min(float(x["B_0"][-1]) for x in v)}
        decide(f"shearing_B_to_one_{s}", per_seed(seeds, to_one),
               lambda m: m["min_final_B_N"] >= B_ONE and m["min_final_B_0"] >= B_ONE,
               f"every CTT and TTT ends with B_N and B_0 >= {B_ONE:g}")


def bsigma_claims(seeds):
    for kind, claim in (("prediction", "bsigma_collapse"), ("prediction_axial", "bsigma_collapse_axial_B0")):
        for s in SAMPLES:
            def collapse(d, s=s, kind=kind):
                a = d["analysis"][(kind, s)]
                es, e0 = float(a["predict_rms_B_sigma"]), float(a["predict_rms_B_0"])
                return {"rms_B_sigma": es, "rms_B_0": e0, "gain": e0 - es}
            decide(f"{claim}_{s}", per_seed(seeds, collapse),
                   lambda m: m["gain"] > 0 and m["gain"] > 2 * m["std_gain"],
                   "eq. 28 fitted to 1D + CTT predicts CSR 1.0, 0.4 and TTT: RMS error of B_sigma below "
                   "that of B_0 by more than 2 seed standard deviations"
                   + ("" if kind == "prediction" else " (B_0 from the axial components)"))
    for s in SAMPLES:
        def bounds(d, s=s):
            a = d["analysis"][("analysis", s)]
            vals = []
            for f in glob.glob(os.path.join(a["_dir"], "*_bsigma.tsv")):
                t = read_array(f)
                if t.size:
                    vals.append(t[:, 4])
            v = np.concatenate(vals) if vals else np.array([])
            if not v.size:
                return {"_not_run": "no B_sigma tables"}
            inside = np.mean((v >= BSIGMA_BOUNDS[0]) & (v <= BSIGMA_BOUNDS[1]))
            return {"share_in_0_1": float(inside), "max_B_sigma": float(v.max()),
                    "ultimate_1_over_h_b": 1.0 / float(a["eq29_h_b"])}
        decide(f"bsigma_bounds_{s}", per_seed(seeds, bounds),
               lambda m: m["share_in_0_1"] >= BSIGMA_INSIDE and ULTIMATE[0] <= m["ultimate_1_over_h_b"] <= ULTIMATE[1],
               f"B_sigma within [0, 1] (+-0.02) in >= {BSIGMA_INSIDE:g} of all rows and eq. 29's 1/h_b in "
               f"[{ULTIMATE[0]:g}, {ULTIMATE[1]:g}]")

        def fits(d, s=s):
            a = d["analysis"][("analysis", s)]
            return {"eq28_R2": float(a["eq28_r_squared"]), "eq29_R2": float(a["eq29_r_squared"])}
        decide(f"bsigma_fits_{s}", per_seed(seeds, fits),
               lambda m: m["eq28_R2"] >= FIT_R2 and m["eq29_R2"] >= FIT_R2,
               f"eq. 28 and eq. 29 fitted to all paths' B_sigma with R^2 >= {FIT_R2:g}")

        # Relative spread across paths per log-spaced bin of eps_d^p, over
        # the shearing rows of the CTTs and TTTs and all compression rows.
        def binned(d, s=s):
            a = d["analysis"][("analysis", s)]
            tables = []
            for f in sorted(glob.glob(os.path.join(a["_dir"], "*_bsigma.tsv"))):
                t = read_array(f)
                if t.shape[0] == 0 or t.shape[1] < 6:
                    continue
                if re.search(r"_(ctt|ttt)_", os.path.basename(f)):
                    t = t[t[:, 5] == t[:, 5].max()]
                tables.append(t[t[:, 0] > 0])
            return tables
        for data in seeds.values():
            try:
                tables = binned(data)
            except KeyError:
                continue
            eps = np.concatenate([t[:, 0] for t in tables]) if tables else np.array([])
            if eps.size == 0:
                continue
            edges = np.geomspace(max(eps.min(), 1e-5), eps.max() * 1.0001, 9)
            cells = {3: [], 4: []}
            for lo, hi in zip(edges, edges[1:]):
                for col in cells:
                    m = [t[(t[:, 0] >= lo) & (t[:, 0] < hi), col].mean() for t in tables
                         if ((t[:, 0] >= lo) & (t[:, 0] < hi)).any()]
                    cells[col].append(np.std(m) / np.mean(m) if len(m) > 1 and np.mean(m) > 0 else math.nan)
            print(f"report=binned_relative_spread_{s} seed={os.path.basename(a_dir(data, s))} "
                  f"eps_edges={','.join(f'{e:.3g}' for e in edges)} "
                  f"B_0={','.join(f'{v:.3g}' for v in cells[3])} B_sigma={','.join(f'{v:.3g}' for v in cells[4])}")


def a_dir(data, s):
    return os.path.dirname(data["analysis"][("analysis", s)]["_dir"])


def setup_checks(seeds):
    for s in SAMPLES:
        def rate(d, s=s):
            a, b = shear_part(d["series"][s]["ctt_100000"]), shear_part(d["series"][s]["ctt_100000_half"])
            return {"dq_peak": float(abs(a["q"].max() - b["q"].max()) / a["q"].max()),
                    "dB_N_end": float(abs(a["B_N"][-1] - b["B_N"][-1])),
                    "de_end": float(abs(a["void_ratio"][-1] - b["void_ratio"][-1]))}
        decide(f"rate_independent_{s}", per_seed(seeds, rate),
               lambda m: m["dq_peak"] <= RATE_DQ and m["dB_N_end"] <= RATE_DB,
               f"CTT 100 kPa at half the rate: |dq_peak|/q <= {RATE_DQ:g}, |dB_N| <= {RATE_DB:g} (set-up check)")

        def moduli(d, s=s):
            ratios_g, ratios_k = [], []
            for case, series in d["series"][s].items():
                if not case.endswith("_cycles"):
                    continue
                moduli_of = probe_moduli(series["_path"])
                if moduli_of is None:
                    continue
                K, G = moduli_of
                e = stage_ends(series)
                shear = case.startswith("ctt")
                x = series["q"] if shear else series["p"]
                strain = series["epsilon_s"] if shear else series["epsilon_v"]
                for i, j in zip(e[:-1], e[1:]):
                    if x[j] < 0.7 * x[i] and strain[i] != strain[j]:
                        m = (x[i] - x[j]) / (strain[i] - strain[j])
                        (ratios_g if shear else ratios_k).append(m / (3 * G) if shear else m / K)
            if not ratios_g and not ratios_k:
                raise KeyError("no cycles")
            out = {}
            if ratios_g:
                out["G_cycle_over_probe"] = float(np.median(ratios_g))
            if ratios_k:
                out["K_cycle_over_probe"] = float(np.median(ratios_k))
            return out
        decide(f"probe_moduli_describe_cycles_{s}", per_seed(seeds, moduli),
               lambda m: all(MODULI_RATIO[0] <= m[k] <= MODULI_RATIO[1] for k in m
                             if k.endswith("over_probe") and not k.startswith("std_")),
               f"median secant unloading modulus of the cycles over the once-probed one in "
               f"[{MODULI_RATIO[0]:g}, {MODULI_RATIO[1]:g}] (AMBIG-8; set-up check)")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    seeds = load_campaign(sys.argv[1])
    print(f"# {len(seeds)} seed(s): {', '.join(seeds) or 'none'} in {sys.argv[1]}")
    compression_claims(seeds)
    shear_claims(seeds)
    bsigma_claims(seeds)
    setup_checks(seeds)


if __name__ == "__main__":
    main()

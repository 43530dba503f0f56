#!/usr/bin/python3
"""Check the paper's qualitative findings (spec 5.1) on the output of
scripts/run_campaign.sh, one line per claim:
    claim=<id> verdict=<holds|fails|not-run> <the numbers>
Deviations are findings to report, not things to tune away.
Usage: /usr/bin/python3 scripts/check_paper_claims.py <campaign dir>"""
import glob
import math
import os
import sys

import numpy as np

from series_io import read_series as read


def stage_ends(s):
    """Rows at the end of each stage (equilibrium states of incremental tests)."""
    stage = s["stage"]
    idx = [i for i in range(len(stage) - 1) if stage[i + 1] != stage[i]] + [len(stage) - 1]
    return [i for i in idx if stage[i] > 0]


def load(root, name):
    path = os.path.join(root, name, "series.tsv")
    return read(path) if os.path.exists(path) else None


def analysis(root, sample):
    path = os.path.join(root, f"analysis_{sample}", "analysis.txt")
    if not os.path.exists(path):
        return None
    out = {}
    for line in open(path):
        if "=" in line and not line.startswith("#"):
            k, v = line.split("=", 1)
            out[k.strip()] = v.strip()
    return out


def report(claim, verdict, numbers):
    print(f"claim={claim} verdict={verdict} {numbers}")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    S = {s: {os.path.basename(d)[len(s) + 1:]: load(root, os.path.basename(d))
             for d in glob.glob(os.path.join(root, f"{s}_*")) if os.path.isdir(d)}
         for s in ("I", "II")}

    # Structural yield in 1D compression: the compression index de/dlog10(p)
    # between the last two levels over that of the first two. Sample I: a
    # clear yield (ratio > 2); sample II bends gradually (smaller ratio than I).
    ratios = {}
    for s in ("I", "II"):
        d = S[s].get("1d")
        if d is None:
            continue
        ends = stage_ends(d)
        p, e = d["p"][ends], d["void_ratio"][ends]
        cc = -np.diff(e) / np.diff(np.log10(p))
        ratios[s] = (cc[-1] / max(cc[0], 1e-12), cc[0], cc[-1])
    if "I" in ratios:
        r, first, last = ratios["I"]
        report("structural_yield_I", "holds" if r > 2.0 else "fails",
               f"compression_index first={first:.4g} last={last:.4g} ratio={r:.3g} (> 2 expected)")
    else:
        report("structural_yield_I", "not-run", "no 1D series of sample I")
    if "I" in ratios and "II" in ratios:
        report("gradual_yield_II", "holds" if ratios["II"][0] < ratios["I"][0] else "fails",
               f"compression-index ratio II={ratios['II'][0]:.3g} vs I={ratios['I'][0]:.3g} (II < I expected)")
    else:
        report("gradual_yield_II", "not-run", "no 1D series of both samples")

    # CSR 0.4 separates from the CSR 1.0 / 1D curves: first level where e differs by > 0.005.
    for s, paper in (("I", 65e3), ("II", 400e3)):
        a, b = S[s].get("csr_0.4"), S[s].get("1d")
        if a is None or b is None:
            report(f"csr04_separation_{s}", "not-run", "missing CSR 0.4 or 1D")
            continue
        ea, eb = a["void_ratio"][stage_ends(a)], b["void_ratio"][stage_ends(b)]
        pa = a["sigma_1"][stage_ends(a)]
        sep = [pa[k] for k in range(min(len(ea), len(eb))) if abs(ea[k] - eb[k]) > 0.005]
        if not sep:
            report(f"csr04_separation_{s}", "fails", f"no separation up to sigma_1={pa[-1]:.3g} Pa (paper p~{paper:.3g})")
        else:
            ok = 0.25 * paper <= sep[0] <= 4 * paper
            report(f"csr04_separation_{s}", "holds" if ok else "fails",
                   f"separates at sigma_1={sep[0]:.3g} Pa (paper p~{paper:.3g}, accepted within x4)")

    # B rises towards 1 in shearing.
    for s in ("I", "II"):
        ctt = [v for k, v in S[s].items() if k.startswith("ctt") and v is not None]
        if not ctt:
            report(f"degradation_to_one_{s}", "not-run", "no CTT")
            continue
        bn = max(v["B_N"][-1] for v in ctt)
        report(f"degradation_to_one_{s}", "holds" if bn >= 0.8 else "fails", f"max final B_N={bn:.3g} (>= 0.8)")

    # Compression: B_0 < B_N (except CSR 0.4 in sample I).
    for s in ("I", "II"):
        pairs = [(k, v["B_0"][-1], v["B_N"][-1]) for k, v in S[s].items()
                 if v is not None and (k.startswith("csr") or k == "1d") and not (s == "I" and k == "csr_0.4")]
        if not pairs:
            report(f"compression_B0_below_BN_{s}", "not-run", "no compression series")
            continue
        ok = all(b0 <= bn + 1e-9 for _, b0, bn in pairs)
        report(f"compression_B0_below_BN_{s}", "holds" if ok else "fails",
               " ".join(f"{k}:B0={b0:.3g},BN={bn:.3g}" for k, b0, bn in pairs))

    # End of shearing: B_0 >~ B_N.
    for s in ("I", "II"):
        ctt = {k: v for k, v in S[s].items() if k.startswith("ctt") and v is not None}
        if not ctt:
            report(f"shearing_B0_reaches_BN_{s}", "not-run", "no CTT")
            continue
        ok = all(v["B_0"][-1] >= v["B_N"][-1] - 0.05 for v in ctt.values())
        report(f"shearing_B0_reaches_BN_{s}", "holds" if ok else "fails",
               " ".join(f"{k}:B0={v['B_0'][-1]:.3g},BN={v['B_N'][-1]:.3g}" for k, v in sorted(ctt.items())))

    # Stronger bonds: more softening (peak/final q) and more dilation; same critical state.
    common = sorted(set(k for k in S["I"] if k.startswith("ctt")) & set(k for k in S["II"] if k.startswith("ctt")))
    if not common:
        for c in ("softening_increases_with_strength", "dilation_increases_with_strength", "same_critical_state"):
            report(c, "not-run", "no CTT pairs")
    else:
        soft = {s: np.mean([S[s][k]["q"].max() / max(S[s][k]["q"][-1], 1.0) for k in common]) for s in ("I", "II")}
        report("softening_increases_with_strength", "holds" if soft["II"] > soft["I"] else "fails",
               f"mean q_peak/q_end I={soft['I']:.3g} II={soft['II']:.3g}")
        dil = {s: np.mean([S[s][k]["void_ratio"][-1] - S[s][k]["void_ratio"].min() for k in common]) for s in ("I", "II")}
        report("dilation_increases_with_strength", "holds" if dil["II"] > dil["I"] else "fails",
               f"mean e_end - e_min I={dil['I']:.3g} II={dil['II']:.3g}")
        dq = [abs(S["I"][k]["q"][-1] - S["II"][k]["q"][-1]) / max(S["I"][k]["q"][-1], 1.0) for k in common]
        de = [abs(S["I"][k]["void_ratio"][-1] - S["II"][k]["void_ratio"][-1]) for k in common]
        ok = max(dq) < 0.15 and max(de) < 0.02
        report("same_critical_state", "holds" if ok else "fails",
               f"max |dq|/q={max(dq):.3g} (< 0.15) max |de|={max(de):.3g} (< 0.02) at the end of shearing")

    # B_sigma collapses the paths better than B_0.
    for s in ("I", "II"):
        a = analysis(root, s)
        if a is None:
            report(f"bsigma_collapse_{s}", "not-run", "no analysis")
            continue
        b0, bs = float(a["spread_B_0"]), float(a["spread_B_sigma"])
        report(f"bsigma_collapse_{s}", "holds" if bs < 0.8 * b0 else "fails",
               f"spread B_0={b0:.3g} B_sigma={bs:.3g} (holds if < 0.8 B_0); eq28 R2={a['eq28_r_squared']} eq29 R2={a['eq29_r_squared']}")


if __name__ == "__main__":
    main()

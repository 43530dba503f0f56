#!/usr/bin/python3
"""Samples I and II at a critical state, CTT by CTT, for the 40 % runs of
scripts/extra_ctt.py (docs/paper_reproduction.md section 4, "All five σ3 to
40 %"):

    scripts/critical_state_pairs.py [EXTRA_DIR] [--seed 1] [--pressures 25000,50000,100000,200000,400000]

For each sigma_3, from the runs <prefix>I_ctt_<s3>_40pct and
<prefix>II_ctt_<s3>_40pct (prefix '' for seed 1, 'seed_<s>_' otherwise) in
EXTRA_DIR (default benchmarks/paper_campaign/extra): the 3 % windows ending
at 20, 25, 30, 35 and 40 % where each sample meets the checker's
critical-state rules (critical_state_windows.py), those where both do, the
checker's same-critical-state rule there (check_paper_claims.state_difference
against SAME_DQ, SAME_DE), and both samples' q and e at 40 %, as one Markdown
table. Exits 1 if a run is missing or does not reach 40 %.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_paper_claims import SAME_DE, SAME_DQ, state_difference  # noqa: E402
from critical_state_windows import windows  # noqa: E402

ENDS = (0.2, 0.25, 0.3, 0.35, 0.4)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("extra", nargs="?",
                   default=os.path.join(HERE, "..", "benchmarks", "paper_campaign", "extra"))
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--pressures", default="25000,50000,100000,200000,400000")
    a = p.parse_args()
    prefix = "" if a.seed == 1 else f"seed_{a.seed}_"
    try:
        pressures = [float(v) for v in a.pressures.split(",")]
    except ValueError:
        sys.exit(f"critical_state_pairs.py: --pressures '{a.pressures}' is not a list of numbers")
    lines = ["| σ3 | windows at a critical state, I | … II | both | same critical state there "
             "(\\|Δq\\|/q, \\|Δe\\|) | at 40 %: q I / II [kPa] | \\|Δq\\|/q | e I / II | \\|Δe\\| |",
             "|---|---|---|---|---|---|---|---|---|"]
    for s3 in pressures:
        runs = [os.path.join(a.extra, f"{prefix}{s}_ctt_{s3:g}_40pct", "series.tsv") for s in ("I", "II")]
        for r in runs:
            if not os.path.isfile(r):
                sys.exit(f"critical_state_pairs.py: no run {r}")
        one, two = (windows(r, ENDS) for r in runs)
        if one[0.4] is None or two[0.4] is None:
            sys.exit(f"critical_state_pairs.py: {runs[0]} or {runs[1]} does not reach 40 %")
        steady = lambda w: ", ".join(f"{100 * e:g} %" for e in ENDS if w[e] and w[e]["holds"]) or "none"
        both = [e for e in ENDS if one[e] and two[e] and one[e]["holds"] and two[e]["holds"]]
        verdicts = []
        for e in both:
            dq, de = state_difference(one[e]["q"], one[e]["e"], two[e]["q"], two[e]["e"])
            verdicts.append(f"{100 * e:g} %: {'yes' if dq <= SAME_DQ and de <= SAME_DE else 'no'} "
                            f"({dq:.2f}, {de:.3f})")
        x, y = one[0.4], two[0.4]
        dq, de = state_difference(x["q"], x["e"], y["q"], y["e"])
        lines.append(f"| {s3 / 1e3:g} kPa | {steady(one)} | {steady(two)} | "
                     f"{', '.join(f'{100 * e:g} %' for e in both) or 'none'} | {'; '.join(verdicts) or '—'} | "
                     f"{x['q'] / 1e3:.0f} / {y['q'] / 1e3:.0f} | {dq:.3f} | {x['e']:.3f} / {y['e']:.3f} | {de:.3f} |")
    print("\n".join(lines))  # only once every row is known


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""The paper campaign's larger RVE against its 1,000-sphere seeds
(docs/paper_reproduction.md, section 4, "A larger RVE"):

    scripts/rve_size_effect.py CAMPAIGN_DIR [N]

Reads seed_1_n<N> (N = 4000 by default; the runs that scripts/paper_campaign.py
--large N made: CTT 100 kPa, CSR 1.0 and 1D of samples I and II) and the
seed_<k> folders of the same cases, and prints a Markdown table, one row
per sample, case and quantity:
  - CTT: peak q, q and e at the end of shearing, B_N at the end;
  - CSR 1.0 and 1D: e and B_N at the last stress level (equilibrium);
with the mean and standard deviation over the seeds, the larger RVE's
value, and their difference in seed standard deviations (inf where the
seeds agree exactly). A case the larger RVE has not finished is listed as
not run. Exits 1 if there is no seed_1_n<N> folder, no seed folder, or no
finished run of the larger RVE.
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_paper_claims import seed_folders, shear_part, stage_ends  # noqa: E402
from series_io import read_series  # noqa: E402

CASES = ("ctt_100000", "csr_1.0", "1d")


def quantities(case, s):
    """name -> value of one run's series @p s."""
    if case.startswith("ctt"):
        sh = shear_part(s)
        return {"peak q [kPa]": sh["q"].max() / 1e3,
                "q at the end [kPa]": sh["q"][-1] / 1e3,
                "e at the end": sh["void_ratio"][-1],
                "B_N at the end": sh["B_N"][-1]}
    last = stage_ends(s)[-1]
    return {"e at the last level": s["void_ratio"][last],
            "B_N at the last level": s["B_N"][last]}


def run(folder, sample, case):
    path = os.path.join(folder, f"{sample}_{case}", "series.tsv")
    return quantities(case, read_series(path)) if os.path.exists(path) else None


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    root = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) == 3 else 4000
    large = os.path.join(root, f"seed_1_n{n}")
    seeds = seed_folders(root)
    if not os.path.isdir(large) or not seeds:
        sys.exit(f"rve_size_effect.py: '{root}' needs seed_1_n{n} and seed_<k> "
                 "folders")
    rows, finished = [], 0
    for sample in ("I", "II"):
        for case in CASES:
            big = run(large, sample, case)
            small = [r for r in (run(d, sample, case) for d in seeds) if r]
            if big is None or not small:
                rows.append(f"| {sample} | {case} | (not run) | | | |")
                continue
            finished += 1
            for name, value in big.items():
                v = np.array([r[name] for r in small])
                sd = float(v.std())
                diff = value - float(v.mean())
                z = diff / sd if sd > 0 else (0. if diff == 0 else math.inf)
                rows.append(f"| {sample} | {case} | {name} | {v.mean():.4g} ± {sd:.2g} "
                            f"({len(v)} seeds) | {value:.4g} | {z:+.1f} |")
    if not finished:
        sys.exit(f"rve_size_effect.py: no finished run in {large}")
    print(f"{n} spheres (seed 1) against 1,000 spheres ({len(seeds)} seeds):\n")
    print("| sample | case | quantity | 1,000 spheres: mean ± sd | "
          f"{n} spheres | difference / sd |")
    print("|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()

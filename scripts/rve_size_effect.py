#!/usr/bin/python3
"""The paper campaign's larger RVE against its 1,000-sphere seeds
(docs/paper_reproduction.md, section 4, "A larger RVE"):

    scripts/rve_size_effect.py CAMPAIGN_DIR [N]
    scripts/rve_size_effect.py CAMPAIGN_DIR --series S_CASE=FILE [--label L]

Reads seed_1_n<N> (N = 4000 by default; the runs that scripts/paper_campaign.py
--large N made: CTT 100 kPa, CSR 1.0 and 1D of samples I and II) and the
seed_<k> folders of the same cases, and prints a Markdown table, one row
per sample, case and quantity. With --series, the larger RVE is the one
series FILE of the run S_CASE (e.g. I_ctt_100000=benchmarks/paper_sample/
ctt_100kPa_I_series_2026-12-18.tsv, the 42,180-sphere CTT), labelled L in
the table (default "the series"); only the seed_<k> folders are needed
then. A CTT's FILE must have a shearing stage (its last) over at least 1 %
of axial strain; which test a compression FILE is, is not checked. The
quantities:
  - CTT: peak q, the axial strain at the peak (from the end of the stage
    before the shearing) and e there, q and e at the end of shearing, B_N
    at the end;
  - CSR 1.0 and 1D: e and B_N at the last stress level (equilibrium);
with the mean and standard deviation over the seeds (population, ddof = 0,
as scripts/check_paper_claims.py), the larger RVE's value, and their
difference in seed standard deviations (inf where the seeds agree
exactly). A case the larger RVE has not finished is listed as not run.
Exits 1 (naming the argument or folder) on a bad argument, if there is no
seed folder, no seed_1_n<N> folder (without --series), or no case that both
the larger RVE and a seed have run.
"""
import argparse
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_paper_claims import seed_folders, shear_part, shearing, stage_ends  # noqa: E402
from series_io import read_series  # noqa: E402

CASES = ("ctt_100000", "csr_1.0", "1d")


def quantities(case, s):
    """name -> value of one run's series @p s."""
    if case.startswith("ctt"):
        sh = shear_part(s)
        k = int(np.argmax(sh["q"]))
        return {"peak q [kPa]": sh["q"][k] / 1e3,
                "axial strain at the peak [%]":
                    100 * (sh["epsilon_1"][k] - shearing_origin(s)),
                "e at the peak": sh["void_ratio"][k],
                "q at the end [kPa]": sh["q"][-1] / 1e3,
                "e at the end": sh["void_ratio"][-1],
                "B_N at the end": sh["B_N"][-1]}
    last = stage_ends(s)[-1]
    return {"e at the last level": s["void_ratio"][last],
            "B_N at the last level": s["B_N"][last]}


def shearing_origin(s):
    """Axial strain at the end of the stage before the shearing (the first
    shearing row where there is none)."""
    first = int(np.nonzero(shearing(s))[0][0])
    return s["epsilon_1"][first - 1 if first > 0 else 0]


def run(folder, sample, case):
    path = os.path.join(folder, f"{sample}_{case}", "series.tsv")
    return quantities(case, read_series(path)) if os.path.exists(path) else None


def one_series(spec):
    """(sample, case, path) of --series S_CASE=FILE."""
    name, sep, path = spec.partition("=")
    sample, _, case = name.partition("_")
    if not sep or sample not in ("I", "II") or case not in CASES:
        sys.exit(f"rve_size_effect.py: --series '{spec}' is not S_CASE=FILE "
                 f"with S I or II and CASE one of {', '.join(CASES)}")
    if not os.path.isfile(path):
        sys.exit(f"rve_size_effect.py: --series: no file '{path}'")
    try:
        s = read_series(path)
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"rve_size_effect.py: --series: cannot read '{path}': {e}")
    if case.startswith("ctt"):
        eps = s["epsilon_1"][shearing(s)]
        if len(eps) < 3 or eps[-1] - eps[0] < 0.01:
            sys.exit(f"rve_size_effect.py: --series: '{path}' has no shearing "
                     f"stage of 1 % axial strain: not a CTT ({name})")
    return sample, case, path


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("campaign", metavar="CAMPAIGN_DIR")
    parser.add_argument("n", metavar="N", nargs="?", type=int, default=None,
                        help="the larger RVE's number of spheres (seed_1_n<N>)")
    parser.add_argument("--series", metavar="S_CASE=FILE")
    parser.add_argument("--label", metavar="L")
    a = parser.parse_args()
    if a.series and a.n is not None:
        sys.exit("rve_size_effect.py: give N or --series, not both")
    series = one_series(a.series) if a.series else None
    label = a.label
    root = a.campaign
    n = a.n if a.n is not None else 4000
    large = os.path.join(root, f"seed_1_n{n}")
    seeds = seed_folders(root)
    if not seeds:
        sys.exit(f"rve_size_effect.py: '{root}' has no seed_<k> folders")
    if series is None and not os.path.isdir(large):
        sys.exit(f"rve_size_effect.py: '{root}' has no seed_1_n{n} folder")
    if label is None:
        label = f"{n} spheres" if series is None else "the series"

    def larger(sample, case):
        if series is None:
            return run(large, sample, case)
        return quantities(case, read_series(series[2]))

    rows, finished = [], 0
    for sample in ("I", "II"):
        for case in CASES:
            if series and (sample, case) != series[:2]:
                continue
            big = larger(sample, case)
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
        sys.exit("rve_size_effect.py: no case that both "
                 f"{large if series is None else series[2]} and a seed folder "
                 f"of '{root}' have run")
    what = f"{label} (seed 1)" if series is None else label
    print(f"{what} against 1,000 spheres ({len(seeds)} seeds):\n")
    print("| sample | case | quantity | 1,000 spheres: mean ± sd | "
          f"{label} | difference / sd |")
    print("|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()

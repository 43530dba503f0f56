#!/usr/bin/python3
"""CTTs of the paper campaign sheared beyond its 20 % (issue 15,
docs/paper_reproduction.md section 4, "No critical state by 20 %"),
resumable:

    scripts/extra_ctt.py [--build build/campaign_bin] [--samples I,II]
        [--pressures 25000,50000,200000,400000] [--seeds 1] [--final 0.4]
        [--jobs 1] [--data benchmarks/paper_campaign/data]
        [--out benchmarks/paper_campaign/extra] [--dry-run]

Each run is the campaign's CTT of that sample, seed and sigma_3 (the same
packing, bond strength, rate and .prm as scripts/paper_campaign.py writes)
with another final axial strain, so its rows up to 20 % repeat the
campaign's run. Runs are named like the campaign's, with the strain:
<S>_ctt_<sigma_3>_<pct>pct for seed 1 and seed_<s>_<S>_ctt_<sigma_3>_<pct>pct
for the others, each with its .prm and .log beside it. A run is done when
its series.tsv exists, so the command started again repeats only the runs
that had not finished. Afterwards scripts/critical_state_windows.py reads
each series.
"""
import argparse
import concurrent.futures
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from paper_campaign import ROOT, SAMPLES, case_prm, run  # noqa: E402


def numbers(text, what, kind=float):
    try:
        values = [kind(v) for v in text.split(",") if v.strip()]
    except ValueError:
        sys.exit(f"extra_ctt.py: {what} '{text}' is not a comma-separated list")
    if not values or min(values) <= 0:
        sys.exit(f"extra_ctt.py: {what} '{text}' must list positive values")
    return values


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--build", default=os.path.join(ROOT, "build", "campaign_bin"))
    p.add_argument("--samples", default="I,II")
    p.add_argument("--pressures", default="25000,50000,200000,400000")
    p.add_argument("--seeds", default="1")
    p.add_argument("--final", type=float, default=0.4)
    p.add_argument("--rate", type=float, default=50.0)
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--data", default=os.path.join(ROOT, "benchmarks", "paper_campaign", "data"))
    p.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "paper_campaign", "extra"))
    p.add_argument("--dry-run", action="store_true")
    a = p.parse_args()
    samples = [s for s in a.samples.split(",") if s]
    for s in samples:
        if s not in SAMPLES:
            sys.exit(f"extra_ctt.py: --samples: unknown sample '{s}' (known: {', '.join(SAMPLES)})")
    pressures = numbers(a.pressures, "--pressures")
    seeds = numbers(a.seeds, "--seeds", int)
    if not (0.2 < a.final < 1) or a.rate <= 0 or a.jobs < 1:
        sys.exit("extra_ctt.py: --final must lie in (0.2, 1), --rate > 0 and --jobs >= 1")
    rve = os.path.join(os.path.abspath(a.build), "apps", "femxdem-rve")
    if not a.dry_run and not os.access(rve, os.X_OK):
        sys.exit(f"extra_ctt.py: no femxdem-rve in {a.build}/apps (see benchmarks/paper_campaign/README.md)")
    jobs = []
    for seed in seeds:
        packing = os.path.join(os.path.abspath(a.data), f"seed_{seed}", "packing.h5")
        if not os.path.exists(packing):
            sys.exit(f"extra_ctt.py: no packing {packing} (run scripts/paper_campaign.py first)")
        for sample in samples:
            for s3 in pressures:
                name = (("" if seed == 1 else f"seed_{seed}_") +
                        f"{sample}_ctt_{s3:g}_{round(100 * a.final)}pct")
                d = os.path.join(os.path.abspath(a.out), name)
                lines = "\n".join([
                    "  set Type               = ctt",
                    f"  set Axial strain rate  = {a.rate:g}",
                    f"  set Final axial strain = {a.final:g}",
                    f"  set Confining pressure = {s3:g}"])
                jobs.append((name, d, lambda d=d, sample=sample, packing=packing, lines=lines:
                             case_prm(d + ".prm", SAMPLES[sample], packing, d, lines)))
    if a.dry_run:
        for name, d, _ in jobs:
            print(name, "done" if os.path.exists(os.path.join(d, "series.tsv")) else "to run")
        return
    os.makedirs(a.out, exist_ok=True)
    start = time.time()

    def one(job):
        name, d, write_prm = job
        write_prm()
        return name, run(a.out, rve, d + ".prm", d, name)

    failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for f in concurrent.futures.as_completed([pool.submit(one, j) for j in jobs]):
            try:
                name, seconds = f.result()
                print(f"  {name}: " + (f"{seconds:.0f} s" if seconds > 0 else "done before")
                      + f" (at {time.time() - start:.0f} s)", flush=True)
            except RuntimeError as e:
                failed += 1
                print(f"  FAILED {e}", flush=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""CTTs of the paper campaign sheared beyond its 20 % (issue 15,
docs/paper_reproduction.md section 4, "No critical state by 20 %"),
resumable:

    scripts/extra_ctt.py [--build build/campaign_bin] [--samples I,II]
        [--pressures 25000,50000,200000,400000] [--seeds 1] [--final 0.4]
        [--rate 50] [--jobs 1] [--data benchmarks/paper_campaign/data]
        [--out benchmarks/paper_campaign/extra] [--dry-run]

Each run is the campaign's CTT of that sample, seed and sigma_3 (the same
packing, bond strength and .prm as scripts/paper_campaign.py writes) with
another final axial strain, so its rows up to 20 % repeat the campaign's
run (at the campaign's rate, 50/s). Runs are named like the campaign's,
with the strain (and a rate other than 50/s):
<S>_ctt_<sigma_3>_<pct>pct[_rate<r>] for seed 1 and
seed_<s>_<S>_ctt_<sigma_3>_<pct>pct[_rate<r>] for the others, each with its
.prm and .log beside it. A run is done when its series.tsv exists: the
command started again repeats only the runs that had not finished. The .prm
of a run is written only when it is missing; a run whose .prm holds other
entries than these settings give (a finished run or one to resume) is
refused, by name. --dry-run says of each run 'done', 'to run' or 'differs'.
Afterwards scripts/critical_state_windows.py reads each series.
"""
import argparse
import concurrent.futures
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from paper_campaign import ROOT, SAMPLES, case_prm_text, run  # noqa: E402


def fail(text):
    sys.exit(f"extra_ctt.py: {text}")


def numbers(text, what, kind=float):
    """Positive, finite, distinct values of a comma-separated list."""
    values = []
    for v in text.split(","):
        try:
            x = kind(v)
        except ValueError:
            fail(f"{what} '{text}': '{v}' is not a number")
        if not (math.isfinite(x) and x > 0):
            fail(f"{what} '{text}': {v} must be positive and finite")
        if x in values:
            fail(f"{what} '{text}': {v} is given twice")
        values.append(x)
    return values


def entries(text):
    """A .prm's lines with blanks collapsed and paths cut to their part
    from 'benchmarks/' on (a committed .prm names its machine's root)."""
    out = []
    for line in text.splitlines():
        words = " ".join(line.replace("=", " = ").split())
        if "/benchmarks/" in words:
            key, _, value = words.partition(" = ")
            words = f"{key} = {value.split('/benchmarks/')[-1]}"
        out.append(words)
    return out


def run_name(sample, s3, seed, final, rate):
    return (("" if seed == 1 else f"seed_{seed}_") + f"{sample}_ctt_{s3:g}_{100 * final:g}pct"
            + ("" if rate == 50 else f"_rate{rate:g}"))


def plan(samples, pressures, seeds, final, rate, data, out):
    """(name, run folder, .prm text) of every run."""
    jobs = []
    for seed in seeds:
        packing = os.path.join(os.path.abspath(data), f"seed_{seed}", "packing.h5")
        if not os.path.exists(packing):
            fail(f"no packing {packing} (run scripts/paper_campaign.py first)")
        for sample in samples:
            for s3 in pressures:
                name = run_name(sample, s3, seed, final, rate)
                d = os.path.join(os.path.abspath(out), name)
                lines = "\n".join([
                    "  set Type               = ctt",
                    f"  set Axial strain rate  = {rate:g}",
                    f"  set Final axial strain = {final:g}",
                    f"  set Confining pressure = {s3:g}"])
                jobs.append((name, d, case_prm_text(SAMPLES[sample], packing, d, lines)))
    return jobs


def state(d, text):
    """'done', 'to run' or 'differs' (its .prm holds other entries)."""
    if os.path.exists(d + ".prm") and entries(open(d + ".prm").read()) != entries(text):
        return "differs"
    return "done" if os.path.exists(os.path.join(d, "series.tsv")) else "to run"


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
    samples = a.samples.split(",")
    for s in samples:
        if s not in SAMPLES:
            fail(f"--samples '{a.samples}': unknown sample '{s}' (known: {', '.join(SAMPLES)})")
    if len(set(samples)) < len(samples):
        fail(f"--samples '{a.samples}': a sample is given twice")
    pressures = numbers(a.pressures, "--pressures")
    seeds = numbers(a.seeds, "--seeds", int)
    if not (0.2 < a.final < 1):
        fail(f"--final {a.final:g}: it must lie in (0.2, 1), beyond the campaign's 20 %")
    if not (math.isfinite(a.rate) and a.rate > 0):
        fail(f"--rate {a.rate:g}: it must be positive")
    if a.jobs < 1:
        fail(f"--jobs {a.jobs}: it must be at least 1")
    jobs = plan(samples, pressures, seeds, a.final, a.rate, a.data, a.out)
    if a.dry_run:
        for name, d, text in jobs:
            print(name, state(d, text))
        return
    differ = [d + ".prm" for _, d, text in jobs if state(d, text) == "differs"]
    if differ:
        fail("these runs' .prm hold other settings than those given: " + ", ".join(differ))
    rve = os.path.join(os.path.abspath(a.build), "apps", "femxdem-rve")
    if not os.access(rve, os.X_OK):
        fail(f"no femxdem-rve in {a.build}/apps (see benchmarks/paper_campaign/README.md)")
    os.makedirs(a.out, exist_ok=True)
    start = time.time()

    def one(job):
        name, d, text = job
        if not os.path.exists(os.path.join(d, "series.tsv")) and not os.path.exists(d + ".prm"):
            with open(d + ".prm.part", "w") as f:
                f.write(text)
            os.replace(d + ".prm.part", d + ".prm")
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

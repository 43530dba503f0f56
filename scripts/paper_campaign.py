#!/usr/bin/python3
"""The paper's element-test campaign (He, Li & Rui 2024, section 3; issue
15, docs/paper_reproduction.md), resumable, on all cores:

    scripts/paper_campaign.py [--build build] [--out output/paper_campaign]
        [--particles 1000] [--seeds 1,2,3] [--jobs 2] [--final-strain 0.2]
        [--rate 50] [--large 4000] [--void-ratio 0.945] [--only-analysis]
        [--dry-run]

Per seed: one unbonded packing at the paper's void ratio after K0
(e = 0.945 +- 0.005, the preparation friction found by femxdem-rve's target
search for this size and seed), then for samples I (sigma_c^b = 5 MPa) and
II (25 MPa), each bonded from that packing:
  ctt_<s3>         CTT at sigma_3 = 25, 50, 100, 200, 400 kPa to 20 % axial
                   strain
  ctt_100000_half  the 100 kPa CTT at half the strain rate (rate check)
  ctt_<s3>_cycles  the 50 and 200 kPa CTTs with unload-reload cycles of q
                   to half at 2, 5 and 10 % axial strain (a tenth, a quarter
                   and half of the final strain; plastic strain, AMBIG-8)
  1d, csr_1.0, csr_0.7, csr_0.4
                   compression in sigma_1 levels from 25 kPa to 3.2 MPa,
                   sqrt(2) apart (finer than doubling everywhere, so also
                   near the paper's separation points, p ~ 65 and 400 kPa)
  1d_cycles, csr_*_cycles
                   the same with an unload-reload cycle to half of every
                   level (AMBIG-8)
  ttt_b<b>         TTT at p = 100 kPa, b = 0, 0.5, 1, to 20 %
With --large N: seed 1 also at N spheres for CTT 100 kPa, CSR 1.0 and 1D
(folder seed_1_n<N>).

A run is done when its series.tsv exists (femxdem-rve writes it under a
temporary name and renames it at the end), so a stopped campaign started
again repeats only the runs that had not finished. Then per seed and sample
femxdem-rve-analyze writes
  analysis_<S>           all paths together (the paper's Fig. 12 fits)
  prediction_<S>         eq. 28 fitted to 1D + CTT, predicting CSR 1.0,
                         CSR 0.4 and TTT, for B_sigma and for B_0, on the
                         loading rows (--loading-rows: a CTT/TTT's shearing,
                         a compression's equilibrium states), each path
                         weighing the same
  prediction_axial_<S>   the same with B_0 from the axial components
and scripts/check_paper_claims.py the verdicts (claims.txt), and
scripts/plot_paper_figures.py the figures in the layout of the paper's
Figs. 4-12. Timing: campaign.log.
"""
import argparse
import concurrent.futures
import glob
import os
import shutil
import subprocess
import sys
import threading
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
PYTHON = "/usr/bin/python3"  # Debian's, which sees numpy/matplotlib

SAMPLES = {"I": 5e6, "II": 25e6}
CTT_PRESSURES = (25e3, 50e3, 100e3, 200e3, 400e3)
CYCLE_CTT = (50e3, 200e3)
CYCLE_AT = (0.1, 0.25, 0.5)  # of the final strain: 2, 5, 10 % at 20 %
TTT_B = ("0", "0.5", "1")
CSR = ("1.0", "0.7", "0.4")
# sigma_1 levels: 25 kPa x sqrt(2)^k up to 3.2 MPa (15 levels).
LEVELS = ", ".join(f"{25e3 * 2 ** (k / 2):.6g}" for k in range(15))
TARGET_E, TARGET_TOL = 0.945, 0.005

log_lock = threading.Lock()


def log(out, text):
    with log_lock:
        print(text, flush=True)
        with open(os.path.join(out, "campaign.log"), "a") as f:
            f.write(text + "\n")


def packing_prm(path, n, seed, h5, directory, target):
    search = (f"""  set Target void ratio          = {target}
  set Void ratio tolerance       = {TARGET_TOL}
  set Preparation friction range = 0.05, 0.6
""" if target > 0 else "  set Preparation friction       = 0.3\n")
    with open(path, "w") as f:
        f.write(f"""# Unbonded packing of the campaign (seed {seed}, {n} spheres): generation,
# compaction with the preparation friction the target search finds (or 0.3
# without a target), K0 at 12.5 kPa to e = {target} +- {TARGET_TOL}.
subsection Sample
  set Number of particles        = {n}
  set Seed                       = {seed}
{search.rstrip()}
  set Install bonds              = false
  set Save unbonded sample       = {h5}
end
subsection Element test
  set Type          = isotropic
  set Stress levels = 12500
end
subsection Output
  set Directory = {directory}
  set Test mode = true
end
""")


def case_prm(path, strength, packing, directory, lines):
    with open(path, "w") as f:
        f.write(case_prm_text(strength, packing, directory, lines))


def case_prm_text(strength, packing, directory, lines):
    """The .prm of one bonded case: bond strength, packing, element-test
    lines and output folder."""
    return (f"""subsection Contact model
  set Bond compressive strength = {strength:g}
end
subsection Sample
  set Source        = hdf5
  set Input file    = {packing}
  set Install bonds = true
end
subsection Element test
{lines}
end
subsection Output
  set Directory = {directory}
  set Test mode = true
end
""")


def cases(final, rate, large=False):
    """(name, cost weight, element-test lines) of one sample."""
    shear = lambda typ, extra, r=rate: "\n".join(
        [f"  set Type               = {typ}",
         f"  set Axial strain rate  = {r:g}",
         f"  set Final axial strain = {final:g}"] + extra)
    comp = lambda typ, extra: "\n".join(
        [f"  set Type          = {typ}", f"  set Stress levels = {LEVELS}"] + extra)
    out = []
    for s3 in CTT_PRESSURES:
        if large and s3 != 100e3:
            continue
        out.append((f"ctt_{s3:g}", 10, shear("ctt", [f"  set Confining pressure = {s3:g}"])))
    if not large:
        out.append(("ctt_100000_half", 20, shear("ctt", ["  set Confining pressure = 100000"], rate / 2)))
        for s3 in CYCLE_CTT:
            out.append((f"ctt_{s3:g}_cycles", 11, shear("ctt", [
                f"  set Confining pressure = {s3:g}",
                "  set Unload-reload strains = " + ", ".join(f"{f * final:g}" for f in CYCLE_AT),
                "  set Unload fraction = 0.5"])))
        for b in TTT_B:
            out.append((f"ttt_b{b}", 10, shear("ttt", [
                "  set Mean stress = 100000", f"  set Intermediate coefficient = {b}"])))
    out.append(("1d", 4, comp("oedometric", [])))
    for r in CSR:
        if large and r != "1.0":
            continue
        out.append((f"csr_{r}", 4, comp("csr", [f"  set Stress ratio = {r}"])))
    if not large:
        out.append(("1d_cycles", 5, comp("oedometric", ["  set Unload fraction = 0.5"])))
        for r in CSR:
            out.append((f"csr_{r}_cycles", 5, comp("csr", [f"  set Stress ratio = {r}",
                                                            "  set Unload fraction = 0.5"])))
    return out


def run(out, rve, prm, directory, name):
    """femxdem-rve on prm unless its series exists; returns seconds (0 if
    it was done already)."""
    if os.path.exists(os.path.join(directory, "series.tsv")):
        return 0.0
    start = time.time()
    with open(directory + ".log", "w") as logf:
        rc = subprocess.run([rve, prm], stdout=logf, stderr=subprocess.STDOUT).returncode
    if rc != 0:
        tail = open(directory + ".log").read().splitlines()[-3:]
        raise RuntimeError(f"{name} failed (exit {rc}): " + " | ".join(tail))
    return time.time() - start


def analyse(build, out, seed_dir, sample, failures):
    analyze = os.path.join(build, "apps", "femxdem-rve-analyze")
    s = lambda n: os.path.join(seed_dir, f"{sample}_{n}", "series.tsv")
    ctt = [s(f"ctt_{p:g}") for p in CTT_PRESSURES]
    if not all(os.path.exists(f) for f in ctt):
        return
    others = [s(n) for n in ("1d", *[f"csr_{r}" for r in CSR], *[f"ttt_b{b}" for b in TTT_B])]
    others = [f for f in others if os.path.exists(f)]
    predict = [f for f in (s("csr_1.0"), s("csr_0.4"), *[s(f"ttt_b{b}") for b in TTT_B])
               if os.path.exists(f)]
    runs = [(f"analysis_{sample}", ["--paths", *others]),
            (f"prediction_{sample}", ["--paths", s("1d"), "--predict", *predict, "--loading-rows"]),
            (f"prediction_axial_{sample}", ["--paths", s("1d"), "--predict", *predict,
                                            "--b0-column", "B_0_axial", "--loading-rows"])]
    for name, extra in runs:
        if "--predict" in extra and (not os.path.exists(s("1d")) or not predict):
            continue
        d = os.path.join(seed_dir, name)
        # A fresh folder: an earlier analysis must not pass for this one.
        shutil.rmtree(d, ignore_errors=True)
        with open(d + ".log", "w") as logf:
            rc = subprocess.run([analyze, "--output", d, "--peak-at-end", "--ctt", *ctt, *extra],
                                stdout=logf, stderr=subprocess.STDOUT).returncode
        if rc != 0:
            lines = open(d + ".log").read().strip().splitlines()
            failures.append(f"analysis {d}")
            log(out, f"analysis {d} failed: " + (lines[-1] if lines else f"exit {rc}"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "paper_campaign"))
    ap.add_argument("--particles", type=int, default=1000)
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--final-strain", type=float, default=0.2)
    ap.add_argument("--rate", type=float, default=50.0)
    ap.add_argument("--large", type=int, default=0, help="seed 1 also at this many spheres")
    ap.add_argument("--void-ratio", type=float, default=TARGET_E,
                    help="target e after K0 (0: preparation friction 0.3, for small test runs "
                         "whose packings cannot reach the paper's e)")
    ap.add_argument("--only-analysis", action="store_true")
    ap.add_argument("--dry-run", action="store_true", help="write the .prm files and list the runs")
    args = ap.parse_args()
    build, out = os.path.abspath(args.build), os.path.abspath(args.out)
    rve = os.path.join(build, "apps", "femxdem-rve")
    if not os.access(rve, os.X_OK):
        sys.exit(f"paper_campaign.py: no femxdem-rve in '{build}/apps' (build first, or --build)")
    try:
        seeds = [int(x) for x in args.seeds.split(",") if x.strip()]
    except ValueError:
        sys.exit(f"paper_campaign.py: --seeds '{args.seeds}' is not a comma-separated list of integers")
    if not seeds or args.particles < 50 or args.jobs < 1 or args.final_strain <= 0 or args.rate <= 0:
        sys.exit("paper_campaign.py: need at least one seed, --particles >= 50, --jobs >= 1, "
                 "--final-strain > 0 and --rate > 0")
    os.makedirs(out, exist_ok=True)
    start = time.time()
    log(out, f"campaign {time.strftime('%Y-%m-%dT%H:%M:%S')}: {args.particles} spheres, seeds {seeds}, "
             f"{args.jobs} jobs, final strain {args.final_strain:g}, rate {args.rate:g}/s"
             + (f", seed 1 also at {args.large}" if args.large else ""))
    sets = [(f"seed_{s}", args.particles, s, False) for s in seeds]
    if args.large:
        sets.append((f"seed_1_n{args.large}", args.large, 1, True))
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs)
    failures = []

    def submit(jobs):
        futures = {pool.submit(run, out, rve, prm, d, name): name for name, prm, d in jobs}
        for f in concurrent.futures.as_completed(futures):
            name = futures[f]
            try:
                seconds = f.result()
                if seconds > 0:
                    log(out, f"  {name}: {seconds:.0f} s (at {time.time() - start:.0f} s)")
            except RuntimeError as e:
                failures.append(str(e))
                log(out, f"  FAILED {e}")

    # 1. The packings (one per set).
    jobs = []
    for folder, n, seed, _ in sets:
        d = os.path.join(out, folder)
        os.makedirs(os.path.join(d, "prm"), exist_ok=True)
        prm = os.path.join(d, "prm", "packing.prm")
        packing_prm(prm, n, seed, os.path.join(d, "packing.h5"), os.path.join(d, "packing"),
                    args.void_ratio)
        if not os.path.exists(os.path.join(d, "packing.h5")):
            # The series is written after the sample: a packing is done
            # when both exist.
            for stale in glob.glob(os.path.join(d, "packing", "series.tsv")):
                os.remove(stale)
        jobs.append((f"{folder}/packing", prm, os.path.join(d, "packing")))
    if args.dry_run:
        for name, prm, _ in jobs:
            print(name, prm)
    elif not args.only_analysis:
        submit(jobs)
    # 2. Every case of both samples.
    jobs = []
    for index, (folder, n, seed, large) in enumerate(sets):
        d = os.path.join(out, folder)
        if not os.path.exists(os.path.join(d, "packing.h5")) and not args.dry_run:
            continue
        for sample, strength in SAMPLES.items():
            for name, weight, lines in cases(args.final_strain, args.rate, large):
                prm = os.path.join(d, "prm", f"{sample}_{name}.prm")
                case_prm(prm, strength, os.path.join(d, "packing.h5"),
                         os.path.join(d, f"{sample}_{name}"), lines)
                jobs.append(((index, -weight), f"{folder}/{sample}_{name}", prm,
                             os.path.join(d, f"{sample}_{name}")))
    # Set by set (a stopped campaign leaves whole seeds), the most
    # expensive runs of a set first.
    jobs.sort(key=lambda j: j[0])
    if args.dry_run:
        for _, name, prm, _ in jobs:
            print(name, prm)
        return
    if not args.only_analysis:
        submit([(name, prm, d) for _, name, prm, d in jobs])
    pool.shutdown()
    # 3. Analysis per set and sample, verdicts, figures.
    for folder, _, _, large in sets:
        if not large:
            for sample in SAMPLES:
                analyse(build, out, os.path.join(out, folder), sample, failures)
    with open(os.path.join(out, "claims.txt"), "w") as f:
        rc = subprocess.run([PYTHON, os.path.join(ROOT, "scripts", "check_paper_claims.py"), out],
                            stdout=f, stderr=subprocess.STDOUT).returncode
    print(open(os.path.join(out, "claims.txt")).read(), end="")
    if rc != 0:
        failures.append(f"check_paper_claims.py exited with {rc}")
    figures = os.path.join(ROOT, "scripts", "plot_paper_figures.py")
    if os.path.exists(figures):
        rc = subprocess.run([PYTHON, figures, out, os.path.join(out, "figures")]).returncode
        if rc != 0:
            failures.append(f"plot_paper_figures.py exited with {rc}")
    log(out, f"campaign: {len(jobs)} runs + {len(sets)} packings, {time.time() - start:.0f} s "
             f"with {args.jobs} jobs; {len(failures)} failure(s); results in {out}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

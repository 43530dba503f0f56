#!/usr/bin/python3
"""The energy balance over whole RVE element tests (issue 14 section 1,
docs/energy_balance.md, "Measured"): femxdem-rve with
Output/Energy balance = true on the 150-sphere bonded sample of the sweeps,

  ctt            CTT at 50 kPa to 3 % axial strain, the defaults;
  ctt_undamped   the same with Local damping = 0;
  oedometric     1D (oedometric) compression, 100 -> 800 kPa.

It writes one row per run: the boundary work W [J], the imbalance [J] and
its share of W, and each term's share of W (stored, kinetic, sliding,
rolling, twisting, damping, bond breakage, FIRE), from the last row of the
run's series.tsv. It exits 1 if a run fails or leaves more than
--tolerance (default 1 %, the issue's goal) of its work unaccounted.

  energy_runs.py --build build [--sample build/stability/sample_150.h5]
                 [--work build/stability/energy] [--out rows.tsv]
                 [--only ctt,oedometric] [--tolerance 0.01]

Runs whose .prm is unchanged and whose series exists are not repeated.
"""
import argparse
import concurrent.futures
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "scripts"))
from series_io import read_table  # noqa: E402

TERMS = ("stored_energy", "kinetic_energy", "dissipated_sliding",
         "dissipated_rolling", "dissipated_twisting", "dissipated_damping",
         "dissipated_bond_breakage", "dissipated_fire")

CTT = """subsection Element test
  set Type               = ctt
  set Confining pressure = 50e3
  set Final axial strain = 0.03
  set Output interval    = 20000
end
"""
RUNS = {
    "ctt": CTT,
    "ctt_undamped": CTT + """subsection Contact model
  set Local damping = 0
end
""",
    "oedometric": """subsection Element test
  set Type          = oedometric
  set Stress levels = 100e3, 200e3, 400e3, 800e3
  set Output interval = 20000
end
""",
}


def prm_text(name, sample, directory):
    return (f"subsection Sample\n  set Source     = hdf5\n"
            f"  set Input file = {sample}\nend\n" + RUNS[name] +
            f"subsection Output\n  set Directory      = {directory}\n"
            f"  set Energy balance = true\nend\n")


def last_row(series):
    """The last row by column name (units stripped: scripts/series_io.py)."""
    names, rows = read_table(series)
    if not rows:
        raise ValueError(f"{series}: no rows")
    return dict(zip(names, (float(x) for x in rows[-1])))


def run(build, work, sample, name):
    directory = os.path.join(work, name)
    os.makedirs(directory, exist_ok=True)
    prm = os.path.join(directory, "case.prm")
    series = os.path.join(directory, "out", "series.tsv")
    text = prm_text(name, sample, os.path.join(directory, "out"))
    if not (os.path.exists(series) and os.path.exists(prm)
            and open(prm).read() == text):
        with open(prm, "w") as f:
            f.write(text)
        with open(os.path.join(directory, "log.txt"), "w") as log:
            code = subprocess.call(
                [os.path.join(build, "apps", "femxdem-rve"), prm],
                stdout=log, stderr=subprocess.STDOUT)
        if code != 0:
            raise RuntimeError(f"{name}: femxdem-rve exited {code} "
                               f"(log {directory}/log.txt)")
    return last_row(series)


def main():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", required=True)
    parser.add_argument("--sample")
    parser.add_argument("--work")
    parser.add_argument("--out")
    parser.add_argument("--only", default=",".join(RUNS))
    parser.add_argument("--tolerance", type=float, default=0.01)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    build = os.path.abspath(args.build)
    sample = os.path.abspath(args.sample or os.path.join(
        build, "stability", "sample_150.h5"))
    if not os.path.isfile(sample):
        sys.exit(f"energy_runs.py: --sample '{sample}': no such file "
                 "(benchmarks/stability/run_sweeps.py makes it)")
    names = [n for n in args.only.split(",") if n]
    for n in names:
        if n not in RUNS:
            sys.exit(f"energy_runs.py: unknown run '{n}' "
                     f"(known: {', '.join(RUNS)})")
    work = os.path.abspath(args.work or os.path.join(build, "stability",
                                                     "energy"))
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = {n: pool.submit(run, build, work, sample, n) for n in names}
    rows, status = [], 0
    for n in names:
        try:
            r = futures[n].result()
        except (OSError, ValueError, RuntimeError) as e:
            print(f"energy_runs.py: {e}", file=sys.stderr)
            status = 1
            continue
        w = r["boundary_work"]
        if not w > 0:
            print(f"energy_runs.py: {n}: boundary work {w:g} J, not "
                  "positive", file=sys.stderr)
            status = 1
            continue
        share = r["energy_imbalance"] / w
        ok = abs(share) <= args.tolerance
        if not ok:
            status = 1
        rows.append([n, f"{w:.6g}", f"{r['energy_imbalance']:.6g}",
                     f"{share:.3g}"] + [f"{r[t] / w:.4g}" for t in TERMS] +
                    ["yes" if ok else "NO"])
    columns = (["run", "boundary_work(J)", "imbalance(J)", "imbalance/work"]
               + [f"{t}/work" for t in TERMS] + ["balanced"])
    text = "\t".join(columns) + "\n" + "".join(
        "\t".join(r) + "\n" for r in rows)
    print(text, end="")
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    return status


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Numerical-stability sweeps of the DEM RVE (issue 14 section 1): one
parameter varied at a time on the same sample and element test, one TSV and
one PNG per sweep.

    benchmarks/stability/run_sweeps.py --build build [--sweeps rate,...]
        [--tests ctt,csr] [--work DIR] [--jobs 2] [--smoke] [--sample I|II]

Sweeps (the others at their defaults; femxdem-rve from a saved sample):
  rate      inertial number I = eps_dot d_mean sqrt(rho / p) from 1e-5 to
            1e-1 (the axial strain rate eps_dot set from it at the
            confining pressure); reference: the slowest. For the CSR this
            sets only its stress servo's strain-rate cap
  rate_set  CSR only: the same rates, each stress level approached at the
            axial strain rate eps_dot (Element test/CSR strain rate) with
            sigma_3 = 0.4 sigma_1 held on the way, then equilibrated; the
            curve compared is q(eps_1) over the whole loading and I the
            mean over the approaches
  safety    Time step safety 0.05 ... 0.95 of the critical time step;
            reference: 0.05
  damping   Local damping 0 ... 0.9; reference: the default 0.7
  density   Density scaling 1 ... 100; reference: 1
  floor     the default run with the strain rate changed by 0.5-2 %: the
            chaotic spread of the RVE (floor_fine: the same at Time step
            safety 0.1)
For each run: the peak deviator q_peak and the axial strain at it, the void
ratio and B_N at the end, the mean inertial number of the shearing stage
(the series' own column), steps and wall time; q_peak_dev (relative to the
sweep's reference) and curve_dev (relative L2 of q(eps_1) against the
reference on the reference's strains). Runs are cached in --work (default
<build>/stability): a run directory whose series.tsv (or, for a run that
failed, its exit_code file) exists for the same .prm text is not
repeated. --smoke: two values per sweep, 0.5 % strain (the
ctest stability.sweeps_smoke checks only that the script works).
--expected-failures SWEEP=VALUE[;...]: runs known not to finish (sample
II's undamped CTT and CSR, damping=0: docs/stability.md, "Sample II",
whose isotropic stage cannot reach equilibrium); their failure is
reported but does not make the exit status 1 (a run that then finishes is
reported too). Any other failed run makes it 1.
"""
import argparse
import concurrent.futures
import math
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
# --sample I: the bonded 150-sphere sample of the FEM x DEM cases (bond
# strength 5 MPa, e = 1.035 at 50 kPa); II: the dense sample-II library's
# seed 1 (bond strength 25 MPa, e = 0.72, apps/bvp/samples/dense_II_150.prm).
SAMPLES = {
    "I": dict(prm=os.path.join(ROOT, "apps", "bvp", "samples",
                               "sample_150.prm"),
              file="sample_150.h5", bond_strength=5e6),
    "II": dict(prm=os.path.join(ROOT, "apps", "bvp", "samples",
                                "dense_II_150.prm"),
               file="dense_II_150_s1.h5", bond_strength=25e6),
}
CONFINING = 50e3
DENSITY = 2710.
# Mean diameter of the sample (15-25 um uniform): 20 um.
D_MEAN = 20e-6

SWEEPS = {
    "rate": dict(values=[1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2,
                         1e-1], reference=1e-5, log=True,
                 label="inertial number I (set)"),
    "rate_set": dict(values=[1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2,
                             3e-2, 1e-1], reference=1e-5, log=True,
                     label="inertial number I (CSR strain rate)"),
    "safety": dict(values=[0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 0.95],
                   reference=0.05, log=False,
                   label="Time step safety (fraction of critical)"),
    "damping": dict(values=[0.0, 0.1, 0.3, 0.5, 0.7, 0.9], reference=0.7,
                    log=False, label="Local damping"),
    "density": dict(values=[1, 3, 10, 30, 100], reference=1, log=True,
                    label="Density scaling"),
    # The chaotic floor: the default run with the strain rate changed by
    # 0.5-2 % (a different step sequence, the same physics), at the default
    # Time step safety (0.5) and at 0.1.
    "floor": dict(values=[0.98, 0.99, 0.995, 1.0, 1.005, 1.01, 1.02],
                  reference=1.0, log=False,
                  label="strain rate / that of I = 1e-3 (safety 0.5)"),
    "floor_fine": dict(values=[0.98, 0.99, 0.995, 1.0, 1.005, 1.01, 1.02],
                       reference=1.0, log=False,
                       label="strain rate / that of I = 1e-3 (safety 0.1)"),
}
SMOKE = {"rate": [1e-3, 1e-2], "rate_set": [1e-3, 1e-2], "safety": [0.25, 0.5],
         "damping": [0.5, 0.7], "density": [1, 10], "floor": [1.0, 1.01],
         "floor_fine": [1.0, 1.01]}
# The rate of the other sweeps: I = 1e-3 (spec 2.5's quasi-static limit).
BASE_INERTIAL = 1e-3


def strain_rate(inertial_number):
    return inertial_number / (D_MEAN * math.sqrt(DENSITY / CONFINING))


def prm_text(sample, test, sweep, value, final_strain, directory,
             bond_strength=5e6):
    numerics, contact = [], []
    inertial = value if sweep in ("rate", "rate_set") else BASE_INERTIAL
    rate = strain_rate(inertial)
    if sweep in ("floor", "floor_fine"):
        rate *= value
    if sweep == "floor_fine":
        numerics.append("  set Time step safety = 0.1")
    if sweep == "safety":
        numerics.append(f"  set Time step safety = {value!r}")
    if sweep == "density":
        numerics.append(f"  set Density scaling = {value!r}")
    if sweep == "damping":
        contact.append(f"  set Local damping = {value!r}")
    # The sample's contact model (its bond strength).
    contact.append(f"  set Bond compressive strength = {bond_strength!r}")
    test_lines = [f"  set Type = {test}",
                  f"  set Axial strain rate = {rate!r}",
                  f"  set Final axial strain = {final_strain!r}",
                  # about 90 rows at I >= 1e-3, whatever the rate
                  "  set Output interval = "
                  f"{max(5, min(500, int(500 * BASE_INERTIAL / inertial)))}"]
    if test == "ctt":
        test_lines.append(f"  set Confining pressure = {CONFINING!r}")
        # The lateral stress servo must be able to follow the axial rate
        # (its default cap is 200 1/s): at most 5x the axial rate.
        if 5 * rate > 200.:
            test_lines.append(f"  set Maximum strain rate = {5 * rate!r}")
    elif sweep == "rate_set":
        # Each level approached at the set axial rate, the lateral servo
        # allowed 5x that rate (at least its default cap).
        test_lines += ["  set Stress ratio = 0.4",
                       "  set Stress levels = 50e3, 100e3, 200e3",
                       f"  set CSR strain rate = {rate!r}",
                       f"  set Maximum strain rate = {max(200., 5 * rate)!r}"]
    else:
        # CSR is stress-driven (spec: the stress levels); its rate is the
        # strain-rate cap of the servo.
        test_lines += ["  set Stress ratio = 0.4",
                       "  set Stress levels = 50e3, 100e3, 200e3",
                       f"  set Maximum strain rate = {rate!r}"]
    return "\n".join(
        ["# benchmarks/stability/run_sweeps.py: "
         f"sweep {sweep} = {value!r}, {test}",
         "subsection Contact model"] + contact + ["end",
         "subsection Numerics"] + numerics + ["end",
         "subsection Sample", "  set Source = hdf5",
         f"  set Input file = {sample}", "end",
         "subsection Element test"] + test_lines + ["end",
         "subsection Output", f"  set Directory = {directory}",
         "  set Test mode = true", "end", ""])


def read_series(path):
    """The rows of a femxdem-rve series as an array (columns by position:
    the '#' comments and the header row skipped)."""
    rows = [line.split("\t") for line in open(path)
            if line.strip() and not line.startswith("#")]
    if rows and not rows[0][0][:1].isdigit():
        rows = rows[1:]  # the header row (docs/outputs.md)
    if not rows:
        raise ValueError(f"{path}: no rows")
    return np.array([[float(x) for x in r] for r in rows])


def run_one(build, work, sample, test, sweep, value, final_strain,
            bond_strength):
    directory = os.path.join(work, test, sweep, f"{value:g}")
    os.makedirs(directory, exist_ok=True)
    text = prm_text(sample, test, sweep, value, final_strain, directory,
                    bond_strength)
    prm = os.path.join(directory, "case.prm")
    series = os.path.join(directory, "series.tsv")
    failed = os.path.join(directory, "exit_code")
    # Cached: the same .prm finished (its series) or failed (its exit code
    # kept: a run that cannot finish, such as sample II's undamped one, is
    # not repeated either).
    if (os.path.exists(prm) and open(prm).read() == text
            and (os.path.exists(series) or os.path.exists(failed))):
        return directory
    if os.path.exists(failed):
        os.remove(failed)
    with open(prm, "w") as f:
        f.write(text)
    start = time.time()
    with open(os.path.join(directory, "log.txt"), "w") as out:
        code = subprocess.call([os.path.join(build, "apps", "femxdem-rve"),
                                prm], stdout=out, stderr=subprocess.STDOUT)
    with open(os.path.join(directory, "wall_time"), "w") as f:
        f.write(f"{time.time() - start:.3f}\n")
    if code != 0:
        if os.path.exists(series):
            os.remove(series)
        with open(failed, "w") as f:
            f.write(f"{code}\n")
    print(f"  {test} {sweep:8s} {value:<8g} exit {code} "
          f"{time.time() - start:7.1f} s", flush=True)
    return directory


# Series columns (0-based) of femxdem-rve.
STAGE, STEP, EPS1, P, Q, E, BN, INERTIAL = 0, 1, 3, 11, 12, 13, 14, 19


def measures(directory, whole_loading=False):
    s = read_series(os.path.join(directory, "series.tsv"))
    # The last stage (CTT: the shearing; CSR: the last stress level), or
    # (whole_loading: CSR at a set rate) every row after the initial one.
    shear = s[s[:, STAGE] >= 1] if whole_loading else \
        s[s[:, STAGE] == s[:, STAGE].max()]
    # The mean inertial number: over the shearing, or over the approaches
    # (odd stages) of a CSR at a set rate.
    loading = shear[shear[:, STAGE] % 2 == 1] if whole_loading else shear[1:]
    k = int(np.argmax(shear[:, Q]))
    wall = float(open(os.path.join(directory, "wall_time")).read())
    return dict(q_peak=shear[k, Q], eps_at_peak=shear[k, EPS1],
                e_end=shear[-1, E], B_N_end=shear[-1, BN],
                inertial_number=float(np.mean(loading[:, INERTIAL]))
                if len(loading) > 0 else math.nan,
                steps=s[-1, STEP] - s[0, STEP], wall_s=wall,
                curve=(shear[:, EPS1], shear[:, Q]),
                p_e=(s[:, P], s[:, E]))


def curve_deviation(curve, reference):
    eps_r, q_r = reference
    eps, q = curve
    grid = eps_r[(eps_r >= eps.min()) & (eps_r <= eps.max())]
    if len(grid) < 2:
        return math.nan
    qi = np.interp(grid, eps, q)
    qr = np.interp(grid, eps_r, q_r)
    return float(np.sqrt(np.mean((qi - qr) ** 2)) /
                 np.sqrt(np.mean(qr ** 2)))


def plot(sweep, test, rows, spec, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for r in rows:
        eps, q = r["curve"]
        a.plot(100 * eps, q / 1e3, label=f"{r['value']:g}",
               lw=2.2 if r["value"] == spec["reference"] else 1.0)
    a.set_xlabel("axial strain [%]")
    a.set_ylabel("q [kPa]")
    a.set_title(f"{test.upper()}: q against axial strain, {sweep} sweep")
    if test == "csr":
        a.clear()
        for r in rows:
            a.plot(r["p_e"][0] / 1e3, r["p_e"][1], label=f"{r['value']:g}",
                   lw=2.2 if r["value"] == spec["reference"] else 1.0)
        a.set_xscale("log")
        a.set_xlabel("p [kPa]")
        a.set_ylabel("void ratio e")
        a.set_title(f"CSR (q/p = 0.4): e against p, {sweep} sweep")
    a.legend(title=spec["label"], fontsize=7)
    x = [r["value"] for r in rows]
    if test == "ctt":
        b.plot(x, [100 * r["q_peak_dev"] for r in rows], "o-",
               label="q_peak vs reference [%]")
        b.plot(x, [100 * r["curve_dev"] for r in rows], "s--",
               label="q(ε) L2 vs reference [%]")
    else:
        b.plot(x, [100 * r["e_dev"] for r in rows], "o-",
               label="100 Δe at the end")
        if sweep == "rate_set":
            b.plot(x, [100 * r["curve_dev"] for r in rows], "s--",
                   label="q(ε) L2 over the loading vs reference [%]")
    b.plot(x, [100 * r["B_N_dev"] for r in rows], "^:",
           label="100 ΔB_N at the end")
    b.axhline(2, color="grey", lw=0.8)
    b.axhline(-2, color="grey", lw=0.8)
    if spec["log"]:
        b.set_xscale("log")
    b.set_xlabel(spec["label"])
    b.set_ylabel("deviation from the reference run")
    b.set_title("±2 % band in grey")
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", required=True)
    parser.add_argument("--sweeps",
                        default="rate,safety,damping,density,floor,floor_fine")
    parser.add_argument("--tests", default="ctt")
    parser.add_argument("--work")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--final-strain", type=float, default=0.03)
    parser.add_argument("--smoke", action="store_true")
    parser.add_argument("--expected-failures", default="",
                        help="SWEEP=VALUE[;...]: runs expected to fail")
    parser.add_argument("--sample", choices=tuple(SAMPLES), default="I",
                        help="I: sample_150 (default); II: dense sample II "
                             "(its runs in <work>/sample_II)")
    args = parser.parse_args()
    build = os.path.abspath(args.build)
    work = os.path.abspath(args.work or os.path.join(build, "stability"))
    if args.sample != "I":
        work = os.path.join(work, "sample_" + args.sample)
    chosen = SAMPLES[args.sample]
    os.makedirs(work, exist_ok=True)
    final = 0.005 if args.smoke else args.final_strain
    sweeps = args.sweeps.split(",")
    for name in sweeps:
        if name not in SWEEPS:
            sys.exit(f"run_sweeps.py: unknown sweep '{name}' (known: "
                     f"{', '.join(SWEEPS)})")
    expected = set()
    for item in filter(None, args.expected_failures.split(";")):
        name, _, value = item.partition("=")
        try:
            if name not in SWEEPS:
                raise ValueError
            expected.add((name, float(value)))
        except ValueError:
            sys.exit(f"run_sweeps.py: --expected-failures '{item}': not "
                     "SWEEP=VALUE with a known sweep")
    tests = args.tests.split(",")
    for t in tests:
        if t not in ("ctt", "csr"):
            sys.exit(f"run_sweeps.py: unknown test '{t}' (ctt, csr)")
    if "rate_set" in sweeps and tests != ["csr"]:
        sys.exit("run_sweeps.py: the rate_set sweep is for --tests csr only")
    # The sample: its apps/bvp/samples/*.prm prepared in the work folder.
    sample = os.path.join(work, chosen["file"])
    if not os.path.exists(sample):
        with open(chosen["prm"]) as f:
            text = f.read().replace("set Directory = .",
                                    f"set Directory = {work}")
        prm = os.path.join(work, os.path.basename(chosen["prm"]))
        with open(prm, "w") as f:
            f.write(text)
        subprocess.check_call([os.path.join(build, "apps", "femxdem-rve"),
                               prm], cwd=work, stdout=subprocess.DEVNULL)
    jobs = []
    for test in tests:
        for sweep in sweeps:
            spec = SWEEPS[sweep]
            values = SMOKE[sweep] if args.smoke else spec["values"]
            for v in values:
                jobs.append((test, sweep, v))
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        directories = list(pool.map(
            lambda j: run_one(build, work, sample, j[0], j[1], j[2], final,
                              chosen["bond_strength"]),
            jobs))
    done = dict(zip(jobs, directories))
    status = 0
    for test in tests:
        for sweep in sweeps:
            spec = dict(SWEEPS[sweep])
            values = SMOKE[sweep] if args.smoke else spec["values"]
            if spec["reference"] not in values:
                spec["reference"] = values[0]
            rows = []
            for v in values:
                try:
                    r = measures(done[(test, sweep, v)],
                                 whole_loading=sweep == "rate_set")
                except (OSError, ValueError) as e:
                    if (sweep, float(v)) in expected:
                        print(f"  {test} {sweep} {v:g}: failed, as expected "
                              f"({e})")
                    else:
                        print(f"  {test} {sweep} {v:g}: failed ({e})")
                        status = 1
                    continue
                if (sweep, float(v)) in expected:
                    print(f"  {test} {sweep} {v:g}: finished, although "
                          "expected to fail")
                r["value"] = v
                rows.append(r)
            ref = next((r for r in rows if r["value"] == spec["reference"]),
                       None)
            if ref is None:
                status = 1
                continue
            for r in rows:
                r["q_peak_dev"] = r["q_peak"] / ref["q_peak"] - 1
                r["curve_dev"] = curve_deviation(r["curve"], ref["curve"])
                r["e_dev"] = r["e_end"] - ref["e_end"]
                r["B_N_dev"] = r["B_N_end"] - ref["B_N_end"]
            columns = ("value", "inertial_number", "q_peak", "q_peak_dev",
                       "eps_at_peak", "curve_dev", "e_end", "e_dev",
                       "B_N_end", "B_N_dev", "steps", "wall_s")
            out = os.path.join(work, f"{test}_{sweep}.tsv")
            with open(out, "w") as f:
                f.write("\t".join(("sweep",) + columns) + "\n")
                for r in rows:
                    f.write("\t".join([sweep] + [f"{r[c]:.6g}"
                                                 for c in columns]) + "\n")
            plot(sweep, test, rows, spec, os.path.join(work,
                                                       f"{test}_{sweep}.png"))
            print(f"wrote {out} and {test}_{sweep}.png ({len(rows)} runs)")
    return status


if __name__ == "__main__":
    sys.exit(main())

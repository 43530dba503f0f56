#!/usr/bin/python3
"""Extreme and hostile inputs (issue 14, section 3): each run must either end
with finite results or stop with a message that names the cause; never a
crash (signal), a hang (the time limit), or a NaN/inf in an output table.

    benchmarks/stability/extreme_inputs.py --build build [--out DIR]
        [--only NAME,NAME] [--timeout SECONDS] [--sample SAMPLE.h5]

Writes DIR/extreme_inputs.tsv (one row per case: name, outcome, exit code,
wall time, the message or the last progress line, the tables checked) and
prints a summary; exit code 1 if any case crashed, hung or wrote a NaN.
Outcomes: 'finished' (exit 0, finite tables), 'refused' (exit != 0 and the
expected cause named in the output), and the failures 'crash', 'hang',
'nan in <file>', 'vague' (exit != 0 without the expected words).
"""
import argparse
import math
import os
import re
import subprocess
import sys
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
OVERRIDE = os.path.join(ROOT, "scripts", "prm_override.py")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from series_io import read_table  # noqa: E402

# RVE mode: a small CTT whose inputs are pushed to an extreme. Base: 200
# spheres, compacted and sheared to 1 % axial strain.
RVE_BASE = {"Sample/Source": "generate", "Sample/Number of particles": "200",
            "Sample/Seed": "3", "Sample/K0 vertical stress": "0",
            "Element test/Type": "ctt",
            "Element test/Final axial strain": "0.01",
            "Element test/Output interval": "500",
            "Output/Test mode": "true"}

# name: (app, base prm, settings, regex of an acceptable refusal message or
# None if the run must finish)
CASES = {
    "confinement 1 Pa": (
        "rve", None,
        {"Sample/Preparation pressure": "1",
         "Element test/Confining pressure": "1"},
        r"did not reach equilibrium within \d+ steps: at the end p ="),
    "confinement 100 MPa": (
        "rve", None,
        {"Sample/Preparation pressure": "1e8",
         "Element test/Confining pressure": "1e8"},
        r"non-positive moduli .* the packing is not elastic"),
    "size ratio 10 (400 spheres)": (
        "rve", None,
        {"Sample/Minimum diameter": "5e-6", "Sample/Maximum diameter": "50e-6",
         "Sample/Number of particles": "400"},
        r"too few for a periodic RVE.*twice the largest diameter"),
    "size ratio 10 (2000 spheres)": (
        "rve", None,
        {"Sample/Minimum diameter": "5e-6", "Sample/Maximum diameter": "50e-6",
         "Sample/Number of particles": "2000"},
        None),
    "zero friction": (
        "rve", None,
        {"Contact model/Friction coefficient": "0",
         "Sample/Preparation friction": "0"},
        None),
    "bonds 1000x stronger": (
        "rve", None,
        {"Contact model/Bond compressive strength": "5e9"},
        None),
    "pressure beyond strength": (
        "bvp", "apps/bvp/strip_footing_von_mises.prm",
        {"Boundary conditions/Dirichlet boundaries":
             "0: x; 1: x; 2: y; 3: y; 4: xyz",
         "Boundary conditions/Pressures": "6: 1e8",
         "Output/VTU": "false", "Output/Checkpoint every": "1"},
        # A pressure constant in time fails the first step at any size: one
        # try at the Minimum step, then the load is named (issue 13).
        r"cut below Minimum step|The loads Pressures '6: 1e8' do not "
        r"depend on time"),
    # A DEM material loaded past its peak by a pressure ramp (load control
    # cannot follow the softening): the run must stop at the Minimum step
    # with a message, its outputs and checkpoint kept.
    "DEM pressure ramp beyond strength": (
        "bvp", "apps/bvp/cases/cube_element/ctt.prm",
        {"Boundary conditions/Dirichlet boundaries": "0: x; 2: y; 4: z",
         "Boundary conditions/Pressures": "1: 50e3; 3: 50e3; 5: 50e3 + 400e3*t",
         "Output/VTU": "false", "Output/Checkpoint every": "1",
         "Material 0/dem rve/History points": ""},
        r"cut below Minimum step"),
    "ramp that inverts an element": (
        "bvp", "apps/bvp/cases/cube_element/ctt.prm",
        {"Boundary conditions/Dirichlet boundaries":
             "0: x; 2: y; 4: z; 5: z: -2*t",
         "Material 0/dem rve/Maximum strain per step": "1e-3",
         "Material 0/dem rve/Relaxation steps": "0",
         "Material 0/dem rve/Relaxation method": "damped",
         "Time stepping/Initial step": "0.05",
         "Time stepping/Maximum step": "0.1",
         "Output/VTU": "false", "Output/Checkpoint every": "1",
         "Material 0/dem rve/History points": ""},
        r"cut below Minimum step|inverts or collapses"),
}


# Columns whose nan is a defined 'undefined' (docs/outputs.md).
UNDEFINED_SOMETIMES = ("B_sigma", "eta_f")
ENERGY = ("boundary_work", "stored_energy", "kinetic_energy", "dissipated_",
          "energy_imbalance")


def tables_with_nan(directory):
    """The .tsv files under directory that hold a NaN or inf cell. Every
    column of every table is checked but those whose value is undefined by
    definition in some rows, written as nan (docs/outputs.md): B_sigma and
    eta_f (of a point where p <= 0, or before the envelope applies) in any
    table, and the energy columns of an RVE series' row 0."""
    bad, checked = [], 0
    for base, _, files in os.walk(directory):
        for f in files:
            if not f.endswith(".tsv"):
                continue
            checked += 1
            path = os.path.join(base, f)
            try:
                header, rows = read_table(path)  # bare column names
            except SystemExit:
                continue  # no column names: an empty table, nothing to check
            for cells in rows:
                steps = [x for n, x in zip(header, cells) if n == "step"]
                first_row = steps == ["0"]
                if any(not math.isfinite(float(x)) for name, x in
                       zip(header, cells)
                       if not name.startswith(UNDEFINED_SOMETIMES)
                       and not (first_row and name.startswith(ENERGY))
                       and re.fullmatch(r"[-+]?(nan|inf|[0-9.eE+-]+)",
                                        x.strip(), re.I)):
                    bad.append(os.path.relpath(path, directory))
                    break
    return bad, checked


def run_case(build, out, name, case, timeout, sample):
    app, base, settings, refusal = case
    safe = re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_")
    directory = os.path.join(out, safe)
    os.makedirs(directory, exist_ok=True)
    prm = os.path.join(out, safe + ".prm")
    if app == "rve":
        source = os.path.join(ROOT, "apps", "rve_element_test",
                              "triaxial_drained.prm")
        values = {**RVE_BASE, **settings, "Output/Directory": directory,
                  "Sample/Save sample": ""}
        binary = os.path.join(build, "apps", "femxdem-rve")
    else:
        source = os.path.join(ROOT, base)
        values = {**settings, "Output/Directory": directory}
        if sample and any(k.startswith("Material 0/dem rve/") for k in values):
            values["Material 0/dem rve/Sample files"] = os.path.abspath(sample)
        binary = os.path.join(build, "apps", "femxdem-bvp")
    subprocess.check_call([sys.executable, OVERRIDE, source, prm] +
                          [f"{k}={v}" for k, v in values.items()])
    command = [binary, prm] if app == "rve" else [binary, "--threads", "2",
                                                  prm]
    start = time.time()
    try:
        p = subprocess.run(command, capture_output=True, text=True,
                           timeout=timeout, cwd=out)
        code, text = p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired as e:
        code = None
        text = (e.stdout or b"").decode(errors="replace") if isinstance(
            e.stdout, bytes) else (e.stdout or "")
    wall = time.time() - start
    bad, checked = tables_with_nan(directory)
    lines = [l for l in text.strip().splitlines() if l.strip()]
    message = next((l for l in reversed(lines) if "error" in l.lower()),
                   lines[-1] if lines else "")
    if code is None:
        outcome = "hang"
    elif code < 0:
        outcome = "crash"
    elif bad:
        outcome = "nan in " + ", ".join(bad)
    elif code == 0:
        outcome = "finished"
    elif refusal and re.search(refusal, text, re.I):
        outcome = "refused"
    else:
        outcome = "vague"
    return {"case": name, "outcome": outcome, "exit": code,
            "wall(s)": round(wall, 1), "tables checked": checked,
            "message": message.replace("\t", " ")[:300]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", required=True)
    parser.add_argument("--out", default=None)
    parser.add_argument("--only", default="")
    # The slowest case, the DEM pressure ramp, took 407 s on the idle
    # 2-core machine and went past 600 s beside a two-thread run
    # (2026-12-18): the limit that calls a run a hang is 1800 s.
    parser.add_argument("--timeout", type=float, default=1800)
    parser.add_argument("--sample", default="",
                        help="the 150-sphere sample for the FEM x DEM cases "
                             "(default: the shipped case's "
                             "apps/bvp/samples/sample_150.h5)")
    args = parser.parse_args()
    build = os.path.abspath(args.build)
    out = os.path.abspath(args.out or os.path.join(build, "extreme_inputs"))
    os.makedirs(out, exist_ok=True)
    only = [s for s in args.only.split(",") if s]
    for s in only:
        if s not in CASES:
            sys.exit(f"extreme_inputs.py: unknown case '{s}' (known: "
                     + ", ".join(CASES) + ")")
    rows = []
    for name, case in CASES.items():
        if only and name not in only:
            continue
        r = run_case(build, out, name, case, args.timeout, args.sample)
        print(f"  {name:30s} {r['outcome']:10s} exit {r['exit']} "
              f"{r['wall(s)']:7.1f} s  {r['message'][:100]}", flush=True)
        rows.append(r)
    columns = ("case", "outcome", "exit", "wall(s)", "tables checked",
               "message")
    tsv = os.path.join(out, "extreme_inputs.tsv")
    with open(tsv + ".tmp", "w") as f:
        f.write("\t".join(columns) + "\n")
        for r in rows:
            f.write("\t".join(str(r[c]) for c in columns) + "\n")
    os.replace(tsv + ".tmp", tsv)
    failed = [r for r in rows if r["outcome"] not in ("finished", "refused")]
    print(f"wrote {tsv}: {len(rows) - len(failed)} of {len(rows)} cases "
          "finished or refused with the cause named")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

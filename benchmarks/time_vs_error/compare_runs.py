#!/usr/bin/python3
"""Error measures of femxdem-bvp runs against another run of the same case.

    compare_runs.py <case> <reference run dir> <run dir> [<run dir> ...]

<case> is one of run_grid.py's CASES (it names the load column and the
sign); every directory is a femxdem-bvp output folder with
load_displacement.tsv and Gauss-point data (Output/Gauss point data = true).
Prints, per run, its peak load and, against the reference run, the peak and
L2 curve errors and the RMS B_sigma and stress differences at t = 1/4, 1/2,
3/4, 1 of the reference's End time (from its parameters.prm; run_grid.errors()). Used for the ensembles of
benchmarks/time_vs_error/README.md ("Acceptance ..." section), where the
reference is another run (the shipped default), not a converged reference.
A reference that stopped before its End time is compared over its own time
range only (peak and curve up to its last step, fields at the fixed times
it reached); a line says so.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_grid  # noqa: E402

if len(sys.argv) < 4 or sys.argv[1] not in run_grid.CASES:
    sys.exit(__doc__.strip().split("\n\n")[1] +
             f"\n(cases: {', '.join(run_grid.CASES)})")
case, reference = sys.argv[1], sys.argv[2]
with open(os.path.join(reference, "parameters.prm")) as f:
    end_time = float(run_grid.value_of(f.read(), "Time stepping/End time"))
t_ref, _ = run_grid.load_curve(reference, case)
until = None
if t_ref[-1] < end_time * (1 - 1e-9):
    until = float(t_ref[-1])
    print(f"reference stopped at t = {until:g} of {end_time:g}: compared over "
          f"t <= {until:g} (fields at the fixed times up to there)")
for d in sys.argv[3:]:
    e = run_grid.errors(d, reference, case, end_time, until)
    print(f"{os.path.basename(os.path.normpath(d)):16s} peak={e['peak']:.2f} "
          f"peak_err={100 * e['peak_error']:.2f}% "
          f"curve={100 * e['curve_error']:.2f}% "
          f"B_sigma_rms={e['B_sigma_rms']:.3f} stress_rms={e['stress_rms']:.3f}")

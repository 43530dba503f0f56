#!/usr/bin/python3
"""bench_smoke: the time-vs-error benchmark runs its smoke grid (cube case
to t = 0.05: reference, default, old default, BFGS) and writes complete rows
and plots.
Checks only that the machinery works, not the figures.
    check_time_vs_error_smoke.py <build dir> <sample.h5> <work dir>"""
import csv
import math
import os
import subprocess
import sys

build, sample, work = sys.argv[1:4]
root = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
script = os.path.join(root, "benchmarks", "time_vs_error", "run_grid.py")
out = os.path.join(work, "smoke.tsv")
if os.path.exists(out):
    os.remove(out)
subprocess.check_call([sys.executable, script, "--build", build, "--grid",
                       "smoke", "--cases", "cube", "--end-time", "0.05",
                       "--work", work, "--out", out, "--rerun", "--set",
                       "Material 0/dem rve/Sample files=" + sample])
rows = list(csv.DictReader(open(out), delimiter="\t"))
labels = [r["label"] for r in rows]
assert labels == ["reference", "default", "old default", "bfgs"], labels
numeric = ("wall_time(s)", "cpu_time(s)", "steps", "newton_iterations",
           "evaluations", "dem_particle_steps", "rve_full", "peak",
           "peak_error", "curve_error", "B_sigma_rms", "B_sigma_max",
           "eps_d_p_rms", "eps_d_p_max", "stress_rms", "stress_max")
for r in rows:
    assert r["completed"] == "1", r
    for c in numeric:
        v = float(r[c])
        assert math.isfinite(v) and v >= 0, (r["label"], c, r[c])
    for c in ("wall_time(s)", "steps", "newton_iterations",
              "dem_particle_steps", "rve_full", "peak"):
        assert float(r[c]) > 0, (r["label"], c, r[c])
ref = rows[0]
for c in ("peak_error", "curve_error", "B_sigma_rms", "stress_rms"):
    assert float(ref[c]) == 0, ("reference against itself", c, ref[c])
# The default is a different run: its stress differs from the reference's;
# the old default (BASE: no relaxation) differs from the shipped one.
assert float(rows[1]["stress_rms"]) > 0, rows[1]
assert float(rows[1]["dem_particle_steps"]) != \
    float(rows[2]["dem_particle_steps"]), (rows[1], rows[2])
subprocess.check_call([sys.executable,
                       os.path.join(os.path.dirname(script), "plot_pareto.py"),
                       out, os.path.join(work, "smoke_")])
for m in ("peak_error", "B_sigma_rms"):
    png = os.path.join(work, f"smoke_cube_{m}.png")
    assert os.path.getsize(png) > 1000, png
print("time_vs_error smoke grid: 4 complete rows and 2 plots")

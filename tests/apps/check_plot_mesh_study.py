#!/usr/bin/python3
"""ctest app.plot_mesh_study: benchmarks/stability/plot_mesh_study.py on two
synthetic runs of one mesh (run folders) and a load table of another: it
writes the PNG, prints each curve's peak (the largest compression, F_z_5
being negative in compression) and its end load, and refuses a folder
without a load table and a table without F_z_5, naming them.
    check_plot_mesh_study.py"""
import os
import subprocess
import sys
import tempfile

root = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
script = os.path.join(root, "benchmarks", "stability", "plot_mesh_study.py")
work = tempfile.mkdtemp()


def table(path, loads, columns="time\tu_z_5[m]\tF_z_5[N]"):
    with open(path, "w") as f:
        f.write(f"# synthetic\n{columns}\n")
        for k, v in enumerate(loads):
            f.write(f"{0.1 * k:g}\t{-1e-4 * k:g}\t{-v:g}\n")


for name, loads in (("m316", [0, 150, 210, 190, 180]),
                    ("m316_x0.98", [0, 140, 205, 200, 196])):
    os.makedirs(os.path.join(work, name))
    table(os.path.join(work, name, "load_displacement.tsv"), loads)
table(os.path.join(work, "fine.tsv"), [0, 160, 194, 150])
png = os.path.join(work, "out.png")
r = subprocess.run([sys.executable, script, os.path.join(work, "m316"),
                    os.path.join(work, "m316_x0.98"),
                    "m6112=" + os.path.join(work, "fine.tsv"), "--png", png],
                   capture_output=True, text=True)
assert r.returncode == 0, r
out = r.stdout
assert "m316\tpeak 210.0 N at t = 0.2\tend 180.0 N at t = 0.4" in out, out
assert "m316_x0.98\tpeak 205.0 N at t = 0.2\tend 196.0 N" in out, out
assert "m6112\tpeak 194.0 N at t = 0.2\tend 150.0 N at t = 0.3" in out, out
assert os.path.getsize(png) > 1000
os.makedirs(os.path.join(work, "empty"))
table(os.path.join(work, "bad.tsv"), [0, 1], columns="time\tu_z_5[m]\tF_x_5[N]")
for arg, text in ((os.path.join(work, "empty"), "no load table"),
                  ("x=" + os.path.join(work, "bad.tsv"), "no time and F_z_5")):
    r = subprocess.run([sys.executable, script, arg, "--png", png],
                       capture_output=True, text=True)
    assert r.returncode != 0 and text in r.stderr, (arg, r)
print("PLOT_MESH_STUDY_OK")

#!/usr/bin/python3
"""Mesh dependence of the plane-strain biaxial FEM x DEM case in softening
(issue 14, section 2; docs/stability.md "Mesh refinement").

    benchmarks/stability/mesh_study.py --build build [--work DIR] [--meshes 2,1,4;3,1,6;4,1,8]
        [--step-factors 1,0.98,1.02] [--threads 2]

Runs apps/bvp/cases/plane_strain_biaxial/small.prm (the dense sample-II
library; make it first: apps/bvp/samples/make_library.sh build/apps/femxdem-rve
apps/bvp/samples/dense_II_150.prm 4) on each mesh with the recommended
settings (300 FIRE steps, BFGS at 1e-2, sample-moduli tangent), Gauss-point
data every 4 steps, and writes one row per mesh: cells, RVEs, element size
h_x [m], wall time, Newton iterations, peak platen load F_z (id 5) [N] and
its time, the load at the end, the post-peak drop (1 - end / peak), and the
band measures at the end: the fraction of Gauss points (= of the volume, the
cells being equal) whose eps_d^p exceeds half the largest, and that fraction
times the width W (an equivalent band width w = f W for a band across the
specimen), and w / h_x. A band whose width follows the mesh has w / h_x
constant; a material length would keep w constant.

--step-factors runs each mesh again with its load step (Initial and Maximum
step) times each factor: runs that differ only in their step sequence, whose
spread is the chaotic floor that a mesh effect must exceed to be seen
(column step_factor; 1 is the case's own step).
"""
import argparse
import glob
import os
import subprocess
import sys
import time

import h5py
import numpy

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from prm_override import override  # noqa: E402
from series_io import column_name  # noqa: E402

CASE = os.path.join(ROOT, "apps/bvp/cases/plane_strain_biaxial/small.prm")
WIDTH = 0.04
DEM = "Material 0/dem rve/"
SETTINGS = {DEM + "Relaxation method": "FIRE", DEM + "Relaxation steps": "300",
            DEM + "Tangent": "sample moduli", "Newton/Variant": "BFGS",
            "Newton/Residual tolerance": "1e-2", "Output/VTU": "false",
            "Output/Every": "4", "Output/Checkpoint every": "0",
            DEM + "History points": ""}


def case_step(which):
    """The case's own Time stepping/<which> step (Initial or Maximum)."""
    for line in open(CASE):
        words = line.split()
        if words[:3] == ["set", which, "step"]:
            return float(words[-1])
    sys.exit(f"mesh_study.py: no {which} step in {CASE}")


def run(build, work, mesh, factor=1.0, threads=2):
    name = "m" + "".join(mesh.replace(" ", "").split(","))
    if factor != 1.0:
        name += f"_x{factor:g}"
    directory = os.path.join(work, name)
    stats = os.path.join(directory, "run_statistics.tsv")
    if not os.path.exists(stats):
        settings = {**SETTINGS, "Mesh/Subdivisions": mesh,
                    "Output/Directory": directory}
        if factor != 1.0:
            for which in ("Initial", "Maximum"):
                settings[f"Time stepping/{which} step"] = f"{case_step(which) * factor:.10g}"
        text = override(open(CASE).read(), settings, os.path.dirname(CASE))
        prm = os.path.join(work, name + ".prm")
        open(prm, "w").write(text)
        start = time.time()
        with open(os.path.join(work, name + ".log"), "w") as log:
            code = subprocess.call([os.path.join(build, "apps", "femxdem-bvp"),
                                    "--threads", str(threads), prm], stdout=log,
                                   stderr=subprocess.STDOUT)
        print(f"  {name}: exit {code}, {time.time() - start:.1f} s", flush=True)
        if code != 0:
            return None
    return name, directory


def table(path):
    """Bare column names (series_io.column_name: any femxdem-bvp's headings)
    and the rows as floats."""
    rows = [l.rstrip("\n").split("\t") for l in open(path) if not l.startswith("#")]
    return [column_name(h) for h in rows[0]], [[float(v) for v in r] for r in rows[1:]]


def platen_load(path):
    """Time and the platen load F_z on boundary id 5 (compression positive)
    of a run's load_displacement.tsv; None where the file lacks them."""
    head, rows = table(path)
    if "F_z_5" not in head or "time" not in head or not rows:
        return None
    return (numpy.array([r[head.index("time")] for r in rows]),
            -numpy.array([r[head.index("F_z_5")] for r in rows]))


def measures(name, directory, mesh, factor=1.0):
    nx, ny, nz = (int(v) for v in mesh.split(","))
    t, f = platen_load(os.path.join(directory, "load_displacement.tsv"))
    k = int(numpy.argmax(f))
    shead, srows = table(os.path.join(directory, "run_statistics.tsv"))
    stat = dict(zip(shead, srows[0]))
    last = sorted(glob.glob(os.path.join(directory, "gauss_points_*.h5")))[-1]
    with h5py.File(last, "r") as g:
        e = numpy.array(g["eps_d_p"])
    band = float(numpy.mean(e > 0.5 * e.max()))
    h = WIDTH / nx
    return {"mesh": mesh.replace(" ", ""), "step_factor": factor,
            "cells": nx * ny * nz,
            "rves": nx * ny * nz * 8, "h_x[m]": h,
            "wall_time[s]": stat["wall_time"],
            "newton_iterations": stat["newton_iterations"],
            "peak[N]": f[k], "t_peak": t[k], "end[N]": f[-1],
            "drop": 1 - f[-1] / f[k], "max_eps_d_p": float(e.max()),
            "band_fraction": band, "band_width[m]": band * WIDTH,
            "band_width/h": band * WIDTH / h}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--build", required=True)
    p.add_argument("--work", default=None)
    p.add_argument("--meshes", default="2,1,4;3,1,6;4,1,8")
    p.add_argument("--out", default=None)
    p.add_argument("--step-factors", default="1",
                   help="load-step factors per mesh, comma separated (floor runs)")
    p.add_argument("--threads", type=int, default=2)
    a = p.parse_args()
    try:
        factors = [float(v) for v in a.step_factors.split(",")]
    except ValueError:
        sys.exit(f"mesh_study.py: --step-factors '{a.step_factors}' is not a "
                 "comma-separated list of numbers")
    if not factors or min(factors) <= 0:
        sys.exit(f"mesh_study.py: --step-factors '{a.step_factors}' must be positive")
    build = os.path.abspath(a.build)
    work = os.path.abspath(a.work or os.path.join(build, "mesh_study"))
    os.makedirs(work, exist_ok=True)
    for s in range(1, 5):
        if not os.path.exists(os.path.join(ROOT, f"apps/bvp/samples/dense_II_150_s{s}.h5")):
            sys.exit("mesh_study.py: the dense sample-II library is missing; make it "
                     "with apps/bvp/samples/make_library.sh (see --help)")
    rows = []
    for mesh in a.meshes.split(";"):
        for factor in factors:
            r = run(build, work, mesh, factor, a.threads)
            if r is None:
                sys.exit(f"mesh_study.py: the run on mesh {mesh} (step x {factor:g}) "
                         f"failed (its log is in {work})")
            rows.append(measures(r[0], r[1], mesh, factor))
    out = a.out or os.path.join(work, "mesh_study.tsv")
    cols = list(rows[0])
    with open(out + ".tmp", "w") as f:
        f.write("\t".join(cols) + "\n")
        for r in rows:
            f.write("\t".join(f"{r[c]:.6g}" if isinstance(r[c], float) else str(r[c])
                              for c in cols) + "\n")
    os.replace(out + ".tmp", out)
    print(open(out).read(), end="")


if __name__ == "__main__":
    main()

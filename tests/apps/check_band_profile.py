#!/usr/bin/python3
"""benchmarks/stability/band_profile.py on synthetic runs: a Gaussian
profile of eps_d_p in z (FWHM 20 mm at z = 40 mm) on the points of a
4 x 1 x 8 mesh (2 x 2 x 2 Gauss points per cell) must come out as a zone
20 mm wide (within a tenth of the point spacing's effect) at the right
height; a uniform post-peak increment as a top-quarter share of 0.25 and no
zone (nan); a folder without Gauss-point files is
refused by name."""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

script = os.path.join(os.path.dirname(__file__), "..", "..", "benchmarks", "stability",
                      "band_profile.py")
g = 0.5 - 0.5 / np.sqrt(3)  # the 2-point Gauss abscissae in a unit cell: g, 1 - g


def points(n, length):
    h = length / n
    return np.sort(np.concatenate([(np.arange(n) + g) * h, (np.arange(n) + 1 - g) * h]))


def write_run(folder, eps_end, peak_time=0.2):
    os.makedirs(folder)
    x, z = points(4, 0.04), points(8, 0.08)
    X, Y, Z = np.meshgrid(x, [0.0009, 0.0031], z, indexing="ij")
    X, Y, Z = X.ravel(), Y.ravel(), Z.ravel()
    for k, (t, eps) in enumerate([(0.0, 0 * Z), (peak_time, 0.001 + 0 * Z), (0.5, eps_end(X, Z))]):
        with h5py.File(os.path.join(folder, f"gauss_points_{k:04d}.h5"), "w") as f:
            f["x"], f["y"], f["z"], f["eps_d_p"], f["time"] = X, Y, Z, eps, [t]
    times = np.linspace(0, 0.5, 21)
    load = 200 * np.minimum(times / peak_time, 1) - 100 * np.maximum(times - peak_time, 0)
    with open(os.path.join(folder, "load_displacement.tsv"), "w") as f:
        f.write("step (-)\ttime (s)\tF_z_5 (N)\n")
        for i, (t, l) in enumerate(zip(times, load)):
            f.write(f"{i}\t{t:.6g}\t{-l:.6g}\n")


def rows(out):
    lines = out.strip().splitlines()
    head = lines[0].split("\t")
    return [dict(zip(head, l.split("\t"))) for l in lines[1:]]


with tempfile.TemporaryDirectory() as work:
    sigma = 0.020 / (2 * np.sqrt(2 * np.log(2)))
    write_run(os.path.join(work, "gauss"),
              lambda x, z: 0.001 + 0.05 * np.exp(-0.5 * ((z - 0.040) / sigma) ** 2))
    write_run(os.path.join(work, "uniform"), lambda x, z: 0.011 + 0 * z)
    png = os.path.join(work, "maps.png")
    out = subprocess.run([sys.executable, script, os.path.join(work, "gauss"),
                          os.path.join(work, "uniform"), "--png", png,
                          "--out", os.path.join(work, "rows.tsv")],
                         capture_output=True, text=True, check=True).stdout
    print(out)
    gauss, uniform = rows(out)
    assert gauss["mesh"] == "4,1,8" and abs(float(gauss["h_z[m]"]) - 0.01) < 1e-12, gauss
    assert abs(float(gauss["t_peak"]) - 0.2) < 1e-9 and abs(float(gauss["t_ref"]) - 0.2) < 1e-9
    # linear interpolation between point rows 5 mm apart widens a Gaussian
    # of FWHM 20 mm by at most a few per cent
    assert 19.0e-3 <= float(gauss["zone_width[m]"]) <= 21.5e-3, gauss
    assert 19.0e-3 <= float(gauss["post_zone_width[m]"]) <= 21.5e-3, gauss
    assert abs(float(gauss["zone_width/h_z"]) - float(gauss["zone_width[m]"]) / 0.01) < 1e-4
    assert abs(float(gauss["zone_centre[m]"]) - 0.040) <= 0.0035, gauss
    assert 0.45 < float(gauss["top_quarter_share"]) < 1.0, gauss
    assert abs(float(uniform["top_quarter_share"]) - 0.25) < 1e-6, uniform
    assert np.isnan(float(uniform["zone_width[m]"])), uniform  # no zone in a flat profile
    assert np.isnan(float(uniform["zone_centre[m]"])), uniform
    assert open(os.path.join(work, "rows.tsv")).read() == out
    assert os.path.getsize(png) > 0
    # a folder without Gauss-point files, and a path that is no folder
    os.makedirs(os.path.join(work, "empty"))
    for bad in ("empty", "missing"):
        r = subprocess.run([sys.executable, script, os.path.join(work, bad)],
                           capture_output=True, text=True)
        assert r.returncode != 0 and bad in r.stderr and r.stdout == "", (bad, r)
print("BAND_PROFILE_OK")

#!/usr/bin/python3
"""benchmarks/stability/band_profile.py on synthetic runs on the points of
a 4 x 1 x 8 mesh (2 x 2 x 2 Gauss points per cell), files at t = 0, 0.2
and 0.5, the load's peak at t = 0.25 (between files):
- a run whose file at t_ref = 0.2 already holds a zone of its own (FWHM
  10 mm at z = 20 mm) and which then gains an inclined zone (FWHM 20 mm in
  every column, its centre z = 45 mm + (x - 20 mm)): each column's width of
  the increment must come out 20 mm, the x-averaged one as wide as the
  tilt makes it (computed here on a fine grid), and the end's width other
  than the increment's;
- a uniform increment: a top-quarter share of 0.25 and no zone (nan);
- a level zone at z = 40 mm: its centre there and its width the columns';
- bad folders refused by name, with a non-zero exit and nothing on
  standard output."""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

script = os.path.join(os.path.dirname(__file__), "..", "..", "benchmarks", "stability",
                      "band_profile.py")
g = 0.5 - 0.5 / np.sqrt(3)  # the 2-point Gauss abscissae in a unit cell: g, 1 - g
SIGMA20 = 0.020 / (2 * np.sqrt(2 * np.log(2)))  # a Gaussian of FWHM 20 mm
SIGMA10 = SIGMA20 / 2
gauss = lambda z, c, s: np.exp(-0.5 * ((z - c) / s) ** 2)
tilted = lambda x, z: 0.05 * gauss(z, 0.045 + (x - 0.020), SIGMA20)


def points(n, length):
    h = length / n
    return np.sort(np.concatenate([(np.arange(n) + g) * h, (np.arange(n) + 1 - g) * h]))


def write_run(folder, at_ref, gained, files=True, loads=True, first=True, shuffle_last=False):
    os.makedirs(folder)
    x, z = points(4, 0.04), points(8, 0.08)
    X, Y, Z = (a.ravel() for a in np.meshgrid(x, [0.0009, 0.0031], z, indexing="ij"))
    snapshots = [(0.0, 0 * Z), (0.2, at_ref(X, Z)), (0.5, at_ref(X, Z) + gained(X, Z))]
    if not first:
        snapshots = snapshots[1:]
        snapshots[0] = (0.3, snapshots[0][1])  # no file at or before the peak (0.25)
    for k, (t, eps) in enumerate(snapshots if files else []):
        order = np.arange(len(X))[::-1] if shuffle_last and k == len(snapshots) - 1 \
            else np.arange(len(X))
        with h5py.File(os.path.join(folder, f"gauss_points_{k:04d}.h5"), "w") as f:
            f["x"], f["y"], f["z"], f["eps_d_p"], f["time"] = (
                X[order], Y[order], Z[order], eps[order], [t])
    times = np.linspace(0, 0.5, 21)
    load = 200 * np.minimum(times / 0.25, 1) - 100 * np.maximum(times - 0.25, 0)
    if loads:
        with open(os.path.join(folder, "load_displacement.tsv"), "w") as f:
            f.write("step (-)\ttime (s)\tF_z_5 (N)\n")
            for i, (t, l) in enumerate(zip(times, load)):
                f.write(f"{i}\t{t:.6g}\t{-l:.6g}\n")


def rows(out):
    lines = out.strip().splitlines()
    head = lines[0].split("\t")
    return [dict(zip(head, l.split("\t"))) for l in lines[1:]]


def fine_width(profile, z):
    above = z[profile - profile.min() >= 0.5 * (profile - profile.min()).max()]
    return above.max() - above.min()


with tempfile.TemporaryDirectory() as work:
    write_run(os.path.join(work, "tilted"),
              lambda x, z: 0.001 + 0.02 * gauss(z, 0.020, SIGMA10), tilted)
    write_run(os.path.join(work, "uniform"), lambda x, z: 0.001 + 0 * z,
              lambda x, z: 0.01 + 0 * z)
    write_run(os.path.join(work, "level"), lambda x, z: 0.001 + 0 * z,
              lambda x, z: 0.05 * gauss(z, 0.040, SIGMA20))
    png = os.path.join(work, "maps.png")
    out = subprocess.run([sys.executable, script, os.path.join(work, "tilted"),
                          os.path.join(work, "uniform"), os.path.join(work, "level"), "--png", png,
                          "--out", os.path.join(work, "rows.tsv")],
                         capture_output=True, text=True, check=True).stdout
    print(out)
    tilt, uniform, level = rows(out)
    assert tilt["mesh"] == "4,1,8" and abs(float(tilt["h_z[m]"]) - 0.01) < 1e-12, tilt
    assert abs(float(tilt["t_peak"]) - 0.25) < 1e-9, tilt
    assert abs(float(tilt["t_ref"]) - 0.2) < 1e-9, tilt  # the last file before the peak
    # Each column sees the 20 mm zone (linear interpolation between point
    # rows about 5 mm apart widens a Gaussian by a few per cent).
    for c in ("increment_column_width_min[m]", "increment_column_width_mean[m]"):
        assert 19.0e-3 <= float(tilt[c]) <= 21.5e-3, (c, tilt)
    # The x-average of the tilted zone, on a fine grid at the 8 columns.
    zf = np.linspace(0, 0.08, 8001)
    expected = fine_width(np.mean([tilted(x, zf) for x in points(4, 0.04)], axis=0), zf)
    assert expected > 0.03, expected
    assert abs(float(tilt["increment_zone_width[m]"]) - expected) < 2e-3, (expected, tilt)
    assert abs(float(tilt["increment_zone_width/h_z"])
               - float(tilt["increment_zone_width[m]"]) / 0.01) < 1e-4, tilt
    # The end holds the earlier zone too: its width is not the increment's.
    assert abs(float(tilt["zone_width[m]"]) - float(tilt["increment_zone_width[m]"])) > 3e-3, tilt
    assert 0.45 < float(tilt["top_quarter_share"]) < 1.0, tilt
    assert abs(float(tilt["max_increment"]) - 0.05) < 0.01, tilt
    # A level zone at z = 40 mm: its centre at the point row next to it
    # (37.9 or 42.1 mm), as wide as each column.
    assert abs(float(level["zone_centre[m]"]) - 0.040) < 0.0025, level
    assert 19.0e-3 <= float(level["increment_zone_width[m]"]) <= 21.5e-3, level
    assert abs(float(level["increment_zone_width[m]"])
               - float(level["increment_column_width_min[m]"])) < 1e-9, level
    assert abs(float(uniform["top_quarter_share"]) - 0.25) < 1e-6, uniform
    assert np.isnan(float(uniform["increment_zone_width[m]"])), uniform  # a flat profile
    assert np.isnan(float(uniform["increment_column_width_min[m]"])), uniform
    assert open(os.path.join(work, "rows.tsv")).read() == out
    # --until 0.3: the run ends at its file of t = 0.2, so the increment is
    # the earlier 10 mm zone (from the file at t = 0), the peak still 0.25.
    cut = rows(subprocess.run([sys.executable, script, os.path.join(work, "tilted"),
                               "--until", "0.3"], capture_output=True, text=True,
                              check=True).stdout)[0]
    assert abs(float(cut["t_end"]) - 0.2) < 1e-9 and float(cut["t_ref"]) == 0, cut
    assert abs(float(cut["t_peak"]) - 0.25) < 1e-9, cut
    assert 9.0e-3 <= float(cut["increment_column_width_min[m]"]) <= 11.5e-3, cut
    cut = subprocess.run([sys.executable, script, os.path.join(work, "tilted"),
                          "--until", "0.1"], capture_output=True, text=True)
    assert cut.returncode != 0 and "at or before t = 0.1" in cut.stderr, cut
    assert os.path.getsize(png) > 0
    # Bad folders: empty, missing, without loads, not a folder.
    os.makedirs(os.path.join(work, "empty"))
    write_run(os.path.join(work, "noloads"), lambda x, z: 0 * z, tilted, loads=False)
    write_run(os.path.join(work, "shuffled"), lambda x, z: 0 * z, tilted, shuffle_last=True)
    write_run(os.path.join(work, "late"), lambda x, z: 0 * z, tilted, first=False)
    open(os.path.join(work, "afile"), "w").close()
    for bad, text in (("empty", "fewer than two"), ("missing", "not a run folder"),
                      ("noloads", "no load_displacement.tsv"), ("afile", "not a run folder"),
                      ("shuffled", "other points (or another order)"),
                      ("late", "no Gauss-point file at or before the peak")):
        r = subprocess.run([sys.executable, script, os.path.join(work, bad)],
                           capture_output=True, text=True)
        assert r.returncode != 0 and bad in r.stderr and text in r.stderr and r.stdout == "", (bad, r)
print("BAND_PROFILE_OK")

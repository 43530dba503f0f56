#!/usr/bin/python3
"""scripts/localisation_map.py on a synthetic Gauss-point file: a band of
large eps_d_p along z = 20 mm + r (+- 5 mm) (a 45-degree cone) must come out as the
top 10 % and as the largest bin means; a missing dataset is refused."""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

script = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "localisation_map.py")
with tempfile.TemporaryDirectory() as work:
    rng = np.random.default_rng(1)
    n = 4000
    r = 0.019 * np.sqrt(rng.random(n))
    phi = 2 * np.pi * rng.random(n)
    z = 0.076 * rng.random(n)
    band = np.abs(z - (0.020 + r)) < 0.005
    eps = np.where(band, 0.02, 0.001)
    good = os.path.join(work, "gp.h5")
    with h5py.File(good, "w") as f:
        f["x"], f["y"], f["z"] = r * np.cos(phi), r * np.sin(phi), z
        f["eps_d_p"], f["B_sigma"] = eps, np.where(band, 0.9, 0.1)
        f["time"] = [0.5]
    out = subprocess.run([sys.executable, script, good, "--png", os.path.join(work, "m.png")],
                         capture_output=True, text=True, check=True).stdout
    print(out)
    assert "3072" not in out and "4000 Gauss points" in out
    # the top 10 % are band points (13 % of all): z within 15..44 mm
    line = [l for l in out.splitlines() if l.startswith("top 10 %")][0]
    zr = line.split(" z ")[1].split(" mm")[0]
    z0, z1 = (float(v) for v in zr.split("-"))
    assert 14.5 <= z0 <= 19 and 39 <= z1 <= 44.5, line
    assert os.path.getsize(os.path.join(work, "m.png")) > 0
    # a planar band z = 38 mm + (x cos 60 + y sin 60) in the cylinder: in
    # the best vertical plane (azimuth 60) the top 10 % lie along 45 deg
    x, y = r * np.cos(phi), r * np.sin(phi)
    h = x * np.cos(np.radians(60)) + y * np.sin(np.radians(60))
    plane = np.abs(z - (0.038 + h)) < 0.005
    planar = os.path.join(work, "planar.h5")
    with h5py.File(planar, "w") as f:
        f["x"], f["y"], f["z"] = x, y, z
        f["eps_d_p"] = np.where(plane, 0.02, 0.001) + 1e-4 * rng.random(n)
        f["B_sigma"] = np.where(plane, 0.9, 0.1)
    out = subprocess.run([sys.executable, script, planar, "--horizontal", "best"],
                         capture_output=True, text=True, check=True).stdout
    print(out)
    assert "best vertical plane: azimuth 60 deg" in out, out
    shape = [l for l in out.splitlines() if l.startswith("top 10 % shape")][0]
    angle = float(shape.split("direction ")[1].split(" deg")[0])
    aspect = float(shape.split("aspect ")[1])
    assert 40 <= angle <= 50 and aspect > 3, shape
    # seen through the axis at azimuth 0 (x) the band is blurred
    out = subprocess.run([sys.executable, script, planar, "--horizontal", "x"],
                         capture_output=True, text=True, check=True).stdout
    shape_x = [l for l in out.splitlines() if l.startswith("top 10 % shape")][0]
    assert float(shape_x.split("aspect ")[1]) < aspect, shape_x
    bad = os.path.join(work, "bad.h5")
    with h5py.File(bad, "w") as f:
        f["x"] = [0.]
    p = subprocess.run([sys.executable, script, bad], capture_output=True, text=True)
    assert p.returncode != 0 and "has no dataset 'y'" in p.stderr, p.stderr
print("LOCALISATION_MAP_OK")

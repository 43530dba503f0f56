#!/usr/bin/python3
"""Where a FEM x DEM run localises: per-Gauss-point fields in the r-z plane.

Reads one gauss_points_NNNN.h5 of femxdem-bvp (Output / Gauss point data)
of an axisymmetric specimen (cylinder axis z, as meshes/triaxial_specimen;
horizontal coordinate r) or of a plane-strain specimen in the x-z plane
(--horizontal x, as apps/bvp/cases/plane_strain_biaxial), and prints
  * the mean, maximum and coefficient of variation of a field (default
    eps_d_p) and of B_sigma;
  * a table of the field averaged over (r, z) bins, so that a band shows as
    a diagonal of large values;
  * where the top 10 % of the Gauss points are (their r and z range, and
    the share of them within the outer third of the radius);
  * the shape of that top 10 %: the principal direction of their positions
    (angle from the horizontal) and its aspect ratio (square root of the
    ratio of the eigenvalues of their position covariance). A band shows as
    an aspect well above 1 at an inclined angle; a central blob
    (barrelling) as an aspect near 1.
With --png it also writes a two-panel r-z scatter plot (field, B_sigma).

Usage: /usr/bin/python3 scripts/localisation_map.py gauss_points_0100.h5
           [--field eps_d_p] [--bins-r 4] [--bins-z 8] [--horizontal r|x]
           [--png map.png]
Debian's /usr/bin/python3 (python3-h5py, python3-numpy, python3-matplotlib).
"""
import argparse
import sys

import h5py
import numpy as np


def top_points(v, at_least):
    """Mask of the largest 10 % of v (at least @p at_least points)."""
    n = len(v)
    top = np.zeros(n, dtype=bool)
    top[np.argsort(v, kind="stable")[-max(at_least, int(np.ceil(0.1 * n))):]] = True
    return top


def top_shape(h, z, top):
    """Principal angle [deg] and aspect of the points @p top in (h, z)."""
    w, e = np.linalg.eigh(np.cov(np.vstack((h[top], z[top]))))
    angle = np.degrees(np.arctan2(e[1, 1], e[0, 1])) % 180.
    return angle, (np.sqrt(w[1] / w[0]) if w[0] > 0 else float("inf"))


def best_plane_coordinate(x, y, z, v):
    """Horizontal coordinate of the vertical plane in which the top 10 % of
    v is most elongated (ties: the smallest azimuth)."""
    top = top_points(v, 3)
    best = None
    for azimuth in range(0, 180, 15):
        t = np.radians(azimuth)
        h = np.cos(t) * x + np.sin(t) * y
        aspect = top_shape(h, z, top)[1]
        if best is None or aspect > best[0] + 1e-12:
            best = (aspect, azimuth, h)
    print(f"best vertical plane: azimuth {best[1]} deg (h = cos a x + sin a y)")
    return best[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("file")
    ap.add_argument("--field", default="eps_d_p")
    ap.add_argument("--bins-r", type=int, default=4)
    ap.add_argument("--bins-z", type=int, default=8)
    ap.add_argument("--horizontal", choices=("r", "x", "best"), default="r",
                    help="r = hypot(x, y) (axisymmetric), x (plane strain), or "
                         "best: the vertical plane through the axis (azimuth "
                         "0-165 deg in steps of 15) in which the top 10 %% is "
                         "most elongated, for a planar band in a cylinder (the aspect is "
                         "not scaled, so use it only where every azimuth has "
                         "the same extent)")
    ap.add_argument("--png")
    a = ap.parse_args()
    try:
        f = h5py.File(a.file, "r")
    except OSError as e:
        sys.exit(f"localisation_map: cannot read '{a.file}': {e}")
    for name in ("x", "y", "z", a.field, "B_sigma"):
        if name not in f:
            sys.exit(f"localisation_map: '{a.file}' has no dataset '{name}' "
                     f"(has: {', '.join(sorted(f.keys()))})")
    x, y, z = f["x"][:], f["y"][:], f["z"][:]
    v, b = f[a.field][:], f["B_sigma"][:]
    t = float(f["time"][0]) if "time" in f else float("nan")
    r = np.hypot(x, y) if a.horizontal == "r" else x
    if a.horizontal == "best":
        r = best_plane_coordinate(x, y, z, v)
    n = len(v)
    print(f"file {a.file}: t = {t:.4g}, {n} Gauss points")
    for name, w in ((a.field, v), ("B_sigma", b)):
        mean = w.mean()
        cv = w.std() / mean if mean != 0 else float("nan")
        print(f"{name}: mean {mean:.4g}, min {w.min():.4g}, max {w.max():.4g},"
              f" coefficient of variation {cv:.3f}")

    r0 = 0. if a.horizontal == "r" else r.min()
    re = np.linspace(r0, r0 + (r.max() - r0) * (1 + 1e-12), a.bins_r + 1)
    hn = {"r": "r", "x": "x", "best": "h"}[a.horizontal]
    ze = np.linspace(z.min(), z.max() * (1 + 1e-12), a.bins_z + 1)
    ir = np.clip(np.digitize(r, re) - 1, 0, a.bins_r - 1)
    iz = np.clip(np.digitize(z, ze) - 1, 0, a.bins_z - 1)
    print(f"\nmean {a.field} by bin (rows: z from top to bottom, columns: {hn} "
          f"from {'axis to hull' if hn == 'r' else hn + ' min to ' + hn + ' max'})")
    print("   z [mm] | " + " ".join(f"{hn}<{1e3 * re[k + 1]:5.1f}" for k in range(a.bins_r)))
    for j in reversed(range(a.bins_z)):
        cells = []
        for k in range(a.bins_r):
            sel = (ir == k) & (iz == j)
            cells.append(f"{v[sel].mean():8.4g}" if sel.any() else "       -")
        print(f"{1e3 * ze[j]:5.1f}-{1e3 * ze[j + 1]:4.1f} | " + " ".join(cells))

    top = top_points(v, 1)
    outer = r0 + 2 / 3 * (r.max() - r0)
    print(f"\ntop 10 % of {a.field} ({top.sum()} points, >= "
          f"{v[top].min():.4g}): {hn} {1e3 * r[top].min():.1f}-"
          f"{1e3 * r[top].max():.1f} mm, z {1e3 * z[top].min():.1f}-"
          f"{1e3 * z[top].max():.1f} mm; share with {hn} > 2/3 of the range: "
          f"{np.mean(r[top] > outer):.2f} (all points: "
          f"{np.mean(r > outer):.2f})")
    if top.sum() >= 3:
        angle, aspect = top_shape(r, z, top)
        print(f"top 10 % shape: principal direction {angle:.0f} deg from the "
              f"{hn} axis, aspect {aspect:.2f}")

    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(8, 6), sharey=True)
        for axis, w, name in ((ax[0], v, a.field), (ax[1], b, "B_sigma")):
            s = axis.scatter(1e3 * r, 1e3 * z, c=w, s=12, cmap="viridis")
            axis.set_xlabel(f"{hn} [mm]")
            axis.set_title(name)
            fig.colorbar(s, ax=axis)
        ax[0].set_ylabel("z [mm]")
        fig.suptitle(f"{a.file}, t = {t:.3g}")
        fig.tight_layout()
        fig.savefig(a.png, dpi=120)
        print(f"wrote {a.png}")


if __name__ == "__main__":
    main()

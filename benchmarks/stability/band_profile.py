#!/usr/bin/python3
"""Where the plane-strain biaxial case localises, measured from the
Gauss-point files of mesh_study.py's runs (issue 14, section 2;
docs/stability.md "Mesh refinement", "The softening zone's width").

    benchmarks/stability/band_profile.py RUN_DIR [RUN_DIR ...] [--out rows.tsv]
        [--png maps.png] [--until T]

Each RUN_DIR is one femxdem-bvp run of
apps/bvp/cases/plane_strain_biaxial/small.prm (W = 0.04 m wide in x,
H = 0.08 m high in z, one cell in y) with Gauss-point output
(gauss_points_*.h5; mesh_study.py writes one every 4 steps and the last).
The cells are equal and each has 2 x 2 x 2 Gauss points, so every point
stands for the same volume and means over points are volume means.

Per run it writes one row:
- the mesh (cells in x and z, from the points' coordinates) and h_z (the
  cell height, from the point rows: two rows per cell);
- t_peak (the peak of the platen load F_z_5) and t_ref, the time of the
  last Gauss-point file at or before the peak (with files every 4 steps, up
  to 3 steps before it);
- zone_width[m]: the full width at half maximum, in z, of the profile of
  eps_d_p averaged over x and y at the end (its minimum subtracted; linear
  interpolation between point rows; nan where the profile is flat), and
  zone_width/h_z;
- increment_zone_width[m] (and /h_z): the same for the increment
  eps_d_p(end) - eps_d_p(t_ref), where the softening happens;
- increment_column_width_min[m], increment_column_width_mean[m]: the same
  width taken column by column (each column of points in x, its profile
  over z) instead of on the x-average, the narrowest and the mean. An
  inclined band averaged over x spreads over about W tan(angle) in z
  whatever its thickness; a column sees its thickness (over the cosine of
  its angle);
- zone_centre[m]: the height of the x-averaged profile's maximum at the end;
- top_quarter_share: the share of the increment carried by the quarter of
  the points that gained most (0.25 if it were uniform, 1 if a quarter of
  the volume took all of it; nan if nothing was gained): how concentrated
  the softening is, independent of where;
- max_eps_d_p and max_increment.

--until T: as if each run had ended at its last Gauss-point file at or
before t = T (the load and its peak, too, only up to T): runs of meshes
that did not all reach the end time are compared at the same time.

A zone whose width follows the mesh has its width / h_z constant; one set
by the specimen (its platens) or by a material length keeps its width
constant. --png draws the increment of the first run of each mesh and every
run's x-averaged profile at the end.
"""
import argparse
import glob
import os
import sys

import h5py
import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mesh_study import platen_load  # noqa: E402


def read_points(path):
    with h5py.File(path, "r") as g:
        return ({k: numpy.array(g[k]) for k in ("x", "z", "eps_d_p")},
                float(numpy.array(g["time"])[0]))


def fail(text):
    sys.exit(f"band_profile.py: {text}")


def grid(points, values):
    """Values averaged over y on the (z, x) grid of point rows and columns."""
    xs = numpy.unique(numpy.round(points["x"], 9))
    zs = numpy.unique(numpy.round(points["z"], 9))
    m = numpy.zeros((len(zs), len(xs)))
    c = numpy.zeros_like(m)
    i = numpy.searchsorted(zs, numpy.round(points["z"], 9))
    j = numpy.searchsorted(xs, numpy.round(points["x"], 9))
    numpy.add.at(m, (i, j), values)
    numpy.add.at(c, (i, j), 1)
    if (c == 0).any():
        fail("the Gauss points do not fill a regular grid")
    return xs, zs, m / c


def cell_size(coordinates, what):
    """The cell size along one axis from its point rows (two per cell, at
    g h and (1 - g) h in each cell: every second row is one cell apart);
    refuses cells of unequal size."""
    if len(coordinates) < 4 or len(coordinates) % 2:
        fail(f"the points have {len(coordinates)} rows in {what}, not two per cell")
    steps = coordinates[2:] - coordinates[:-2]
    if numpy.ptp(steps) > 1e-6 * steps.mean():
        fail(f"the cells are not of equal size in {what}")
    return float(steps.mean())


def half_width(zs, profile):
    """Full width at half maximum of profile(zs) above its minimum, and the
    position of its maximum; the half-maximum crossings are interpolated
    linearly, and where the profile stays above half at the first or last
    point row, that row is the zone's end. A flat profile has no zone: nan
    for both."""
    p = profile - profile.min()
    if p.max() <= 1e-12 * max(abs(profile).max(), 1e-300):
        return float("nan"), float("nan")  # a flat profile: no zone
    half = 0.5 * p.max()
    k = int(numpy.argmax(p))
    i = k
    while i > 0 and p[i - 1] > half:
        i -= 1
    lo = zs[0] if i == 0 else zs[i - 1] + (half - p[i - 1]) / (p[i] - p[i - 1]) * (zs[i] - zs[i - 1])
    j = k
    while j < len(p) - 1 and p[j + 1] > half:
        j += 1
    hi = zs[-1] if j == len(p) - 1 else zs[j] + (p[j] - half) / (p[j] - p[j + 1]) * (zs[j + 1] - zs[j])
    return hi - lo, zs[k]


def measure(directory, until=None):
    files = sorted(glob.glob(os.path.join(directory, "gauss_points_*.h5")))
    snapshots = [read_points(f) for f in files]
    if until is not None:
        kept = [k for k, s in enumerate(snapshots) if s[1] <= until + 1e-9]
        files, snapshots = [files[k] for k in kept], [snapshots[k] for k in kept]
    if len(files) < 2:
        fail(f"{directory} has fewer than two gauss_points_*.h5 files"
             + ("" if until is None else f" at or before t = {until:g}"))
    loads = os.path.join(directory, "load_displacement.tsv")
    if not os.path.isfile(loads):
        fail(f"{directory} has no load_displacement.tsv")
    curve = platen_load(loads)
    if curve is None:
        fail(f"{loads} has no rows of time and F_z_5 (the biaxial case's platen)")
    t, load = curve
    if until is not None:
        t, load = t[t <= until + 1e-9], load[t <= until + 1e-9]
    t_peak = t[int(numpy.argmax(load))]
    end, t_end = snapshots[-1]
    for (points, _), f in zip(snapshots, files):
        if not all(numpy.array_equal(points[k], end[k]) for k in ("x", "z")):
            fail(f"{f} holds other points (or another order) than {files[-1]}")
    before = [s for s in snapshots[:-1] if s[1] <= t_peak + 1e-9]
    if not before:
        fail(f"{directory}: no Gauss-point file at or before the peak (t = {t_peak:g}) "
             "other than the last")
    ref, t_ref = max(before, key=lambda s: s[1])
    increment = end["eps_d_p"] - ref["eps_d_p"]
    xs, zs, total_grid = grid(end, end["eps_d_p"])
    _, _, increment_grid = grid(end, increment)
    h = cell_size(zs, "z")
    nz, nx = len(zs) // 2, len(xs) // 2
    cell_size(xs, "x")
    width, centre = half_width(zs, total_grid.mean(axis=1))
    increment_width, _ = half_width(zs, increment_grid.mean(axis=1))
    columns = [half_width(zs, increment_grid[:, j])[0] for j in range(len(xs))]
    gained = numpy.sort(increment)[::-1]
    share = (float(gained[: len(gained) // 4].sum() / gained.sum())
             if gained.sum() > 0 else float("nan"))
    return ({"run": os.path.basename(os.path.normpath(directory)),
             "mesh": f"{nx},1,{nz}", "h_z[m]": h, "t_peak": t_peak,
             "t_ref": t_ref, "t_end": t_end,
             "zone_width[m]": width, "zone_width/h_z": width / h,
             "increment_zone_width[m]": increment_width,
             "increment_zone_width/h_z": increment_width / h,
             "increment_column_width_min[m]": float(numpy.min(columns)),
             "increment_column_width_mean[m]": float(numpy.mean(columns)),
             "zone_centre[m]": centre, "top_quarter_share": share,
             "max_eps_d_p": float(end["eps_d_p"].max()),
             "max_increment": float(increment.max())},
            (xs, zs, increment_grid, total_grid.mean(axis=1)))


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    meshes = sorted({r["mesh"] for r, _ in results}, key=lambda m: int(m.split(",")[0]))
    fig, axes = plt.subplots(1, len(meshes) + 1, figsize=(3.2 * (len(meshes) + 1), 4.6))
    for ax, mesh in zip(axes, meshes):
        row, (xs, zs, inc, _) = next((r, g) for r, g in results if r["mesh"] == mesh)
        im = ax.pcolormesh(xs * 1e3, zs * 1e3, inc, shading="nearest", cmap="viridis")
        ax.set_aspect("equal")
        ax.set_title(f"{mesh} ({row['run']}):\n" r"$\Delta\varepsilon_d^p$ from t_ref to the end", fontsize=9)
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("z [mm]")
        fig.colorbar(im, ax=ax, shrink=0.7)
    ax = axes[-1]
    colours = {m: f"C{k % 10}" for k, m in enumerate(meshes)}
    for row, (_, zs, _, profile) in results:
        ax.plot(profile / profile.max(), zs * 1e3, color=colours[row["mesh"]], lw=0.8,
                label=row["mesh"])
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), [f"mesh {m}" for m in unique], fontsize=8)
    ax.set_xlabel(r"$\varepsilon_d^p$ (mean over x) / its maximum")
    ax.set_ylabel("z [mm]")
    ax.set_title("every run's profile at the end", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+", help="femxdem-bvp run folders")
    p.add_argument("--out", default=None, help="TSV of the rows (default: standard output)")
    p.add_argument("--png", default=None, help="figure of the maps and profiles")
    p.add_argument("--until", type=float, default=None,
                   help="end each run at its last file at or before this time")
    a = p.parse_args()
    for d in a.runs:
        if not os.path.isdir(d):
            sys.exit(f"band_profile.py: '{d}' is not a run folder")
    results = [measure(d, a.until) for d in a.runs]
    cols = list(results[0][0])
    text = "\t".join(cols) + "\n" + "".join(
        "\t".join(f"{r[c]:.6g}" if isinstance(r[c], float) else str(r[c]) for c in cols) + "\n"
        for r, _ in results)
    if a.out:
        with open(a.out + ".part", "w") as f:
            f.write(text)
        os.replace(a.out + ".part", a.out)
    print(text, end="")
    if a.png:
        plot(results, a.png)


if __name__ == "__main__":
    main()

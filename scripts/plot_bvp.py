#!/usr/bin/python3
"""plot_bvp.py OUTPUT_DIR [--boundary ID] [--component z]: figures of a
femxdem-bvp run (Debian's matplotlib/h5py):
  load_displacement.png  reaction force vs mean displacement of boundary ID
                         (default: the boundary that moves most);
  summary.png            per-step RMS and max of every summary variable
                         (e.g. B_sigma_error: homogenised law vs DEM);
  degradation_scatter.png  B_sigma_law vs B_sigma of every Gauss point of
                         the last gauss_points_NNNN.h5 (if written).
Exits non-zero with a message if the directory has no load_displacement.tsv."""
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from series_io import read_columns  # noqa: E402


def read_tsv(path):
    """Bare column names (the headings without units) and the columns."""
    d = read_columns(path)
    return list(d), d


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) >= 2 else 2
    out = argv[1]
    component = argv[argv.index("--component") + 1] if "--component" in argv else "z"
    series = os.path.join(out, "load_displacement.tsv")
    if not os.path.exists(series):
        print("plot_bvp.py: '%s' does not exist" % series, file=sys.stderr)
        return 1
    header, d = read_tsv(series)
    ids = sorted({h.split("_")[2] for h in header if h.startswith("F_")}, key=int)
    if "--boundary" in argv:
        ids = [argv[argv.index("--boundary") + 1]]
    else:
        # the boundary that moves most along the component (the loaded one)
        ids = [max(ids, key=lambda i: max(abs(v) for v in d["u_%s_%s" % (component, i)]))]
    fig, ax = plt.subplots(figsize=(5, 4))
    for i in ids:
        ax.plot([-u for u in d["u_%s_%s" % (component, i)]],
                [-f for f in d["F_%s_%s" % (component, i)]], "o-", ms=3, label="boundary %s" % i)
    ax.set_xlabel("-u_%s [m]" % component)
    ax.set_ylabel("-F_%s [N]" % component)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "load_displacement.png"), dpi=120)
    written = ["load_displacement.png"]

    summary = os.path.join(out, "summary.tsv")
    if os.path.exists(summary):
        sh, s = read_tsv(summary)
        names = [h[:-4] for h in sh if h.endswith("_rms")]
        fig, ax = plt.subplots(figsize=(5, 4))
        for n in names:
            ax.plot(s["step"], s[n + "_rms"], "-", label=n + " RMS")
            ax.plot(s["step"], s[n + "_max_abs"], "--", label=n + " max |.|")
        ax.set_xlabel("step")
        ax.legend()
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "summary.png"), dpi=120)
        written.append("summary.png")

    points = sorted(glob.glob(os.path.join(out, "gauss_points_*.h5")))
    if points:
        import h5py
        with h5py.File(points[-1], "r") as f:
            if "B_sigma" in f and "B_sigma_law" in f:
                fig, ax = plt.subplots(figsize=(4.5, 4.5))
                ax.plot(f["B_sigma"][:], f["B_sigma_law"][:], ".", ms=4)
                lim = [0, max(1.0, float(max(f["B_sigma"][:].max(), f["B_sigma_law"][:].max())))]
                ax.plot(lim, lim, "k-", lw=0.8)
                ax.set_xlabel("B_sigma of the DEM RVE (eq. 26)")
                ax.set_ylabel("B_sigma of the fitted law (eq. 28/29)")
                ax.set_title(os.path.basename(points[-1]))
                fig.tight_layout()
                fig.savefig(os.path.join(out, "degradation_scatter.png"), dpi=120)
                written.append("degradation_scatter.png")
    print("wrote " + ", ".join(os.path.join(out, w) for w in written))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

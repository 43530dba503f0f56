#!/usr/bin/python3
"""Wall time against error per case from run_grid.py's TSV, Pareto front
marked, today's default marked, the chaotic floor shaded.

    benchmarks/time_vs_error/plot_pareto.py results.tsv [out_prefix]

Writes <out_prefix><case>_<measure>.png for measure = peak_error and
B_sigma_rms (default prefix: beside the TSV).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return math.nan


def pareto(points):
    """Indices of the points no other point beats in both time and error."""
    front = []
    for i, (t, e) in enumerate(points):
        if not all(map(math.isfinite, (t, e))):
            continue
        if not any((t2 <= t and e2 <= e and (t2 < t or e2 < e))
                   for j, (t2, e2) in enumerate(points)
                   if j != i and all(map(math.isfinite, (t2, e2)))):
            front.append(i)
    return sorted(front, key=lambda i: points[i][1])


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 1
    with open(argv[1]) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    prefix = argv[2] if len(argv) > 2 else os.path.join(
        os.path.dirname(os.path.abspath(argv[1])), "")
    for case in sorted({r["case"] for r in rows}):
        runs = [r for r in rows if r["case"] == case
                and not r["label"].startswith("reference")]
        for measure, floor_key, name in (
                ("peak_error", "floor_peak", "relative peak-load error"),
                ("B_sigma_rms", "floor_B_sigma_rms", "RMS B_sigma error")):
            pts = [(number(r["wall_time(s)"]), number(r[measure]))
                   for r in runs]
            fig, ax = plt.subplots(figsize=(7.5, 5))
            # Every floor row ('floor_x' of the old default, 'L,floor_x' of
            # run L): the largest spread of any setting in the grid.
            floors = [number(r.get(floor_key)) for r in runs
                      if "floor_" in r["label"]]
            floors = [x for x in floors if math.isfinite(x)]
            if floors:
                ax.axvspan(1e-4, max(floors), color="0.9",
                           label="chaotic floor (step sequence, largest)")
            for (t, e), r in zip(pts, runs):
                if not (math.isfinite(t) and math.isfinite(e)):
                    continue
                e = max(e, 1e-4)
                style = dict(marker="*", ms=14, color="C3") \
                    if r["label"] == "default" else dict(marker="o", ms=5,
                                                         color="C0")
                ax.plot(e, t, linestyle="none", **style)
                ax.annotate(r["label"], (e, t), fontsize=6,
                            xytext=(3, 2), textcoords="offset points")
            front = pareto(pts)
            if front:
                ax.plot([max(pts[i][1], 1e-4) for i in front],
                        [pts[i][0] for i in front], "-", color="C2",
                        label="Pareto front")
            ax.plot([], [], "*", color="C3", ms=12, label="today's default")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(name + " against the reference")
            ax.set_ylabel("wall time [s] (2 threads)")
            ax.set_title(f"{case}: time against error")
            ax.legend(fontsize=8, loc="upper right")
            ax.grid(True, which="both", alpha=0.3)
            fig.tight_layout()
            out = f"{prefix}{case}_{measure}.png"
            fig.savefig(out + ".tmp.png", dpi=110)
            os.replace(out + ".tmp.png", out)
            plt.close(fig)
            print("wrote", out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

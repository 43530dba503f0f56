#!/usr/bin/python3
"""The FEM x DEM convergence sweeps as figures (issue 14 section 2: "the
load-displacement curve converges as each knob is refined (show the
order)"), from the rows of run_grid.py --grid convergence:

  plot_convergence.py ROWS.tsv --case cube --png out.png

One panel per knob (Newton residual tolerance, load step, maximum strain
per DEM step): the change of the load-time curve (relative L2, column
previous_curve) and of the peak (previous_peak) from the next coarser run
of the same knob (run_grid.py's CONVERGENCE_PREVIOUS), against the finer
of the two values, on log-log axes, with
slopes of order 1 and 2 for reference and the chaotic floor (the
curve_error range of the floor_* runs against the default, floor_curve)
shaded. A knob's value is read from the row's settings, or for the default
run (empty settings) from the case's shipped .prm (run_grid.py's CASES).
It prints each point and the order between successive points,
log(change ratio) / log(value ratio).
"""
import argparse
import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
from run_grid import CASES, CONVERGENCE_PREVIOUS  # noqa: E402

# label pattern, settings key, .prm key (its shipped value), axis label
KNOBS = (
    (r"^default(,tol=.*)?$", "Newton/Residual tolerance", "Residual tolerance",
     "Newton residual tolerance"),
    (r"^default,step x[0-9.]+$", "Time stepping/Maximum step", "Maximum step",
     "load step (Maximum step)"),
    (r"^default,strain/step=", "Material 0/dem rve/Maximum strain per step",
     "Maximum strain per step", "maximum strain per DEM step"),
)
DEFAULT_STRAIN_PER_STEP = 1e-5  # coupling/rve_material_point.cc's default


def shipped(case, key):
    """The case's own value of a .prm key (the last 'set KEY = v')."""
    value = None
    for line in open(os.path.join(ROOT, CASES[case]["prm"])):
        m = re.match(rf"\s*set\s+{re.escape(key)}\s*=\s*([^#\s]+)", line)
        if m:
            value = float(m.group(1))
    if value is None and key == "Maximum strain per step":
        value = DEFAULT_STRAIN_PER_STEP
    if value is None:
        sys.exit(f"plot_convergence.py: no '{key}' in {CASES[case]['prm']}")
    return value


def value_of(row, setting, key, case):
    for item in filter(None, (s.strip() for s in row["settings"].split(";"))):
        name, _, v = item.partition("=")
        if name.strip() == setting:
            return float(v)
    return shipped(case, key)


def main():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("rows")
    parser.add_argument("--case", default="cube", choices=sorted(CASES))
    parser.add_argument("--png", required=True)
    args = parser.parse_args()
    with open(args.rows) as f:
        rows = [r for r in csv.DictReader(f, delimiter="\t")
                if r["case"] == args.case]
    needed = {"label", "settings", "previous_curve", "previous_peak", "floor_curve"}
    if not rows or not needed <= set(rows[0]):
        sys.exit(f"plot_convergence.py: '{args.rows}' has no convergence rows of "
                 f"case {args.case} (columns {', '.join(sorted(needed))})")
    floor = [float(r["floor_curve"]) for r in rows
             if "floor_" in r["label"] and "step x" not in r["label"]
             and math.isfinite(float(r["floor_curve"]))]
    fig, axes = plt.subplots(1, len(KNOBS), figsize=(13, 4.2))
    drawn = 0
    for ax, (pattern, setting, key, title) in zip(axes, KNOBS):
        # Each pair (a run, the run it is compared with: run_grid.py's
        # CONVERGENCE_PREVIOUS) at the finer of the two values.
        by_label = {r["label"]: r for r in rows}
        points = sorted(
            ((min(value_of(r, setting, key, args.case),
                  value_of(by_label[CONVERGENCE_PREVIOUS[r["label"]]], setting,
                           key, args.case)),
              float(r["previous_curve"]), float(r["previous_peak"]))
             for r in rows if re.search(pattern, r["label"])
             and r["label"] in CONVERGENCE_PREVIOUS
             and CONVERGENCE_PREVIOUS[r["label"]] in by_label
             and math.isfinite(float(r["previous_curve"]))), reverse=True)
        if not points:
            ax.set_title(f"{title}: no rows")
            continue
        drawn += 1
        x = [p[0] for p in points]
        ax.loglog(x, [p[1] for p in points], "o-", label="curve change (L2)")
        ax.loglog(x, [max(p[2], 1e-5) for p in points], "s--",
                  label="peak change")
        if floor:
            ax.axhspan(min(floor), max(floor), color="0.85",
                       label="chaotic floor (curve)")
        x0, y0 = x[0], points[0][1]
        for order, style in ((1, ":"), (2, "-.")):
            ax.loglog([x0, x[-1]], [y0, y0 * (x[-1] / x0) ** order], "k" + style,
                      lw=0.8, label=f"order {order}")
        ax.set_xlabel(f"{title} (finer run)")
        ax.set_ylabel("change from the next coarser run")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
        print(f"{title}:")
        for k, (v, curve, peak) in enumerate(points):
            order = ""
            if k > 0 and curve > 0 and points[k - 1][1] > 0:
                p = (math.log(points[k - 1][1] / curve)
                     / math.log(points[k - 1][0] / v))
                order = f"  order {p:.2f}"
            print(f"  {v:g}: curve {curve:.2%}, peak {peak:.2%}{order}")
    if not drawn:
        sys.exit(f"plot_convergence.py: '{args.rows}' has no refinement rows "
                 "(labels default,tol=..., default,step x..., default,strain/step=...)")
    if floor:
        print(f"floor (curve against the default): {min(floor):.2%} - {max(floor):.2%}")
    fig.suptitle(f"{args.case}: convergence of the load curve in each knob")
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()

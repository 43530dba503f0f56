#!/usr/bin/python3
"""Cost against error per case from run_grid.py's TSVs, Pareto front
marked, today's default marked, the chaotic floor shaded.

    benchmarks/time_vs_error/plot_pareto.py results.tsv [out_prefix]
    benchmarks/time_vs_error/plot_pareto.py a.tsv [b.tsv ...] [--prefix P]
        [--reference-peak N] [--default LABEL] [--cost wall|cpu|particle_steps]
        [--measures peak_error,B_sigma_rms] [--note TEXT]

Writes <prefix><case>_<measure>.png for each measure (default: peak_error
and B_sigma_rms; default prefix: beside the first TSV). In the first form
the second argument is the prefix.
- --reference-peak N: the peak error of each row is |peak / N - 1| (a
  reference given as a number, e.g. the mean of several reference runs)
  instead of the TSV's peak_error (against the grid's reference run); the
  floor rows are then left unshaded, as their floor columns are against
  another run.
- --default LABEL: the row marked as today's default (default: 'default').
- --cost: the vertical axis, wall time (default), CPU time or DEM
  particle-steps (the measure that does not depend on what else ran).
- --note: a line under the title (the machine and conditions).
- --group-floors: a setting and its floor rows ('L' and 'L,floor_x', runs
  that differ only in their step sequence) are one point: the mean cost,
  and the error of the mean (for the peak against --reference-peak, of the
  mean peak; otherwise the mean error), with a bar over its runs' range;
  the Pareto front is drawn over these points.
Rows from several TSVs are drawn together; a label that occurs in more
than one is kept apart by its file's name.
"""
import argparse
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


COSTS = {"wall": ("wall_time(s)", "wall time [s]"),
         "cpu": ("cpu_time(s)", "CPU time [s]"),
         "particle_steps": ("dem_particle_steps", "DEM particle-steps")}
MEASURES = {"peak_error": ("floor_peak", "relative peak-load error"),
            "B_sigma_rms": ("floor_B_sigma_rms", "RMS B_sigma error"),
            "curve_error": ("floor_curve", "relative L2 error of the load curve")}


def arguments(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("inputs", nargs="+", help="run_grid.py TSVs (and, in the "
                   "first form, the output prefix)")
    p.add_argument("--prefix", default=None)
    p.add_argument("--reference-peak", type=float, default=None)
    p.add_argument("--default", default="default")
    p.add_argument("--cost", choices=sorted(COSTS), default="wall")
    p.add_argument("--measures", default="peak_error,B_sigma_rms")
    p.add_argument("--note", default="")
    p.add_argument("--group-floors", action="store_true")
    a = p.parse_args(argv[1:])
    if len(a.inputs) == 2 and a.prefix is None and not a.inputs[1].endswith(".tsv"):
        a.prefix = a.inputs.pop()
    for m in a.measures.split(","):
        if m not in MEASURES:
            p.error(f"--measures: unknown measure '{m}' (known: {', '.join(MEASURES)})")
    if a.reference_peak is not None and not a.reference_peak > 0:
        p.error(f"--reference-peak {a.reference_peak:g} must be positive")
    for path in a.inputs:
        if not os.path.isfile(path):
            p.error(f"'{path}' is not a file")
    if a.prefix is None:
        a.prefix = os.path.join(os.path.dirname(os.path.abspath(a.inputs[0])), "")
    return a


def grouped(runs, pts, by_peak, reference_peak, cost_column):
    """One point per setting ('L' with its 'L,floor_x' rows): its mean cost
    and the error of its mean (of the mean peak when by_peak), and the range
    of its runs' errors; a row named 'L (n runs)' stands for the group."""
    groups = {}
    for r, p in zip(runs, pts):
        groups.setdefault((r["file"], r["label"].split(",floor_")[0]), []).append((r, p))
    out_runs, out_pts, out_ranges = [], [], []
    for (_, label), members in groups.items():
        costs = [p[0] for _, p in members]
        errs = [p[1] for _, p in members]
        if by_peak:
            error = abs(sum(number(r["peak"]) for r, _ in members) / len(members)
                        / reference_peak - 1)
        else:
            error = sum(errs) / len(errs)
        first = members[0][0]
        row = dict(first, label=label,
                   name=f"{label.split('[')[0]} ({len(members)} run{'s' if len(members) > 1 else ''})")
        row[cost_column] = repr(sum(costs) / len(costs))
        out_runs.append(row)
        out_pts.append((sum(costs) / len(costs), error))
        out_ranges.append((min(errs), max(errs)) if len(members) > 1 else None)
    return out_runs, out_pts, out_ranges


def read_rows(paths):
    rows = []
    for path in paths:
        with open(path) as f:
            for r in csv.DictReader(f, delimiter="\t"):
                r["file"] = os.path.splitext(os.path.basename(path))[0]
                rows.append(r)
    counts = {}
    for r in rows:
        counts.setdefault((r["case"], r["label"]), set()).add(r["file"])
    for r in rows:
        r["name"] = (r["label"] if len(counts[(r["case"], r["label"])]) == 1
                     else f"{r['label']} [{r['file']}]")
    return rows


def main(argv):
    a = arguments(argv)
    rows = read_rows(a.inputs)
    cost_column, cost_name = COSTS[a.cost]
    for case in sorted({r["case"] for r in rows}):
        runs = [r for r in rows if r["case"] == case
                and not r["label"].startswith("reference")]
        for measure in a.measures.split(","):
            floor_key, name = MEASURES[measure]
            if measure == "peak_error" and a.reference_peak is not None:
                errors = [abs(number(r["peak"]) / a.reference_peak - 1) for r in runs]
                name += f" against {a.reference_peak:g} N"
            else:
                errors = [number(r[measure]) for r in runs]
                name += " against the reference"
            pts = [(number(r[cost_column]), e) for r, e in zip(runs, errors)]
            ranges = [None] * len(runs)
            if a.group_floors:
                runs, pts, ranges = grouped(runs, pts, measure == "peak_error"
                                            and a.reference_peak is not None,
                                            a.reference_peak, cost_column)
            fig, ax = plt.subplots(figsize=(7.5, 5))
            # Every floor row ('floor_x' of the old default, 'L,floor_x' of
            # run L): the largest spread of any setting in the grid.
            floors = [number(r.get(floor_key)) for r in runs
                      if "floor_" in r["label"]]
            floors = [x for x in floors if math.isfinite(x)]
            if floors and not (measure == "peak_error" and a.reference_peak is not None):
                ax.axvspan(1e-4, max(floors), color="0.9",
                           label="chaotic floor (step sequence, largest)")
            for (t, e), r in zip(pts, runs):
                if not (math.isfinite(t) and math.isfinite(e)):
                    continue
                e = max(e, 1e-4)
                style = dict(marker="*", ms=14, color="C3") \
                    if r["label"] == a.default else dict(marker="o", ms=5,
                                                         color="C0")
                ax.plot(e, t, linestyle="none", **style)
                if ranges[runs.index(r)] is not None:
                    lo, hi = (max(x, 1e-4) for x in ranges[runs.index(r)])
                    ax.plot([lo, hi], [t, t], "-", color=style["color"], lw=0.8)
                ax.annotate(r["name"], (e, t), fontsize=6,
                            xytext=(3, 2), textcoords="offset points")
            front = pareto(pts)
            if front:
                ax.plot([max(pts[i][1], 1e-4) for i in front],
                        [pts[i][0] for i in front], "-o", color="C2", ms=11,
                        mfc="none", label="Pareto front")
            ax.plot([], [], "*", color="C3", ms=12, label=f"today's default ({a.default})")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(name)
            ax.set_ylabel(cost_name)
            ax.set_title(f"{case}: cost against error" + (f"\n{a.note}" if a.note else ""),
                         fontsize=10)
            ax.legend(fontsize=8, loc="best")
            ax.grid(True, which="both", alpha=0.3)
            fig.tight_layout()
            out = f"{a.prefix}{case}_{measure}.png"
            fig.savefig(out + ".tmp.png", dpi=110)
            os.replace(out + ".tmp.png", out)
            plt.close(fig)
            print("wrote", out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

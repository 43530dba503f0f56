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
- --reference-peak N (the TSVs hold one case) or CASE=N,CASE=N: the peak
  error of each row of that case is |peak / N - 1| (a reference given as a
  number, e.g. the mean of several reference runs) instead of the TSV's
  peak_error (against the grid's reference run); the floor shading is
  then left out, as the floor columns are against another run.
- --default LABEL: the row marked as today's default (default: 'default';
  a label no row has is refused).
- --cost: the vertical axis, wall time (default), CPU time or DEM
  particle-steps (the measure that does not depend on what else ran).
- --note: a line under the title (the machine and conditions).
- --group-floors: a setting and its floor rows ('L' and 'L,floor_x', runs
  that differ only in their step sequence) are one point: the mean cost,
  and the error of the mean (for the peak against --reference-peak, of the
  mean peak; otherwise the mean error), with a bar over its runs' range;
  the Pareto front is drawn over these points.
- --exclude 'A;F:B': rows with label A (in every TSV) or with label B in
  the TSV named F (without .tsv) are left out (e.g. runs that repeat
  another TSV's, bit for bit).
- --print: every plotted point as a TSV row on standard output (case,
  measure, name, cost, error, its runs' range, on the Pareto front).
Rows from several TSVs are drawn together; a label that occurs in more
than one is kept apart by its file's name. Their peak_error, B_sigma_rms
and curve_error columns are each against their own TSV's reference run (a
warning says so); --reference-peak puts the peaks on one reference.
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
    p.add_argument("--reference-peak", default=None,
                   help="N (one case in the TSVs) or CASE=N,CASE=N")
    p.add_argument("--default", default="default")
    p.add_argument("--cost", choices=sorted(COSTS), default="wall")
    p.add_argument("--measures", default="peak_error,B_sigma_rms")
    p.add_argument("--note", default="")
    p.add_argument("--group-floors", action="store_true")
    p.add_argument("--exclude", default="",
                   help="labels to leave out, ';' separated (labels hold ','), "
                        "each LABEL (in every TSV) or FILE:LABEL (FILE: a TSV's "
                        "name without .tsv)")
    p.add_argument("--print", action="store_true",
                   help="also print every plotted point (TSV)")
    a = p.parse_args(argv[1:])
    # The first form: TSV and a prefix (not a file, not named .tsv).
    if (len(a.inputs) == 2 and a.prefix is None and not os.path.isfile(a.inputs[1])
            and not a.inputs[1].endswith(".tsv")):
        a.prefix = a.inputs.pop()
    for m in a.measures.split(","):
        if m not in MEASURES:
            p.error(f"--measures: unknown measure '{m}' (known: {', '.join(MEASURES)})")
    for path in a.inputs:
        if not os.path.isfile(path):
            p.error(f"'{path}' is not a file")
    if a.prefix is None:
        a.prefix = os.path.join(os.path.dirname(os.path.abspath(a.inputs[0])), "")
    folder = os.path.dirname(os.path.abspath(a.prefix + "x"))
    if not os.path.isdir(folder):
        p.error(f"the output prefix '{a.prefix}': no folder '{folder}'")
    a.reference_peaks = {}
    if a.reference_peak is not None:
        for item in a.reference_peak.split(","):
            case, sep, value = item.rpartition("=")
            try:
                peak = float(value)
            except ValueError:
                p.error(f"--reference-peak '{a.reference_peak}': '{value}' is not a number")
            if not peak > 0 or not math.isfinite(peak):
                p.error(f"--reference-peak '{a.reference_peak}': {value} must be positive")
            a.reference_peaks[case if sep else None] = peak
    return a, p


def grouped(runs, pts, by_peak, reference_peak, cost_column):
    """One point per setting ('L' with its 'L,floor_x' rows, from one TSV):
    its mean cost and the error of its mean (of the mean peak when by_peak,
    else the mean error), and the range of its runs' errors; a row named
    'L (n runs)' stands for the group."""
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
        first = next((r for r, _ in members if r["label"] == label), members[0][0])
        suffix = first["name"][len(first["label"]):]  # ' [file]' where labels repeat
        n = len(members)
        row = dict(first, label=label,
                   name=f"{label}{suffix} ({n} run{'s' if n > 1 else ''})")
        row[cost_column] = repr(sum(costs) / n)
        out_runs.append(row)
        out_pts.append((sum(costs) / n, error))
        out_ranges.append((min(errs), max(errs)) if n > 1 else None)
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
    a, parser = arguments(argv)
    try:
        rows = read_rows(a.inputs)
        for r in rows:
            for c in ("case", "label", "peak", COSTS[a.cost][0]):
                if r.get(c) is None:
                    raise KeyError(c)
    except (KeyError, csv.Error, UnicodeDecodeError) as e:
        parser.error(f"the inputs are not run_grid.py TSVs (no column {e})")
    excluded = set(filter(None, a.exclude.split(";")))
    keys = lambda r: {r["label"], f"{r['file']}:{r['label']}"}
    unknown = excluded - set().union(*(keys(r) for r in rows))
    if unknown:
        parser.error(f"--exclude: no row has the label(s) {', '.join(sorted(unknown))}")
    rows = [r for r in rows if not keys(r) & excluded]
    cases = sorted({r["case"] for r in rows})
    peaks = a.reference_peaks
    if None in peaks and len(cases) > 1:
        parser.error(f"--reference-peak {peaks[None]:g}: the TSVs hold {len(cases)} cases "
                     f"({', '.join(cases)}): give CASE=N for each")
    for case in peaks:
        if case is not None and case not in cases:
            parser.error(f"--reference-peak: no case '{case}' in the TSVs (they hold {', '.join(cases)})")
    if not any(r["label"] == a.default for r in rows):
        parser.error(f"--default '{a.default}': no row has this label")
    cost_column, cost_name = COSTS[a.cost]
    if a.print:
        print("case\tmeasure\tname\tcost\terror\trange_low\trange_high\tpareto")
    for case in cases:
        all_runs = [r for r in rows if r["case"] == case
                    and not r["label"].startswith("reference")]
        reference_peak = peaks.get(case, peaks.get(None))
        for measure in a.measures.split(","):
            floor_key, name = MEASURES[measure]
            by_peak = measure == "peak_error" and reference_peak is not None
            if by_peak:
                errors = [abs(number(r["peak"]) / reference_peak - 1) for r in all_runs]
                name += f" against {reference_peak:g} N"
            else:
                errors = [number(r[measure]) for r in all_runs]
                name += " against the reference"
                if len(a.inputs) > 1:
                    print(f"plot_pareto.py: warning: {case} {measure}: each TSV's rows "
                          "are against that TSV's own reference run", file=sys.stderr)
            # Every floor row ('floor_x' of the old default, 'L,floor_x' of
            # run L): the largest spread of any setting in the grid.
            floors = [number(r.get(floor_key)) for r in all_runs
                      if "floor_" in r["label"]]
            floors = [x for x in floors if math.isfinite(x)]
            runs = all_runs
            pts = [(number(r[cost_column]), e) for r, e in zip(runs, errors)]
            ranges = [None] * len(runs)
            if a.group_floors:
                runs, pts, ranges = grouped(runs, pts, by_peak, reference_peak, cost_column)
            fig, ax = plt.subplots(figsize=(7.5, 5))
            if floors and not by_peak:
                ax.axvspan(1e-4, max(floors), color="0.9",
                           label="chaotic floor (step sequence, largest)")
                if a.print:
                    print(f"# {case} {measure}: floor shaded up to {max(floors):.6g}")
            front = pareto(pts)
            for k, ((t, e), r) in enumerate(zip(pts, runs)):
                if not (math.isfinite(t) and math.isfinite(e)):
                    continue
                if a.print:
                    lo, hi = ranges[k] if ranges[k] is not None else (e, e)
                    print(f"{case}\t{measure}\t{r['name']}\t{t:.6g}\t{e:.6g}\t{lo:.6g}\t{hi:.6g}"
                          f"\t{int(k in front)}")
                e = max(e, 1e-4)
                style = dict(marker="*", ms=14, color="C3") \
                    if r["label"] == a.default else dict(marker="o", ms=5,
                                                         color="C0")
                ax.plot(e, t, linestyle="none", **style)
                if ranges[k] is not None:
                    lo, hi = (max(x, 1e-4) for x in ranges[k])
                    ax.plot([lo, hi], [t, t], "-", color=style["color"], lw=0.8)
                ax.annotate(r["name"], (e, t), fontsize=6,
                            xytext=(3, 2), textcoords="offset points")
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
            print(("# " if a.print else "") + "wrote", out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

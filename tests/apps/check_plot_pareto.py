#!/usr/bin/python3
"""benchmarks/time_vs_error/plot_pareto.py on a synthetic run_grid.py TSV
of two cases: the old 'TSV prefix' form writes both measures' figures;
--group-floors makes one point per setting for every measure (mean cost,
the error of the mean peak against --reference-peak, its runs' range) and
marks the front; --exclude leaves labels out (in every TSV or one); the floor shading is
drawn only against the grid's reference; bad options are refused by name with a
non-zero exit."""
import os
import subprocess
import sys
import tempfile

script = os.path.join(os.path.dirname(__file__), "..", "..", "benchmarks", "time_vs_error",
                      "plot_pareto.py")
COLUMNS = ("case", "label", "wall_time(s)", "cpu_time(s)", "dem_particle_steps", "peak",
           "peak_error", "curve_error", "B_sigma_rms", "floor_peak", "floor_curve",
           "floor_B_sigma_rms")
ROWS = [  # case, label, wall, peak, B_sigma_rms
    ("a", "default", 10, 104, 0.10), ("a", "default,floor_0.98", 20, 102, 0.20),
    ("a", "default,floor_1.02", 30, 103, 0.30),
    ("a", "cheap", 5, 120, 0.05), ("a", "slow", 50, 101, 0.40),
    ("b", "default", 7, 50, 0.1), ("b", "fast", 3, 60, 0.2)]


def call(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


with tempfile.TemporaryDirectory() as work:
    tsv = os.path.join(work, "grid.tsv")
    with open(tsv, "w") as f:
        f.write("\t".join(COLUMNS) + "\n")
        for case, label, wall, peak, bs in ROWS:
            f.write("\t".join(map(str, (case, label, wall, 2 * wall, 1e6 * wall, peak,
                                        abs(peak / 100 - 1), 0.01, bs, 0.01, 0.01, 0.02))) + "\n")
    # The old form: TSV and prefix.
    r = call(tsv, os.path.join(work, "old_"))
    assert r.returncode == 0, r
    for case in ("a", "b"):
        for m in ("peak_error", "B_sigma_rms"):
            assert os.path.getsize(os.path.join(work, f"old_{case}_{m}.png")) > 1000, (case, m)
    # Grouped, case a against 100, case b against 50.
    r = call(tsv, "--prefix", os.path.join(work, "g_"), "--reference-peak", "a=100,b=50",
             "--group-floors", "--print")
    assert r.returncode == 0, r
    points = {}
    for line in r.stdout.splitlines()[1:]:
        if not line.startswith("#"):
            case, measure, name, cost, error, lo, hi, front = line.split("\t")
            points[(case, measure, name)] = (float(cost), float(error), float(lo), float(hi),
                                             front == "1")
    g = points[("a", "peak_error", "default (3 runs)")]
    assert abs(g[0] - 20) < 1e-9 and abs(g[1] - 0.03) < 1e-9, g      # mean cost, mean peak 103
    assert abs(g[2] - 0.02) < 1e-9 and abs(g[3] - 0.04) < 1e-9, g    # its runs' range
    assert points[("a", "peak_error", "cheap (1 run)")][4]           # cheapest: on the front
    assert points[("a", "peak_error", "slow (1 run)")][4]            # most accurate: on the front
    assert points[("a", "peak_error", "default (3 runs)")][4]
    # The second measure is grouped too (the mean of its three errors).
    g = points[("a", "B_sigma_rms", "default (3 runs)")]
    assert abs(g[1] - 0.2) < 1e-9 and abs(g[2] - 0.1) < 1e-9 and abs(g[3] - 0.3) < 1e-9, g
    assert not points[("a", "B_sigma_rms", "slow (1 run)")][4]        # dearer and worse
    g = points[("b", "peak_error", "fast (1 run)")]
    assert abs(g[1] - 0.2) < 1e-9, g
    assert len([k for k in points if k[0] == "a" and k[1] == "peak_error"]) == 3, points
    r = call(tsv, "--prefix", os.path.join(work, "x_"), "--exclude", "slow;grid:cheap", "--print",
             "--measures", "peak_error")
    assert r.returncode == 0 and "slow" not in r.stdout and "cheap" not in r.stdout, r
    assert "default,floor_0.98" in r.stdout, r
    # The floor shading (against the grid's reference, not --reference-peak):
    # the largest floor column of the floor rows, 0.01.
    assert "# a peak_error: floor shaded up to 0.01" in r.stdout, r
    r = call(tsv, "--prefix", os.path.join(work, "x_"), "--reference-peak", "a=100,b=50",
             "--print", "--measures", "peak_error")
    assert r.returncode == 0 and "floor shaded" not in r.stdout, r
    # A second TSV that does not exist is not taken for a prefix.
    r = call(tsv, os.path.join(work, "typo.tsv"))
    assert r.returncode != 0 and "typo.tsv" in r.stderr, r
    for args, text in (((tsv, "--exclude", "slow;nope"), "nope"),
                       ((tsv, "--reference-peak", "100"), "give CASE=N"),
                       ((tsv, "--reference-peak", "c=1"), "no case 'c'"),
                       ((tsv, "--reference-peak", "a=-1"), "must be positive"),
                       ((tsv, "--reference-peak", "a=x"), "'x' is not a number"),
                       ((tsv, "--default", "nope"), "--default 'nope'"),
                       ((tsv, "--measures", "peak"), "unknown measure 'peak'"),
                       ((tsv, "--prefix", os.path.join(work, "no", "p_")), "no folder"),
                       ((os.path.join(work, "missing.tsv"), "--prefix", "x"), "missing.tsv")):
        r = call(*args)
        assert r.returncode != 0 and text in r.stderr, (args, r)
print("PLOT_PARETO_OK")

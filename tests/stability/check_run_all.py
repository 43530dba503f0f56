#!/usr/bin/python3
"""benchmarks/stability/run_all.sh --dry-run: it lists every study of the
stability README's table (and the ensembles with --with-ensembles), and
every script and program it names exists; bad arguments are refused.
    check_run_all.py <build dir>"""
import os
import re
import subprocess
import sys

build = os.path.abspath(sys.argv[1])
root = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
script = os.path.join(root, "benchmarks", "stability", "run_all.sh")


def dry(*args):
    r = subprocess.run(["bash", script, "--build", build, "--dry-run", *args],
                       capture_output=True, text=True)
    assert r.returncode == 0, r
    return [l.split(": ", 1) for l in r.stdout.splitlines()]


steps = dry()
names = [n for n, _ in steps]
assert names == ["sweeps_I", "sweeps_I_rate_set", "sweeps_II", "hold_fixed", "hold_servo",
                 "energy_gas", "energy_gas_safety_0.5", "energy_equilibrium", "energy_fcc",
                 "extreme_inputs", "dense_library", "mesh_study", "band_profile",
                 "convergence_cube"], names
assert [n for n, _ in dry("--with-ensembles")][-2:] == ["ensemble_3x1x6", "ensemble_4x1x8"]
named = 0
for name, command in steps:
    for token in re.findall(r"[^\s';|]+", command):
        if token.endswith((".py", ".sh")) or os.path.basename(token).startswith("femxdem-"):
            assert os.path.isfile(token), (name, token)
            named += 1
assert named >= 14, named
# Every study of the README's table is among the steps.
readme = open(os.path.join(root, "benchmarks", "stability", "README.md")).read()
for tool in set(re.findall(r"`(?:benchmarks/stability/|build/benchmarks/)([a-z_-]+)", readme)):
    if tool != "run_all.sh" and tool != "plot_long_hold":
        assert any(tool in c for _, c in steps), tool
for args, text in ((("--bogus",), "unknown argument '--bogus'"),
                   (("--build", "/nonexistent"), "no such folder")):
    r = subprocess.run(["bash", script, *args, "--dry-run"], capture_output=True, text=True)
    assert r.returncode != 0 and text in r.stderr, (args, r)
print("RUN_ALL_OK")

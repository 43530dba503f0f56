#!/usr/bin/python3
"""scripts/extra_ctt.py: its dry run names the six committed 40 % CTTs
(100 kPa, samples I and II, seeds 1-3) as done and new ones as to run (the
rate and strain in their names); the .prm it plans for each committed run
has that run's entries; a run whose .prm holds other settings is reported
('differs') and refused; bad input is refused by name with a non-zero exit."""
import os
import subprocess
import sys
import tempfile

root = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
script = os.path.join(root, "scripts", "extra_ctt.py")
extra = os.path.join(root, "benchmarks", "paper_campaign", "extra")
sys.path.insert(0, os.path.join(root, "scripts"))
import extra_ctt  # noqa: E402


def call(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


r = call("--pressures", "100000", "--seeds", "1,2,3", "--dry-run")
assert r.returncode == 0, r
names = [f"{p}{s}_ctt_100000_40pct" for p in ("", "seed_2_", "seed_3_") for s in ("I", "II")]
assert sorted(r.stdout.split("\n")[:-1]) == sorted(f"{n} done" for n in names), r.stdout
r = call("--pressures", "50000", "--samples", "II", "--final", "0.304", "--rate", "25", "--dry-run")
assert r.returncode == 0 and r.stdout == "II_ctt_50000_30.4pct_rate25 to run\n", r

# The planned .prm of every committed run has its entries (paths from
# benchmarks/ on, as the committed files name their machine's root).
jobs = extra_ctt.plan(["I", "II"], [100000.0], [1, 2, 3], 0.4, 50.0,
                      os.path.join(root, "benchmarks", "paper_campaign", "data"), extra)
assert sorted(n for n, _, _ in jobs) == sorted(names), jobs
for name, d, text in jobs:
    committed = extra_ctt.entries(open(os.path.join(extra, name + ".prm")).read())
    assert extra_ctt.entries(text) == committed, (name, extra_ctt.entries(text), committed)
    assert any("Final axial strain = 0.4" in e for e in committed), committed
    assert any(("2.5e+07" if "_II_" in "_" + name else "5e+06") in e for e in committed), committed

# A .prm with other settings beside a run: reported and refused.
with tempfile.TemporaryDirectory() as work:
    data = os.path.join(root, "benchmarks", "paper_campaign", "data")
    (_, _, text), = extra_ctt.plan(["I"], [25000.0], [1], 0.4, 50.0, data, work)
    args = ("--samples", "I", "--pressures", "25000", "--out", work, "--build", "/nonexistent")
    prm = os.path.join(work, "I_ctt_25000_40pct.prm")
    with open(prm, "w") as f:  # the planned .prm itself: a run to resume
        f.write(text)
    r = call(*args, "--dry-run")
    assert r.returncode == 0 and r.stdout == "I_ctt_25000_40pct to run\n", r
    slower = text.replace("Axial strain rate  = 50", "Axial strain rate  = 25")
    assert slower != text
    with open(prm, "w") as f:  # the same run at another rate only
        f.write(slower)
    r = call(*args, "--dry-run")
    assert r.returncode == 0 and r.stdout == "I_ctt_25000_40pct differs\n", r
    r = call(*args)
    assert r.returncode != 0 and "I_ctt_25000_40pct.prm" in r.stderr and "other settings" in r.stderr, r
    assert sorted(os.listdir(work)) == ["I_ctt_25000_40pct.prm"], os.listdir(work)

for args, text in ((("--samples", "III"), "unknown sample 'III'"),
                   (("--samples", ""), "unknown sample ''"),
                   (("--samples", "I,I"), "given twice"),
                   (("--pressures", "1e5,x"), "'x' is not a number"),
                   (("--pressures", "nan"), "nan must be positive"),
                   (("--pressures", "1e5,1e5"), "1e5 is given twice"),
                   (("--seeds", "0"), "--seeds '0'"),
                   (("--final", "0.1"), "--final 0.1"),
                   (("--rate", "0"), "--rate 0"),
                   (("--jobs", "0"), "--jobs 0"),
                   (("--seeds", "9"), "seed_9"),
                   (("--build", "/nonexistent"), "no femxdem-rve in /nonexistent")):
    r = call(*args, *(() if args[0] == "--build" else ("--dry-run",)))
    assert r.returncode != 0 and text in r.stderr and r.stdout == "", (args, r)
print("EXTRA_CTT_OK")

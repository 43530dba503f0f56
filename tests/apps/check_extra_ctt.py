#!/usr/bin/python3
"""scripts/extra_ctt.py: its dry run names the six committed 40 % CTTs
(100 kPa, samples I and II, seeds 1-3) as done and a new one as to run; the
.prm it would write for a committed run has that run's entries; bad input
is refused by name with a non-zero exit."""
import os
import subprocess
import sys

root = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
script = os.path.join(root, "scripts", "extra_ctt.py")


def call(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


r = call("--pressures", "100000", "--seeds", "1,2,3", "--dry-run")
assert r.returncode == 0, r
lines = sorted(r.stdout.split("\n")[:-1])
assert lines == sorted(f"{p}{s}_ctt_100000_40pct done" for p in ("", "seed_2_", "seed_3_")
                       for s in ("I", "II")), lines
r = call("--pressures", "50000", "--samples", "II", "--final", "0.3", "--dry-run")
assert r.returncode == 0 and r.stdout == "II_ctt_50000_30pct to run\n", r

# The .prm of a committed run, written again, has the same entries.
sys.path.insert(0, os.path.join(root, "scripts"))
from paper_campaign import SAMPLES, case_prm  # noqa: E402
import tempfile  # noqa: E402

committed = os.path.join(root, "benchmarks", "paper_campaign", "extra", "II_ctt_100000_40pct.prm")
with tempfile.TemporaryDirectory() as work:
    d = os.path.join(root, "benchmarks", "paper_campaign", "extra", "II_ctt_100000_40pct")
    case_prm(os.path.join(work, "x.prm"), SAMPLES["II"],
             os.path.join(root, "benchmarks", "paper_campaign", "data", "seed_1", "packing.h5"), d,
             "\n".join(["  set Type               = ctt", "  set Axial strain rate  = 50",
                        "  set Final axial strain = 0.4", "  set Confining pressure = 100000"]))
    entries = lambda path: [" ".join(l.replace("=", " = ").split()) for l in open(path)]
    # paths are absolute in the committed file (its machine's root)
    norm = lambda path: [e.split("/benchmarks/")[-1] for e in entries(path)]
    assert norm(os.path.join(work, "x.prm")) == norm(committed), (
        norm(os.path.join(work, "x.prm")), norm(committed))

for args, text in ((("--samples", "III"), "unknown sample 'III'"),
                   (("--pressures", "1e5,x"), "--pressures '1e5,x'"),
                   (("--seeds", "0"), "--seeds '0'"),
                   (("--final", "0.1"), "--final"),
                   (("--seeds", "9"), "seed_9"),
                   (("--build", "/nonexistent"), "no femxdem-rve in /nonexistent")):
    r = call(*args, *(() if args[0] == "--build" else ("--dry-run",)))
    assert r.returncode != 0 and text in r.stderr and r.stdout == "", (args, r)
print("EXTRA_CTT_OK")

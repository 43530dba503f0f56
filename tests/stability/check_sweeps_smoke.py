#!/usr/bin/python3
"""ctest stability.sweeps_smoke: benchmarks/stability/run_sweeps.py --smoke
(two values per sweep, CTT to 0.5 % from the bonded 150-sphere sample) runs,
writes every TSV and PNG, and each numerical parameter behaves as
docs/stability.md says:
  - Time step safety 0.25 against 0.5: the same response before the peak
    (to 0.5 % strain: q within 2 %, the floor of docs/stability.md, and
    the q(eps) curve within 3 % L2; measured 1.1 % and 1.5 %; the peak at
    3 % strain is 3.8 % higher at 0.5, docs/stability.md);
  - inertial number 1e-2 against 1e-3: q_peak at least 20 % higher (the
    rate effect; measured +29 %): the rate reaches the RVE;
  - Density scaling 10 against 1: a different run (more than 1 % in
    q_peak; measured +7.0 %) in fewer steps: the scaling reaches the RVE
    (a saved sample used to keep its masses and time step);
  - Local damping 0.5 against 0.7: a different run (the damping reaches it);
  - the CSR at a set rate (rate_set, I = 1e-3 and 1e-2, CSR strain rate):
    the measured inertial number of the approaches within a factor 1.5 of
    the set one (measured 1.14e-3 and 8.7e-3: the rate reaches the RVE,
    where the servo-capped CSR stayed below 6e-4), and the same end state
    after equilibration (|de| <= 1e-3; measured 7e-5);
  - --expected-failures: with a femxdem-rve that fails the damping-0.5 run
    (a wrapper in a fake build folder), the damping sweep exits 1, and 0
    when that run is named as expected to fail (sample II's undamped CTT in
    run_all.sh), the failed run is not repeated by the second sweep (its
    exit code is cached with its .prm); a malformed entry is refused.
    usage: check_sweeps_smoke.py <build dir> <work dir>
"""
import csv
import os
import shlex
import shutil
import subprocess
import sys

build, work = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
script = os.path.join(here, "..", "..", "benchmarks", "stability",
                      "run_sweeps.py")
shutil.rmtree(work, ignore_errors=True)
subprocess.check_call([sys.executable, script, "--build", build, "--smoke",
                       "--work", work, "--tests", "ctt"])
subprocess.check_call([sys.executable, script, "--build", build, "--smoke",
                       "--work", work, "--tests", "csr", "--sweeps",
                       "rate_set"])
failures = []


def rows(sweep, test="ctt"):
    path = os.path.join(work, f"{test}_{sweep}.tsv")
    with open(path) as f:
        r = list(csv.DictReader(f, delimiter="\t"))
    if len(r) != 2:
        failures.append(f"{path}: {len(r)} rows, expected 2")
    if not os.path.getsize(os.path.join(work, f"{test}_{sweep}.png")):
        failures.append(f"{test}_{sweep}.png is empty")
    return {float(x["value"]): x for x in r}


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


s = rows("safety")
check(abs(float(s[0.5]["q_peak_dev"])) <= 0.02,
      f"safety 0.5 vs 0.25: q_peak {float(s[0.5]['q_peak_dev']):+.2%} (<= 2 %)")
check(float(s[0.5]["curve_dev"]) <= 0.03,
      f"safety 0.5 vs 0.25: curve {float(s[0.5]['curve_dev']):.2%} (<= 3 %)")
check(float(s[0.25]["steps"]) > 1.8 * float(s[0.5]["steps"]),
      "safety 0.25 takes about twice the steps of 0.5")
r = rows("rate")
check(float(r[0.01]["q_peak_dev"]) >= 0.2,
      f"I = 1e-2 vs 1e-3: q_peak {float(r[0.01]['q_peak_dev']):+.1%} (>= +20 %)")
d = rows("density")
check(abs(float(d[10]["q_peak_dev"])) > 0.01,
      f"density scaling 10 vs 1: q_peak {float(d[10]['q_peak_dev']):+.2%} (> 1 %)")
check(float(d[10]["steps"]) < 0.5 * float(d[1]["steps"]),
      "density scaling 10 runs in fewer steps (sqrt 10 larger time step)")
m = rows("damping")
check(float(m[0.5]["curve_dev"]) > 0,
      f"damping 0.5 vs 0.7: curve {float(m[0.5]['curve_dev']):.2%} (> 0)")
c = rows("rate_set", "csr")
for set_i in (1e-3, 1e-2):
    got = float(c[set_i]["inertial_number"])
    check(set_i / 1.5 <= got <= 1.5 * set_i,
          f"CSR at a set rate, I = {set_i:g}: measured I = {got:.3g} "
          "(within x1.5)")
check(abs(float(c[1e-2]["e_dev"])) <= 1e-3,
      f"CSR at I = 1e-2 vs 1e-3: end e {float(c[1e-2]['e_dev']):+.2e} "
      "(|de| <= 1e-3)")
# --expected-failures, on a femxdem-rve that fails one run.
fake = os.path.join(work, "fake_build")
os.makedirs(os.path.join(fake, "apps"), exist_ok=True)
wrapper = os.path.join(fake, "apps", "femxdem-rve")
with open(wrapper, "w") as f:
    f.write("#!/bin/bash\n"
            "if grep -q 'Local damping = 0.5$' \"$1\"; then echo refused; "
            f"echo x >> {shlex.quote(os.path.join(work, 'failed_calls'))}; "
            "exit 1; fi\n"
            f"exec {shlex.quote(os.path.join(os.path.abspath(build), 'apps', 'femxdem-rve'))}"
            " \"$@\"\n")
os.chmod(wrapper, 0o755)
fake_work = os.path.join(work, "expected_failures")
os.makedirs(fake_work, exist_ok=True)
shutil.copy(os.path.join(work, "sample_150.h5"), fake_work)


def sweep_damping(*extra):
    p = subprocess.run([sys.executable, script, "--build", fake, "--smoke",
                        "--work", fake_work, "--tests", "ctt", "--sweeps",
                        "damping", *extra], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


code, out = sweep_damping()
check(code == 1, f"a failed run makes the exit status 1 (got {code})")
code, out = sweep_damping("--expected-failures", "damping=0.5")
check(code == 0 and "failed, as expected" in out,
      f"an expected failure does not (exit {code})")
calls = len(open(os.path.join(work, "failed_calls")).readlines())
check(calls == 1, f"a failed run is cached, not repeated ({calls} calls)")
code, out = sweep_damping("--expected-failures", "dampng=0.5")
check(code != 0 and "--expected-failures 'dampng=0.5'" in out,
      "a malformed --expected-failures is refused by name")
if failures:
    print(f"{len(failures)} failed")
    sys.exit(1)
print("stability sweeps smoke ok")

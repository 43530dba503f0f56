#!/usr/bin/python3
"""benchmarks/stability/run_all.sh --dry-run: every command of the
stability README's table (the build folder put in, '[...]' options left
out, 'fixed|servo' both) is among its steps, word for word in order (with
--with-ensembles for the ensemble command), each command a step of its own
(so a step changed cannot hide behind another that holds the same
words), every script and program the steps name exists, no step repeats
another, and bad arguments are refused; then --only runs two steps for
real on stub programs (words intact through a path with a space and a
quote, logs, times, a failing step named and the exit 1).
    check_run_all.py <build dir>"""
import os
import re
import shlex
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


steps = dry("--with-ensembles")
assert [n for n, _ in dry()] == [n for n, _ in steps][:-2], "the ensembles only with --with-ensembles"
commands = [c for _, c in steps]
assert len(set(commands)) == len(commands), "a step repeats another"


def contains(words, command):
    """words appear in command's words in this order (paths as given)."""
    it = iter(shlex.split(command))
    return all(any(w == c for c in it) for w in words)


readme = open(os.path.join(root, "benchmarks", "stability", "README.md")).read()
table = re.findall(r"^\| `((?:benchmarks|build/benchmarks)/[^`]*)` \|", readme, re.M)
assert len(table) >= 10, table
checked = 0
candidates = []
for entry in table:
    entry = re.sub(r"\s*\[[^]]*\]", "", entry).replace("\\|", "|")
    variants = [entry]
    if "fixed|servo" in entry:
        variants = [entry.replace("fixed|servo", m) for m in ("fixed", "servo")]
    for v in variants:
        words = []
        for w in shlex.split(v):
            if "<" in w or w == "...":
                continue  # placeholders of the README (run folders)
            if w.startswith("build/") or w == "build":
                w = build + w[len("build"):]
            elif w.startswith("benchmarks/"):
                w = os.path.join(root, w)
            words.append(w)
        candidates.append((v, [i for i, c in enumerate(commands)
                               if contains(words, c)]))
        assert candidates[-1][1], (v, words)
        checked += 1


def assign(k, taken):
    """Each README command its own step (augmenting paths): a step that
    only one command's words fit cannot be claimed by another one."""
    for i in candidates[k][1]:
        if i in seen:
            continue
        seen.add(i)
        if i not in taken or assign(taken[i], taken):
            taken[i] = k
            return True
    return False


taken = {}
for k in range(len(candidates)):
    seen = set()
    assert assign(k, taken), ("no step of its own", candidates[k][0])
assert checked >= 12, checked
for name, command in steps:
    for token in shlex.split(command):
        if token.endswith((".py", ".sh")) or os.path.basename(token).startswith("femxdem-"):
            assert os.path.isfile(token), (name, token)
for args, text in ((("--bogus",), "unknown argument '--bogus'"),
                   (("--build", "/nonexistent"), "no such folder")):
    r = subprocess.run(["bash", script, *args, "--dry-run"], capture_output=True, text=True)
    assert r.returncode != 0 and text in r.stderr, (args, r)
# A real run of two steps on stub programs in a fake build folder whose
# path holds a space and a quote: each stub gets its words intact, each
# step its log and time, and a failing step is named and makes the exit 1.
import tempfile  # noqa: E402
fake = os.path.join(tempfile.mkdtemp(), "fake b'uild")
for program in ("apps/femxdem-rve", "apps/femxdem-bvp",
                "benchmarks/femxdem-long-hold",
                "benchmarks/femxdem-energy-conservation"):
    path = os.path.join(fake, program)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write('#!/bin/bash\nprintf "[%s]" "$@"; echo\n'
                '[[ $1 == *servo* || $2 == servo ]] && exit 3\nexit 0\n')
    os.chmod(path, 0o755)
r = subprocess.run(["bash", script, "--build", fake, "--only",
                    "hold_fixed,energy_gas"], capture_output=True, text=True)
assert r.returncode == 0, r
log = open(os.path.join(fake, "stability_all", "hold_fixed.log")).read()
assert log.strip() == f"[{fake}/stability/sample_150.h5][fixed][10000000]", log
times = open(os.path.join(fake, "stability_all", "times_only.tsv")).read().split("\n")
assert not os.path.exists(os.path.join(fake, "stability_all", "times.tsv"))
assert [t.split("\t")[0] for t in times if t][1:] == ["hold_fixed", "energy_gas"], times
r = subprocess.run(["bash", script, "--build", fake, "--only",
                    "hold_servo,energy_gas"], capture_output=True, text=True)
assert r.returncode == 1 and "step hold_servo failed (exit 3)" in r.stderr \
    and "failed: hold_servo " in r.stderr, r
for only, text in (("nope", "no step 'nope'"), ("hold", "no step 'hold'"),
                   ("", "needs step names"), ("hold_fixed,", "needs step names"),
                   (",", "needs step names")):
    r = subprocess.run(["bash", script, "--build", fake, "--only", only],
                       capture_output=True, text=True)
    assert r.returncode == 1 and text in r.stderr, (only, r)
import shutil  # noqa: E402
shutil.rmtree(os.path.dirname(fake))
print("RUN_ALL_OK")

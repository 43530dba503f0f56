#!/usr/bin/env bash
# check_outputs_renamed.sh <femxdem-bvp> <valid.prm>: which femxdem-bvp
# outputs are written under a temporary name and renamed (README.md,
# Conventions), seen in the system calls of a 1-step run with every output
# on (strace): parameters.prm, load_displacement.tsv, steps.tsv,
# summary.tsv, run_statistics.tsv, solution.pvd and gauss_points_NNNN.h5
# each go to NAME.part and are renamed to NAME; the checkpoint is written
# into checkpoint.tmp/ and the directory renamed. The VTU/PVTU files and the
# HDF5/XDMF fields (written by deal.II) are opened under their own names:
# listed as such, so that a change either way fails until the README is
# changed too. Any other file written in the output directory fails.
# Skipped (exit 77) where strace is missing or may not trace.
set -euo pipefail
bvp=$1 base=$2
command -v strace > /dev/null || { echo "strace not installed: skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
strace -f -qq -o probe.trace true 2> /dev/null || { echo "strace cannot trace here: skipped"; exit 77; }
sed -e "s|set Directory = hostile_output|set Directory = out|" \
    -e "s|set Model = linear elastic|set Model = von Mises|" \
    -e "s|set VTU       = false|set VTU = true\n  set HDF5 = true\n  set Gauss point data = true\n  set Checkpoint every = 1\n  set Summary variables = equivalent_plastic_strain|" \
    "$base" > case.prm
grep -q "set HDF5 = true" case.prm
strace -f -qq -e trace=openat,open,creat,rename,renameat,renameat2 -o run.trace \
  "$bvp" --threads 1 case.prm > run.log 2>&1 || { cat run.log; exit 1; }
grep -q "^done:" run.log
/usr/bin/python3 - run.trace <<'PY'
import re, sys
opened, renamed = [], {}
for line in open(sys.argv[1]):
    m = re.search(r'open(?:at)?\((?:AT_FDCWD, )?"(?:[^"]*/)?(out/[^"]*)", ([A-Z_|]+)', line)
    if m and re.search(r"O_WRONLY|O_RDWR|O_CREAT", m.group(2)) and "= -1" not in line:
        opened.append(m.group(1))
    m = re.search(r'rename(?:at2?)?\((?:AT_FDCWD, )?"(?:[^"]*/)?(out/[^"]*)", (?:AT_FDCWD, )?"(?:[^"]*/)?(out/[^"]*)"', line)
    if m and "= -1" not in line:
        renamed[m.group(1)] = m.group(2)
atomic = ["parameters.prm", "load_displacement.tsv", "steps.tsv", "summary.tsv",
          "run_statistics.tsv", "solution.pvd", "gauss_points_0000.h5", "gauss_points_0001.h5"]
direct = ["solution_0000.0.vtu", "solution_0000.pvtu", "solution_0001.0.vtu",
          "solution_0001.pvtu", "solution_0000.h5", "solution_0001.h5", "solution.xdmf"]
bad = []
for name in atomic:
    if "out/" + name in opened:
        bad.append(f"{name} is written under its own name")
    if "out/" + name + ".part" not in opened or renamed.get("out/" + name + ".part") != "out/" + name:
        bad.append(f"{name} is not written to {name}.part and renamed")
for name in direct:
    if "out/" + name not in opened:
        bad.append(f"{name} is not written under its own name (README.md says it is)")
if renamed.get("out/checkpoint.tmp") != "out/checkpoint" or \
        not any(f.startswith("out/checkpoint.tmp/") for f in opened):
    bad.append("the checkpoint is not written into checkpoint.tmp/ and renamed")
known = {"out/" + n for n in atomic + direct} | {"out/" + n + ".part" for n in atomic}
others = sorted(set(f for f in opened if f not in known and not f.startswith("out/checkpoint.tmp/")
                    and f != "out/.femxdem_write_probe"  # the start-up write probe
                    and not re.search(r"\.locktest\.\d+$", f)))  # deal.II's HDF5 lock probe
if others:
    bad.append(f"other files written: {others}")
if bad:
    print("\n".join(bad))
    sys.exit(1)
print(f"through a temporary name: {', '.join(atomic)}, checkpoint/")
print(f"under their own name: {', '.join(direct)}")
PY
echo OUTPUTS_RENAMED_OK

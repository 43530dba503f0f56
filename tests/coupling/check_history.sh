#!/usr/bin/env bash
# check_history.sh <femxdem-bvp> <case.prm> <sample.h5> <python>: a Gauss
# point selected by 'History points' writes its RVE series (one row per
# step, RVE-mode columns) and particle + bond snapshots that parse as VTU;
# summary.tsv and gauss_points_NNNN.h5 carry B_sigma and its law error; and
# at every step each history row equals one Gauss point of the HDF5 fields
# (B_N, B_0, B_sigma, e, Z, eps_d_p, intact bonds, p and q of the stress).
set -euo pipefail
bvp=$1 prm=$2 sample=$3 python=$4
work=$(mktemp -d history.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
sed -e "s|@DIR@|out|" -e "s|@SAMPLE@|$sample|" \
    -e 's|    set Tangent = sample moduli|    set Tangent = sample moduli\n    set History points = 0.5, 0.5, 0.5\n    set History radius = 0.55\n    set Snapshot every = 2|' \
    -e 's|  set Checkpoint every = 2|  set Summary variables = B_sigma_error\n  set Gauss point data = true|' "$prm" > case.prm
"$bvp" --threads 1 case.prm > log
n_steps=$(grep -c "^step " log)
"$python" - "$n_steps" <<'PY'
import glob, sys, xml.etree.ElementTree as ET
import h5py
n_steps = int(sys.argv[1])
tsv = sorted(glob.glob("out/rve_history/rve_*.tsv"))
assert tsv, "no history file"
rows = [l for l in open(tsv[0]) if l[0].isdigit()]
assert len(rows) == n_steps + 1, (len(rows), n_steps)
assert open(tsv[0]).readlines()[1].startswith("fem_step\tdem_step"), "header"
vtus = sorted(glob.glob(tsv[0][:-4] + "_*.vtu"))
assert len(vtus) == n_steps // 2 + 1, (len(vtus), n_steps)
piece = ET.parse(vtus[0]).getroot().find("UnstructuredGrid/Piece")
n_points, n_cells = int(piece.get("NumberOfPoints")), int(piece.get("NumberOfCells"))
assert n_points == 150 and n_cells > n_points, (n_points, n_cells)  # particles + bonds
summary = open("out/summary.tsv").readline().split("\t")
assert "B_sigma_error_rms" in summary
f = h5py.File(sorted(glob.glob("out/gauss_points_*.h5"))[-1], "r")
assert f["B_sigma"].shape == (16,) and "B_sigma_law" in f and "fabric_anisotropy" in f
print("history, snapshots (%d bonds drawn), summary and Gauss point data ok" % (n_cells - n_points))

# Values: at every step, each history point's row (written from its RVE
# state) equals one Gauss point of gauss_points_NNNN.h5 in B_N, B_0, B_sigma,
# e, Z, eps_d_p, the intact-bond fraction and p, q from the stored stress
# (tension positive there), to the 8 digits of the history file.
import math
import numpy as np
def close(a, b):
    return abs(a - b) <= 1e-7 * max(abs(a), abs(b)) + 1e-12
histories = []
for t in tsv:
    lines = [l.split("\t") for l in open(t) if l[0].isdigit()]
    histories.append({int(r[0]): [float(x) for x in r] for r in lines})
files = sorted(glob.glob("out/gauss_points_*.h5"))
assert len(files) == n_steps + 1, (len(files), n_steps)
checked = 0
for step, name in enumerate(files):
    g = h5py.File(name, "r")
    sxx, syy, szz = g["stress_xx"][:], g["stress_yy"][:], g["stress_zz"][:]
    sxy, sxz, syz = g["stress_xy"][:], g["stress_xz"][:], g["stress_yz"][:]
    p = -(sxx + syy + szz) / 3
    dev2 = ((sxx - syy) ** 2 + (syy - szz) ** 2 + (szz - sxx) ** 2) / 2 + \
        3 * (sxy ** 2 + sxz ** 2 + syz ** 2)
    q = np.sqrt(dev2)
    used = set()
    for h in histories:
        r = h[step]
        # columns: p 5, q 6, void_ratio 7, B_N 8, B_0 9, B_sigma 10, Z 11,
        # intact_bonds 12, eps_d_p 14
        want = [(p, r[5]), (q, r[6]), (g["void_ratio"][:], r[7]),
                (g["B_N"][:], r[8]), (g["B_0"][:], r[9]),
                (g["coordination_number"][:], r[11]),
                (g["eps_d_p"][:], r[14]),
                (g["intact_bond_fraction"][:], r[12] / 304.)]
        match = [k for k in range(len(p)) if k not in used and
                 all(close(float(a[k]), b) for a, b in want) and
                 (close(float(g["B_sigma"][k]), r[10]) or
                  (math.isnan(g["B_sigma"][k]) and math.isnan(r[10])))]
        # (at step 0 all points hold the same sample state)
        assert match, (name, "history row", r, "matches no Gauss point")
        used.add(match[0])
        checked += 1
print("history rows equal their Gauss points' fields: %d point-steps" % checked)
PY
echo HISTORY_OK

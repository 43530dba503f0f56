#!/usr/bin/env bash
# check_history.sh <femxdem-bvp> <case.prm> <sample.h5> <python>: the Gauss
# points selected by 'History points' (one in each cell) write their RVE
# series (one row per step, RVE-mode columns) and particle + bond snapshots
# that parse as VTU; summary.tsv and gauss_points_NNNN.h5 carry B_sigma and
# its law error; and at every step each history file's row equals the
# Gauss point at its history position in gauss_points_NNNN.h5 (B_N, B_0,
# B_sigma, e, Z, eps_d_p, intact-bond fraction, p and q of the stress).
set -euo pipefail
bvp=$1 prm=$2 sample=$3 python=$4
work=$(mktemp -d history.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
# Two history points, each within 0.1 of one Gauss point (of the lower cell,
# local index 0, and of the upper cell, local index 7; the Gauss points are
# 0.58 apart).
sed -e "s|@DIR@|out|" -e "s|@SAMPLE@|$sample|" \
    -e 's|    set Tangent = sample moduli|    set Tangent = sample moduli\n    set History points = 0.2, 0.2, 0.2; 0.8, 0.8, 1.8\n    set History radius = 0.1\n    set Snapshot every = 2|' \
    -e 's|  set Checkpoint every = 2|  set Summary variables = B_sigma_error\n  set Gauss point data = true|' "$prm" > case.prm
grep -q "set History points = 0.2" case.prm
"$bvp" --threads 1 case.prm > log
n_steps=$(grep -c "^step " log)
"$python" - "$n_steps" "$sample" case.prm <<'PY'
import glob, math, os, re, sys, xml.etree.ElementTree as ET
import h5py
import numpy as np
n_steps, sample, prm = int(sys.argv[1]), sys.argv[2], open(sys.argv[3]).read()
with h5py.File(sample, "r") as s:
    n_particles = len(s["particles/radius"])
    n_bonds0 = int(np.count_nonzero(s["bonds/intact"][:]))  # the sample's intact bonds
tsv = sorted(glob.glob("out/rve_history/rve_*.tsv"))
assert tsv, "no history file"
for t in tsv:
    rows = [l for l in open(t) if l[0].isdigit()]
    assert len(rows) == n_steps + 1, (t, len(rows), n_steps)
    assert open(t).readlines()[1].startswith("fem_step (-)\tdem_step (-)\ttime (s)"), (t, "header")
    vtus = sorted(glob.glob(t[:-4] + "_*.vtu"))
    assert len(vtus) == n_steps // 2 + 1, (t, len(vtus), n_steps)
piece = ET.parse(vtus[0]).getroot().find("UnstructuredGrid/Piece")
n_points, n_cells = int(piece.get("NumberOfPoints")), int(piece.get("NumberOfCells"))
assert n_points == n_particles and n_cells > n_points, (n_points, n_particles, n_cells)  # particles + bonds
summary = open("out/summary.tsv").readline().split("\t")
assert "B_sigma_error_rms (-)" in summary and "B_sigma_error_max_x (m)" in summary, summary
files = sorted(glob.glob("out/gauss_points_*.h5"))
assert len(files) == n_steps + 1, (len(files), n_steps)
f = h5py.File(files[-1], "r")
# Two Q1 cells, 8 Gauss points each.
assert f["B_sigma"].shape == (16,) and "B_sigma_law" in f and "fabric_anisotropy" in f
print("history, snapshots (%d bonds drawn), summary and Gauss point data ok" % (n_cells - n_points))

# Which Gauss point each history file belongs to: the one within History
# radius of a History point (exactly one per point), by its coordinates in
# gauss_points_NNNN.h5; the file name rve_<cell>_<q> gives its local index q,
# deal.II's tensor-product order (x fastest; bit d set where the point lies
# in the upper half of its unit cell along axis d). The two points have
# different q (0 and 7), so q identifies the point; their cells differ.
centres = [np.array([float(v) for v in e.split(",")])
           for e in re.search(r"set History points\s*=\s*(.*)", prm).group(1).split(";")]
radius = float(re.search(r"set History radius\s*=\s*(\S+)", prm).group(1))
X = np.stack([f["x"][:], f["y"][:], f["z"][:]], axis=1)
selected = []
for c in centres:
    near = [k for k in range(len(X)) if np.linalg.norm(X[k] - c) <= radius]
    assert len(near) == 1, ("History point", c, "Gauss points within", radius, near)
    selected.append(near[0])
def local_q(x):
    return sum(1 << d for d in range(3) if x[d] - math.floor(x[d]) > 0.5)
point_of_q = {local_q(X[k]): k for k in selected}
assert sorted(point_of_q) == [0, 7], point_of_q
assert len(tsv) == len(selected), ("history files", tsv, "for Gauss points", selected)
names = [re.fullmatch(r"rve_([0-9a-f]+)_([0-9]+)\.tsv", os.path.basename(t)) for t in tsv]
assert all(names), tsv
assert len({m.group(1) for m in names}) == 2, ("two cells", tsv)
point_of_file = {t: point_of_q[int(m.group(2))] for t, m in zip(tsv, names)}

# Values: at every step, each history file's row (written from its RVE
# state) equals its Gauss point in gauss_points_NNNN.h5 (whose coordinates
# do not change) in B_N, B_0, B_sigma, e, Z, eps_d_p, the intact-bond
# fraction (intact bonds over the sample's) and p, q from the stored stress
# (tension positive there), to the 8 digits of the history file. At the
# last step no other Gauss point matches the row: a wrong tie would fail.
def close(a, b):
    return abs(a - b) <= 1e-7 * max(abs(a), abs(b)) + 1e-12
histories = {}
for t in tsv:
    lines = [l.split("\t") for l in open(t) if l[0].isdigit()]
    histories[t] = {int(r[0]): [float(x) for x in r] for r in lines}
    assert histories[t][0][12] == n_bonds0, (t, "intact bonds at step 0", histories[t][0][12], n_bonds0)
checked = 0
for step, name in enumerate(files):
    g = h5py.File(name, "r")
    assert np.array_equal(np.stack([g["x"][:], g["y"][:], g["z"][:]], axis=1), X), (name, "coordinates")
    sxx, syy, szz = g["stress_xx"][:], g["stress_yy"][:], g["stress_zz"][:]
    sxy, sxz, syz = g["stress_xy"][:], g["stress_xz"][:], g["stress_yz"][:]
    p = -(sxx + syy + szz) / 3
    dev2 = ((sxx - syy) ** 2 + (syy - szz) ** 2 + (szz - sxx) ** 2) / 2 + \
        3 * (sxy ** 2 + sxz ** 2 + syz ** 2)
    q = np.sqrt(dev2)
    for t, h in histories.items():
        r = h[step]
        # columns: p 5, q 6, void_ratio 7, B_N 8, B_0 9, B_sigma 10, Z 11,
        # intact_bonds 12, eps_d_p 14
        want = [("p", p, r[5]), ("q", q, r[6]), ("void_ratio", g["void_ratio"][:], r[7]),
                ("B_N", g["B_N"][:], r[8]), ("B_0", g["B_0"][:], r[9]),
                ("coordination_number", g["coordination_number"][:], r[11]),
                ("eps_d_p", g["eps_d_p"][:], r[14]),
                ("intact_bond_fraction", g["intact_bond_fraction"][:], r[12] / n_bonds0)]
        def matches(k):
            bs = float(g["B_sigma"][k])
            return all(close(float(a[k]), b) for _, a, b in want) and \
                (close(bs, r[10]) or (math.isnan(bs) and math.isnan(r[10])))
        k = point_of_file[t]
        assert matches(k), (name, t, "Gauss point", k, X[k].tolist(), "row", r,
                            [(n, float(a[k]), b) for n, a, b in want], float(g["B_sigma"][k]))
        if step == len(files) - 1:
            others = [j for j in range(len(X)) if j != k and matches(j)]
            assert not others, (name, t, "also matches Gauss points", others)
        checked += 1
print("history rows equal the Gauss points at their history positions: %d files, "
      "%d point-steps (%d intact bonds in the sample)" % (len(tsv), checked, n_bonds0))
PY
echo HISTORY_OK

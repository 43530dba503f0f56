#!/usr/bin/env bash
# check_history.sh <femxdem-bvp> <case.prm> <sample.h5> <python>: a Gauss
# point selected by 'History points' writes its RVE series (one row per
# step, RVE-mode columns) and particle + bond snapshots that parse as VTU;
# summary.tsv and gauss_points_NNNN.h5 carry B_sigma and its law error.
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
PY
echo HISTORY_OK

#!/usr/bin/env bash
# Builds (Release) and runs the main job on a small default scene:
#  1. RVE mode: a 300-sphere bonded sample (generated, K0-preconsolidated at
#     12.5 kPa, bonded), conventional triaxial test at sigma_3 = 50 kPa to 3 %
#     axial strain -> output/ctt/series.tsv (+ series.png), about 20 s;
#  2. FEM x DEM: the 150-sphere sample apps/bvp/samples/sample_150.h5 is
#     prepared (4 s), then one cube element with 8 Gauss points (8 RVEs) is
#     sheared in a drained triaxial test by femxdem-bvp (about 5 s) ->
#     output/cube_ctt/ (ParaView solution.pvd, load_displacement.tsv,
#     summary.tsv, rve_history/, and PNG plots).
# Usage: scripts/quickstart.sh [build dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${1:-$root/build}") # absolute: the script changes directory
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target femxdem-rve femxdem-bvp
cd "$root"
# Paths in a .prm start at its folder; --output puts the results under
# ./output here (the sample_I.h5 the CTT saves goes to
# apps/rve_element_test/output/ctt/, where its .prm says).
"$build/apps/femxdem-rve" --output output/ctt apps/rve_element_test/triaxial_drained.prm
"$build/apps/femxdem-rve" apps/bvp/samples/sample_150.prm > apps/bvp/samples/sample_150.log
"$build/apps/femxdem-bvp" --output output/cube_ctt apps/bvp/cases/cube_element/ctt.prm
if /usr/bin/python3 -c "import matplotlib, h5py" 2>/dev/null; then
  /usr/bin/python3 scripts/plot_series.py output/ctt/series.tsv output/ctt/series.png
  /usr/bin/python3 scripts/plot_bvp.py output/cube_ctt
fi

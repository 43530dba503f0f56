#!/usr/bin/env bash
# Builds (Release) and runs the main job on a small default scene: the RVE
# mode on a 300-sphere bonded sample (generated, K0-preconsolidated at
# 12.5 kPa, bonded), a conventional triaxial test at sigma_3 = 50 kPa to 3 %
# axial strain (about 20 s on one core). Writes output/ctt/series.tsv and the
# prepared sample output/ctt/sample_I.h5; with Debian's matplotlib, also
# output/ctt/series.png.
# Usage: scripts/quickstart.sh [build dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target femxdem-rve
cd "$root"
"$build/apps/femxdem-rve" apps/rve_element_test/triaxial_drained.prm
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 scripts/plot_series.py output/ctt/series.tsv output/ctt/series.png
fi

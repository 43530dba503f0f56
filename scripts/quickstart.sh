#!/usr/bin/env bash
# Builds (Release) and runs the main job on a small default scene: a bonded
# periodic RVE of 400 spheres, compacted to 50 kPa, bonds installed, sheared to
# 2 % axial strain at constant lateral stress (about a minute on one core).
# Usage: scripts/quickstart.sh [build dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target femxdem-rve-demo
mkdir -p "$root/output"
"$build/apps/femxdem-rve-demo" --output "$root/output/rve_demo.tsv"

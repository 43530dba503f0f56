#!/usr/bin/env bash
# RVE-size study: scatter across seeds of the peak deviator stress and of the
# degradation variables at the end of a CTT (sigma_3 = 50 kPa, 3 % axial
# strain, sample I), for several particle counts, on both cores.
# Usage: scripts/rve_size_study.sh [build dir] [output dir]
# Environment: SIZES ("300 1000"), SEEDS ("1 2 3"), JOBS (2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
# Absolute: the .prm files written under $out/prm name paths in $out, and a
# .prm's relative paths start at its own folder.
out=$(realpath -m "${2:-$root/output/rve_size_study}")
sizes=${SIZES:-300 1000}
seeds=${SEEDS:-1 2 3}
mkdir -p "$out/prm"
start=$(date +%s)
runs=()
for n in $sizes; do
  for seed in $seeds; do
    name="n${n}_seed${seed}"
    cat > "$out/prm/$name.prm" <<PRM
subsection Sample
  set Number of particles  = $n
  set Seed                 = $seed
  set Preparation friction = 0.24
end
subsection Element test
  set Type               = ctt
  set Confining pressure = 50e3
  set Axial strain rate  = 50
  set Final axial strain = 0.03
end
subsection Output
  set Directory = $out/$name
  set Test mode = true
end
PRM
    runs+=("$name")
  done
done
printf '%s\n' "${runs[@]}" | xargs -P "${JOBS:-2}" -I{} sh -c "'$build/apps/femxdem-rve' '$out/prm/{}.prm' > '$out/{}.log' 2>&1 || { echo 'run {} failed'; exit 255; }"
PYTHONPATH="$root/scripts" /usr/bin/python3 - "$out" $sizes <<'PY'
import sys, os, glob
import numpy as np
from series_io import read_series as read
out, sizes = sys.argv[1], sys.argv[2:]
print(f"{'particles':>9} {'seeds':>5} {'e0 mean':>8} {'q_peak mean (kPa)':>18} {'q_peak std/mean':>15} {'B_N end':>14} {'B_0 end':>14}")
for n in sizes:
    rows = [read(p) for p in sorted(glob.glob(os.path.join(out, f"n{n}_seed*", "series.tsv")))]
    if not rows:
        continue
    q = np.array([r["q"].max() for r in rows]) / 1e3
    e0 = np.array([r["void_ratio"][0] for r in rows])
    bn = np.array([r["B_N"][-1] for r in rows])
    b0 = np.array([r["B_0"][-1] for r in rows])
    print(f"{n:>9} {len(rows):>5} {e0.mean():8.3f} {q.mean():18.1f} {q.std() / q.mean():15.3f} {bn.mean():7.3f}+-{bn.std():.3f} {b0.mean():7.3f}+-{b0.std():.3f}")
PY
echo "size study: ${#runs[@]} runs in $(( $(date +%s) - start )) s"

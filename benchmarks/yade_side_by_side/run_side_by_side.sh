#!/bin/bash
# YADE's FEM x DEM against femxdem on the same reduced rough-platen triaxial
# (issue 12), timed one after the other in one run of this script:
#   benchmarks/yade_side_by_side/run_side_by_side.sh [build dir] [work dir]
# Needs Debian's yade and python3-escript (scripts/install_dependencies.sh
# --with-references, then apt-get install python3-escript). Steps:
#  1. femxdem-rve prepares the RVE (sample_1000_unbonded.prm; cached);
#  2. yade_rve_from_sample.py builds YADE's RVE from the same packing
#     (cached);
#  3. repair_yade_femxdem.py copies Debian's msFEM3D.py / simDEM.py into
#     <work>/yade and repairs them for Python 3 (never into the repository);
#  4. yade_triaxial_reduced.py runs YADE's FEM x DEM (2 worker processes);
#  5. femxdem-bvp runs triaxial_reduced.prm (2 threads) in the variants below.
# Writes <work>/results.tsv and prints it. README.md has the numbers.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
WORK=${2:-$BUILD/yade_side_by_side}
PY=/usr/bin/python3
for f in "$BUILD/apps/femxdem-bvp" "$BUILD/apps/femxdem-rve"; do
  [ -x "$f" ] || { echo "run_side_by_side: $f missing: build first" >&2; exit 1; }
done
command -v yade >/dev/null || { echo "run_side_by_side: yade missing: apt-get install yade" >&2; exit 1; }
[ -d /usr/lib/python3-escript/esys ] || { echo "run_side_by_side: escript missing: apt-get install python3-escript" >&2; exit 1; }
mkdir -p "$WORK/yade"
cd "$WORK"
now() { date +%s.%N; }

if [ ! -f sample_1000_unbonded.h5 ]; then
  cp "$HERE/sample_1000_unbonded.prm" .
  "$BUILD/apps/femxdem-rve" sample_1000_unbonded.prm > sample.log 2>&1 ||
    { tail sample.log >&2; exit 1; }
fi
if [ ! -f yade/0.yade.gz ]; then
  (cd yade && yade -n -x "$HERE/yade_rve_from_sample.py" \
     "$WORK/sample_1000_unbonded.h5" 0.yade.gz > rve.log 2>&1) ||
    { tail yade/rve.log >&2; exit 1; }
fi
$PY "$HERE/repair_yade_femxdem.py" "$WORK/yade"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
printf 'code\tvariant\twall(s)\twall_steps(s)\tnewton\trve_evaluations\tdem_particle_steps\tparticle_steps_per_core_s\tF_z_step2(N)\n' > results.tsv

# YADE
(cd yade && rm -f newton.log dem_steps_*.log)
t0=$(now)
(cd yade && PYTHONPATH=/usr/lib/python3-escript:$WORK/yade \
   LD_LIBRARY_PATH=/usr/lib/python3-escript/lib \
   $PY "$HERE/yade_triaxial_reduced.py" > run.log 2>&1) ||
  { tail yade/run.log >&2; exit 1; }
t1=$(now)
line=$(grep '^yade_result' yade/run.log)
get() { echo "$line" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
yade_wall=$(echo "$t1 - $t0" | bc -l)
ps=$(get particle_steps)
printf 'yade\ttriaxialRough reduced (full Newton, K-R tangent, |du|/|u| <= 1e-2)\t%.2f\t%s\t%s\t%s\t%s\t%.4g\t%s\n' \
  "$yade_wall" "$(get wall_steps)" "$(get newton)" "$(get evaluations)" "$ps" \
  "$(echo "$ps / ($yade_wall * 2)" | bc -l)" "$(get force | cut -d, -f2)" >> results.tsv

# femxdem: the same algorithm first, then what the time-vs-error benchmark
# recommends.
run_femxdem() {
  local label=$1; shift
  local dir="femxdem_${label// /_}"
  rm -rf "$dir"; mkdir -p "$dir"
  $PY "$ROOT/scripts/prm_override.py" "$HERE/triaxial_reduced.prm" "$dir/case.prm" \
    "Material 0/dem rve/Sample files=$WORK/sample_1000_unbonded.h5" \
    "Output/Directory=$WORK/$dir" "$@"
  local s; s=$(now)
  "$BUILD/apps/femxdem-bvp" --threads 2 "$dir/case.prm" > "$dir/run.log" 2>&1 ||
    { tail "$dir/run.log" >&2; exit 1; }
  local e; e=$(now)
  SCRIPTS="$ROOT/scripts" $PY - "$dir" "$label" "$(echo "$e - $s" | bc -l)" >> results.tsv <<'PYEOF'
import os, sys
d, label, wall = sys.argv[1], sys.argv[2], float(sys.argv[3])
sys.path.insert(0, os.environ["SCRIPTS"])
from series_io import read_columns
st = {k: v[0] for k, v in read_columns(d + "/run_statistics.tsv").items()}
load = read_columns(d + "/load_displacement.tsv")
ev = st["rve_full"] + st["rve_continued"]
ps = st["dem_particle_steps"]
print(f"femxdem\t{label}\t{wall:.2f}\t{st['wall_time']:.2f}\t"
      f"{st['newton_iterations']:.0f}\t{ev:.0f}\t{ps:.0f}\t{ps / (wall * 2):.4g}\t"
      f"{load['F_z_5'][-1]:.6g}")
PYEOF
}
run_femxdem "same as YADE (full Newton, contact stiffness, displacement 1e-2)"
run_femxdem "BFGS, contact stiffness, displacement 1e-2" "Newton/Variant=BFGS"
run_femxdem "BFGS, sample moduli, residual 1e-2" "Newton/Variant=BFGS" \
  "Newton/Convergence criterion=residual" "Newton/Residual tolerance=1e-2" \
  "Material 0/dem rve/Tangent=sample moduli"
column -t -s $'\t' results.tsv

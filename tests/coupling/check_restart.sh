#!/usr/bin/env bash
# check_restart.sh <femxdem-bvp> <case.prm> <sample.h5>:
#  1. a run stopped after step 3 (--max-steps) and resumed from its last
#     checkpoint ends bit-identical to an uninterrupted run: load and
#     summary tables, steps.tsv (but its timings), every Gauss-point
#     dataset, every VTU array and the RVE history files of its history
#     points (no row lost or repeated);
#  2. the same after a kill -9 once the first checkpoint exists, the kill
#     seen to land mid-run (resumed from a step after 0, before the last);
#  3. a corrupted checkpoint and a checkpoint of another mesh are refused
#     (exit code 1, never a signal) with a message naming the file / the
#     mismatch; so are checkpoints of other parameters, of a finished run and
#     of an older femxdem, and a refused resume leaves parameters.prm alone;
#  4. a flipped byte in one RVE record, a NaN in a stored response and two
#     points' q swapped are refused (exit code 1; checksum, finiteness)
#     naming the file and the Gauss point, and no RVE history file is
#     changed; so are a flipped byte of the manifest (its checksum) and a
#     rank file of another checkpoint (the manifest's rank_checksums).
set -euo pipefail
bvp=$1 prm=$2 sample=$3
work=$(mktemp -d restart.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
# History points: the Gauss points of the upper cell write rve_history/*.tsv.
# Gauss-point files and a summary table as well, to compare every output.
make_prm() {
  sed -e "s|@DIR@|$1|" -e "s|@SAMPLE@|$sample|" \
      -e "s|^\( *\)set Tangent = \(.*\)$|\1set Tangent = \2\n\1set History points = 0.5, 0.5, 1.5\n\1set History radius = 0.6\n\1set Snapshot every = 0|" \
      -e 's|^\( *\)set Checkpoint every = 2$|\1set Checkpoint every = 2\n\1set Gauss point data = true\n\1set Summary variables = B_sigma_error, B_sigma, void_ratio|' \
      "$prm" > "$1.prm"
  grep -q "set Gauss point data = true" "$1.prm"
}
here=$(cd "$(dirname "$0")" && pwd)
# A refusal is exit code 1 (tests/apps/expect_failure.sh): success, a crash
# by a signal or any other code fails. refused <log> <args...> runs the app.
refused() {
  local log=$1; shift
  bash "$here/../apps/expect_failure.sh" "$bvp" "$@" > "$log" ||
    { cat "$log"; echo "$log: not refused with exit code 1"; exit 1; }
}
# steps.tsv without its timing columns (picked by name).
source "$here/../apps/steps_columns.sh"
physics() { steps_columns "$1" step time dt newton_iterations line_search_steps linear_iterations residual; } # steps.tsv
# Every output of a resumed run is bit-identical to the uninterrupted one:
# the load and summary tables, steps.tsv but its timings, every dataset of
# every Gauss-point file, every array of every VTU file and the RVE
# history files.
same_outputs() { # ref dir, other dir
  for t in load_displacement.tsv summary.tsv; do cmp "$1/$t" "$2/$t"; done
  physics "$1/steps.tsv" > "$1.steps"; physics "$2/steps.tsv" > "$2.steps"
  [ "$(wc -l < "$1.steps")" -gt 1 ] || { echo "$1/steps.tsv has no steps"; exit 1; }
  cmp "$1.steps" "$2.steps"
  /usr/bin/python3 "$here/../apps/compare_gauss_points.py" "$1" "$2" --rtol 0
  /usr/bin/python3 "$here/../apps/compare_vtu.py" "$1" "$2" --rtol 0
  same_histories "$1" "$2"
}
same_histories() { # ref dir, other dir
  local n=0
  for f in "$1"/rve_history/*.tsv; do
    cmp "$f" "$2/rve_history/$(basename "$f")"
    n=$((n + 1))
  done
  [ "$n" -gt 0 ] || { echo "no RVE history files in $1"; exit 1; }
}
for d in ref stopped killed corrupt other; do make_prm $d; done
"$bvp" --threads 1 ref.prm > ref.log
"$bvp" --threads 1 --max-steps 3 stopped.prm > stopped1.log
grep -q "stopped after step 3" stopped1.log
mkdir stopped_step3 && cp stopped/checkpoint/rank_0.h5 stopped_step3/ # for part 4
"$bvp" --threads 1 --resume stopped.prm > stopped2.log
# A --max-steps stop checkpoints at its own step (Checkpoint every = 2).
grep -q "resumed from .* at step 3" stopped2.log
same_outputs ref stopped
echo "stop/resume: identical"

"$bvp" --threads 1 killed.prm > killed1.log &
pid=$!
for i in $(seq 1 600); do [[ -f killed/checkpoint/manifest.h5 ]] && break; sleep 0.05; done
kill -9 $pid 2>/dev/null || true
wait $pid 2>/dev/null || true
# The kill landed mid-run: the first run did not finish, and the resume
# started from a checkpoint after step 0 and before the last step.
! grep -q "^done:" killed1.log || { echo "the run to kill finished first"; exit 1; }
"$bvp" --threads 1 --resume killed.prm > killed2.log
last=$(tail -n 1 ref/steps.tsv | cut -f1)
from=$(sed -n "s/^resumed from .* at step \([0-9]*\).*/\1/p" killed2.log)
echo "killed run resumed from step ${from:-?} of $last"
[[ -n $from && $from -gt 0 && $from -lt $last ]] || { cat killed2.log; exit 1; }
same_outputs ref killed
echo "kill -9/resume: identical"

cp -r ref corrupt
head -c 300 ref/checkpoint/rank_0.h5 > corrupt/checkpoint/rank_0.h5
# (End time extended, an allowed change: ref's checkpoint is at its end.)
sed -i 's/set End time = 0.1/set End time = 0.2/' corrupt.prm
refused corrupt.log --threads 1 --resume corrupt.prm
grep -q "rank_0.h5" corrupt.log || { cat corrupt.log; exit 1; }
echo "corrupt checkpoint refused"

cp -r ref other
sed -i 's/set Subdivisions = 1, 1, 2/set Subdivisions = 1, 1, 3/' other.prm
refused other.log --threads 1 --resume other.prm
grep -q "does not match this problem" other.log || { cat other.log; exit 1; }
echo "mismatched checkpoint refused"

# Other parameters (not the mesh): refused with the entries that differ.
cp -r ref material
make_prm material
sed -i -e 's/set End time = 0.1/set End time = 0.2/' \
       -e 's/^\( *\)set Tangent = \(.*\)$/\1set Tangent = contact stiffness/' material.prm
refused material.log --threads 1 --resume material.prm
grep -q "was written with other parameters" material.log &&
  grep -q "Material 0/dem rve/Tangent: 'sample moduli' there, 'contact stiffness' here" material.log ||
  { cat material.log; exit 1; }
# A refused resume leaves the run's parameters.prm as it was.
cmp -s ref/parameters.prm material/parameters.prm ||
  { echo "a refused resume rewrote parameters.prm"; exit 1; }
echo "checkpoint of other parameters refused"
# End time not beyond the checkpoint: nothing to run, refused.
cp -r ref ended
make_prm ended
refused ended.log --threads 1 --resume ended.prm
grep -q "leaves nothing to run" ended.log || { cat ended.log; exit 1; }
echo "resume of a finished run refused"

# Damage inside a valid HDF5 file (one byte of one RVE record; a NaN in a
# stored response): refused by the record's checksum / the finiteness check,
# naming the file and the Gauss point, before any RVE history file changes.
damage() { # name, python statement on the open rank file f
  cp -r ref "$1"
  make_prm "$1"
  sed -i 's/set End time = 0.1/set End time = 0.2/' "$1.prm"
  /usr/bin/python3 - "$1/checkpoint/rank_0.h5" "$2" <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    exec(sys.argv[2])
PY
  cp -r "$1/rve_history" "$1.histories"
  refused "$1.log" --threads 1 --resume "$1.prm"
  for f in "$1.histories"/*.tsv; do cmp "$f" "$1/rve_history/$(basename "$f")"; done
}
damage flipped 'd = f["point_bytes"]; i = len(d) // 2; d[i] = np.int8(d[i] ^ 1)'
grep -q "rank_0.h5': the record of Gauss point [0-9]* of cell key [0-9]* fails its checksum" flipped.log || { cat flipped.log; exit 1; }
damage nan_response 'd = f["point_response"]; d[60] = np.nan'
grep -q "rank_0.h5': point_response of Gauss point [0-9]* of cell key [0-9]* holds a non-finite value" nan_response.log || { cat nan_response.log; exit 1; }
# Two points' q swapped: each record would go to the other's Gauss point.
damage swapped_q 'd = f["point_q"]; a, b = int(d[0]), int(d[1]); assert a != b; d[0], d[1] = b, a'
grep -q "rank_0.h5': the record of Gauss point [0-9]* of cell key [0-9]* fails its checksum" swapped_q.log || { cat swapped_q.log; exit 1; }
echo "damaged records refused, RVE histories untouched"

# A rank file of another checkpoint (an earlier step's, each file valid in
# itself): refused, as it does not belong to the manifest.
cp -r ref foreign_rank
make_prm foreign_rank
sed -i 's/set End time = 0.1/set End time = 0.2/' foreign_rank.prm
cp stopped_step3/rank_0.h5 foreign_rank/checkpoint/rank_0.h5
refused foreign_rank.log --threads 1 --resume foreign_rank.prm
grep -q "rank_0.h5' does not belong to its manifest" foreign_rank.log || { cat foreign_rank.log; exit 1; }
echo "foreign rank file refused"

# One byte of the manifest's time series: refused by its checksum.
cp -r ref damaged_manifest
make_prm damaged_manifest
sed -i 's/set End time = 0.1/set End time = 0.2/' damaged_manifest.prm
/usr/bin/python3 - damaged_manifest/checkpoint/manifest.h5 <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    d = f["series_rows"]; i = len(d) // 2; d[i] = np.int8(d[i] ^ 1)
PY
refused damaged_manifest.log --threads 1 --resume damaged_manifest.prm
grep -q "manifest.h5' fails its checksum (damaged file)" damaged_manifest.log || { cat damaged_manifest.log; exit 1; }
echo "damaged manifest refused"

# A checkpoint of an older femxdem (an entry of today's parameters missing
# from its problem definition): refused, naming the entry and saying why.
cp -r ref older
make_prm older
sed -i 's/set End time = 0.1/set End time = 0.2/' older.prm
/usr/bin/python3 - older/checkpoint/manifest.h5 <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    text = bytes(f["problem_definition"][:]).decode()
    kept = "\n".join(l for l in text.split("\n") if "Relaxation method" not in l)
    assert kept != text, "no 'Relaxation method' entry to remove"
    del f["problem_definition"]
    f["problem_definition"] = np.frombuffer(kept.encode(), dtype=np.int8)
    # An older femxdem would have written a consistent manifest: its
    # checksum (FNV-1a of the datasets' bytes in this order) is renewed.
    # (each dataset's length, a uint64, before its bytes)
    h = 0xcbf29ce484222325
    def add(data):
        global h
        for b in data:
            h = ((h ^ b) * 0x100000001b3) & 0xffffffffffffffff
    for name in ["scalars", "problem_definition", "series_rows", "step_rows",
                 "summary_rows", "pvd_times", "pvd_names", "rank_checksums"]:
        d = f[name][:]
        add(np.uint64(len(d)).tobytes())
        add(d.tobytes())
    f["manifest_checksum"][0] = np.uint64(h)
PY
refused older.log --threads 1 --resume older.prm
grep -q "Relaxation method: '(not set)' there, 'damped' here" older.log &&
  grep -q "written by an older femxdem" older.log || { cat older.log; exit 1; }
echo "checkpoint of an older version refused"
echo RESTART_OK

#!/usr/bin/env bash
# A fresh run replaces an earlier run's outputs in its directory: after a
# 4-step run with fields and checkpoints, a 2-step fresh run into the same
# directory leaves none of the earlier numbered files (solution_0003/0004,
# gauss_points_0003/0004), the earlier checkpoint moved to
# checkpoint.previous, a load table of its own steps only, and other files
# (also solution_2024.csv) alone, and the half-written files a killed run
# left of files it writes through a temporary name and this run does not
# write (summary.tsv.part, gauss_points_0004.h5.part) gone, while
# solution.xdmf.part and notes.txt.part stay; an input refused
# before the run leaves
# the earlier outputs untouched; a --resume keeps them.
#   check_fresh_run_outputs.sh <femxdem-bvp> <valid.prm>
set -u
bvp=$1 base=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e "s|set Directory = hostile_output|set Directory = $work/out|" \
    -e "s|set Initial step = 1|set Initial step = 0.25\n  set Maximum step = 0.25\n  set Growth factor = 1|" \
    -e "s|set VTU       = false|set VTU       = true\n  set Gauss point data = true\n  set Checkpoint every = 1|" \
    "$base" > "$work/long.prm"
sed -e "s|set End time     = 1|set End time     = 0.5|" \
    -e "s|set Checkpoint every = 1|set Checkpoint every = 0|" "$work/long.prm" > "$work/short.prm"
sed -e "s|set Model = linear elastic|set Model = no such model|" "$work/short.prm" > "$work/bad.prm"
fail() { echo "FAIL: $*"; ls "$work/out"; exit 1; }
"$bvp" "$work/long.prm" > "$work/long.log" 2>&1 || { cat "$work/long.log"; fail "long run"; }
[ -f "$work/out/solution_0004.pvtu" ] && [ -f "$work/out/gauss_points_0004.h5" ] &&
  [ -f "$work/out/checkpoint/manifest.h5" ] || fail "the long run wrote no step-4 outputs"
echo "notes" > "$work/out/notes.txt"
echo "data" > "$work/out/solution_2024.csv"
echo "half" > "$work/out/summary.tsv.part"
echo "half" > "$work/out/gauss_points_0004.h5.part"
echo "mine" > "$work/out/notes.txt.part"
echo "mine" > "$work/out/solution.xdmf.part"
# A refused input changes nothing: neither the file names nor any file's
# contents (parameters.prm of the earlier run included).
snapshot() { (cd "$work/out" && find . -type f -print0 | sort -z | xargs -0 md5sum); }
before=$(snapshot)
if "$bvp" "$work/bad.prm" > "$work/bad.log" 2>&1; then fail "bad input accepted"; fi
[ "$(snapshot)" = "$before" ] || fail "a refused input changed the directory: $(diff <(echo "$before") <(snapshot) | head -3)"
"$bvp" "$work/short.prm" > "$work/short.log" 2>&1 || { cat "$work/short.log"; fail "short run"; }
grep -q "removed [0-9]* outputs of an earlier run" "$work/short.log" || fail "no removal message"
for f in solution_0003.pvtu solution_0003.0.vtu solution_0004.pvtu gauss_points_0003.h5 gauss_points_0004.h5 checkpoint \
         summary.tsv.part gauss_points_0004.h5.part; do
  [ ! -e "$work/out/$f" ] || fail "$f of the earlier run is still there"
done
[ -f "$work/out/solution_0002.pvtu" ] && [ -f "$work/out/gauss_points_0002.h5" ] || fail "the short run's own files are missing"
[ -f "$work/out/notes.txt" ] && [ -f "$work/out/solution_2024.csv" ] && [ -f "$work/out/notes.txt.part" ] &&
  [ -f "$work/out/solution.xdmf.part" ] ||
  fail "a file of the user's was removed"
[ -f "$work/out/checkpoint.previous/manifest.h5" ] || fail "the earlier checkpoint was not kept aside"
rows=$(grep -v '^#' "$work/out/load_displacement.tsv" | tail -n +2 | wc -l)
[ "$rows" = 3 ] || fail "load table has $rows rows, expected 3 (steps 0-2)"
grep -c "solution_" "$work/out/solution.pvd" | grep -qx 3 || fail "solution.pvd lists other than 3 steps"
# --resume keeps the outputs it continues (a long run stopped after step 2).
rm -rf "$work/out"
"$bvp" --max-steps 2 "$work/long.prm" > "$work/stop.log" 2>&1 || fail "stop"
"$bvp" --resume "$work/long.prm" > "$work/resume.log" 2>&1 || { cat "$work/resume.log"; fail "resume"; }
! grep -q "outputs of an earlier run" "$work/resume.log" || fail "a resume removed outputs"
[ -f "$work/out/solution_0001.pvtu" ] && [ -f "$work/out/solution_0004.pvtu" ] || fail "resume lost outputs"
echo FRESH_RUN_OUTPUTS_OK

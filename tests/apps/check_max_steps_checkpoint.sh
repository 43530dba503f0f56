#!/usr/bin/env bash
# --max-steps N stops with a checkpoint even when N is not a multiple of
# 'Checkpoint every' (here 3), so that an older checkpoint in the directory
# (of an earlier stop at step 3) is never what --resume continues from: a
# 4-step linear case stopped after step 1, then resumed, must give the table
# of an uninterrupted run (steps 0..4, each once, the same values).
#   check_max_steps_checkpoint.sh <femxdem-bvp> <valid.prm>
set -u
bvp=$1 base=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e "s|set Directory = hostile_output|set Directory = $work/out|" \
    -e "s|set Initial step = 1|set Initial step = 0.25\n  set Maximum step = 0.25\n  set Growth factor = 1|" \
    -e "s|set VTU       = false|set VTU       = false\n  set Checkpoint every = 3|" \
    "$base" > "$work/case.prm"
sed -e "s|$work/out|$work/full|" "$work/case.prm" > "$work/full.prm"
"$bvp" "$work/full.prm" > "$work/full.log" 2>&1 || { cat "$work/full.log"; exit 1; }
# An older checkpoint of the same case (after step 3) sits in the directory:
"$bvp" --max-steps 3 "$work/case.prm" > "$work/old.log" 2>&1 || { cat "$work/old.log"; exit 1; }
"$bvp" --max-steps 1 "$work/case.prm" > "$work/stop.log" 2>&1 || { cat "$work/stop.log"; exit 1; }
grep -q "checkpoint written to" "$work/stop.log" || echo "NO_CHECKPOINT_MESSAGE"
"$bvp" --resume "$work/case.prm" > "$work/resume.log" 2>&1 || { cat "$work/resume.log"; exit 1; }
grep "resumed" "$work/resume.log"
grep -q "resumed from .* at step 1," "$work/resume.log" ||
  { echo "STALE_CHECKPOINT: not resumed from the stop at step 1"; exit 1; }
steps=$(grep -v '^#' "$work/out/load_displacement.tsv" | tail -n +2 | cut -f1 | tr '\n' ' ')
full=$(grep -v '^#' "$work/full/load_displacement.tsv" | tail -n +2 | cut -f1 | tr '\n' ' ')
echo "resumed steps: $steps; uninterrupted: $full"
[ "$steps" = "$full" ] || { echo "STEPS_DIFFER"; exit 1; }
cmp <(grep -v '^#' "$work/out/load_displacement.tsv") <(grep -v '^#' "$work/full/load_displacement.tsv") ||
  { echo "TABLES_DIFFER"; exit 1; }
echo MAX_STEPS_CHECKPOINT_OK

#!/usr/bin/env bash
# femxdem-rve --resume continues an element test exactly (issue 15): for a
# CTT with unload-reload cycles (a strain origin and a q-fraction stop) and
# a TTT (its lateral control set from the measurements), on a small bonded
# sample, the run stopped after a checkpoint (--stop-after-checkpoint, exit
# 75) and resumed - twice, the second time from the resumed run's own
# checkpoint; for the CTT in its unload and in its reload stage - writes a
# series byte-identical to the uninterrupted run's,
# and removes its checkpoints at the end. Refused: --resume without a
# checkpoint, and with other parameters. A fresh run removes an earlier
# run's checkpoints.
set -euo pipefail
app=$(realpath "$1")
prm=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
over=$here/../../scripts/prm_override.py
fail() { echo "FAIL: $*"; exit 1; }
for test in ctt ttt; do
  # Where the two stops fall (checkpoints every 2,500 steps): the CTT's
  # 5th is in stage 3 (the first unload: a q-fraction stop, q0 restored),
  # its 7th in stage 4 (the reload: a strain stop from the strain origin);
  # the TTT's 2nd and 4th in its shearing (stage 2).
  if [[ $test == ctt ]]; then
    extra=("Element test/Final axial strain=0.006" "Element test/Unload-reload strains=0.002, 0.004")
    first=5 second=7 stage_first=3 stage_second=4
  else
    extra=("Element test/Type=ttt" "Element test/Mean stress=60000" "Element test/Intermediate coefficient=0.5")
    first=2 second=4 stage_first=2 stage_second=2
  fi
  /usr/bin/python3 "$over" "$prm" $test.prm "Output/Checkpoint every=2500" "Sample/Save sample=" "${extra[@]}"
  "$app" --output full_$test $test.prm > full_$test.log
  [[ ! -e full_$test/checkpoint ]] || fail "$test: checkpoints left after the run"
  set +e
  "$app" --output part_$test $test.prm --stop-after-checkpoint $first > part1_$test.log; rc1=$?
  "$app" --output part_$test $test.prm --resume --stop-after-checkpoint $second > part2_$test.log; rc2=$?
  set -e
  [[ $rc1 == 75 && $rc2 == 75 ]] || fail "$test: stops exited $rc1, $rc2 (75 expected)"
  [[ ! -e part_$test/series.tsv ]] || fail "$test: a stopped run left a series.tsv"
  grep -q "resumed from checkpoint $first in stage $stage_first " part2_$test.log \
    || fail "$test: not resumed from checkpoint $first in stage $stage_first: $(head -1 part2_$test.log)"
  "$app" --output part_$test $test.prm --resume > part3_$test.log
  grep -q "resumed from checkpoint $second in stage $stage_second " part3_$test.log \
    || fail "$test: not resumed from checkpoint $second in stage $stage_second: $(head -1 part3_$test.log)"
  cmp full_$test/series.tsv part_$test/series.tsv || fail "$test: resumed series differs"
  [[ ! -e part_$test/checkpoint ]] || fail "$test: checkpoints left after the resumed run"
  echo "$test: resumed twice, series identical ($(( $(grep -vc '^#' full_$test/series.tsv) - 1 )) rows after the header row)"
done
# Refusals.
set +e
out=$("$app" --output none ctt.prm --resume 2>&1); rc=$?
set -e
[[ $rc == 1 && $out == *"no checkpoint folder"* ]] || fail "resume without a checkpoint: rc $rc: $out"
set +e
"$app" --output other ctt.prm --stop-after-checkpoint 1 > /dev/null
/usr/bin/python3 "$over" ctt.prm changed.prm "Element test/Confining pressure=51000"
out=$("$app" --output other changed.prm --resume 2>&1); rc=$?
set -e
[[ $rc == 1 && $out == *"differ from those of the run that wrote the checkpoint"* ]] \
  || fail "resume with other parameters: rc $rc: $out"
# A bad stop count is refused, naming the option, before any run.
for bad in 0 abc; do
  set +e
  out=$("$app" --output badstop ctt.prm --stop-after-checkpoint $bad 2>&1); rc=$?
  set -e
  [[ $rc == 1 && $out == *"--stop-after-checkpoint needs a positive whole number"* && ! -e badstop ]] \
    || fail "--stop-after-checkpoint $bad: rc $rc: $out"
done
# A fresh run in that folder removes the earlier run's checkpoint.
"$app" --output other changed.prm > /dev/null
[[ ! -e other/checkpoint ]] || fail "a fresh run kept an earlier run's checkpoint"
echo RVE_RESUME_OK

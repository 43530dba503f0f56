#!/usr/bin/env bash
# check_minimum_step_checkpoint.sh <femxdem-bvp> <python> <case.prm>: a run
# that stops at the Minimum step (the softening von Mises problem of the
# rank tests with Newton capped at 2 iterations: the elastic steps
# converge, the first plastic one cannot) exits non-zero with a message
# that says a checkpoint of the last converged state was written, even with
# Checkpoint every = 0; --resume with Newton's cap raised (the step control
# and the cap may change on resume) continues from that step to the end.
set -euo pipefail
bvp=$1 python=$2 prm=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(cd "$(mktemp -d minstep.XXXX)" && pwd)
trap 'rm -rf "$work"' EXIT
cd "$work"
sed "s|@DIR@|$work/out|" "$prm" > case.prm
set_prm() { # out.prm extra entries...
  local out=$1; shift
  "$python" "$root/scripts/prm_override.py" case.prm "$out" \
    "Output/VTU=false" "Output/Checkpoint every=0" "Time stepping/Minimum step=0.01" "$@"
}
set_prm first.prm "Newton/Maximum iterations=2"
if "$bvp" --threads 1 first.prm > first.log 2>&1; then cat first.log; echo "MINSTEP_RUN_EXIT_0"; exit 1; fi
grep -q "load step cut below Minimum step" first.log || { cat first.log; exit 1; }
# The message names the applied conditions (a later step than the first).
grep -q "load step cut below Minimum step.*applied: Dirichlet boundaries '[^']*'.*Pressures '[^']*'" first.log ||
  { cat first.log; echo "the applied loads are not named"; exit 1; }
grep -q "and a checkpoint of that state" first.log || { cat first.log; exit 1; }
[[ -f out/checkpoint/manifest.h5 ]] || { echo "no checkpoint written"; exit 1; }
step=$(tail -n 1 out/load_displacement.tsv | cut -f1)
[[ $step -gt 0 ]] || { echo "no converged step before the stop"; exit 1; }
set_prm resume.prm "Newton/Maximum iterations=15"
"$bvp" --threads 1 --resume resume.prm > resume.log 2>&1 || { cat resume.log; exit 1; }
grep -q "resumed from .* at step $step" resume.log || { cat resume.log; exit 1; }
grep -q "^done:" resume.log || { cat resume.log; exit 1; }
echo "MINIMUM_STEP_CHECKPOINT_OK (stopped after step $step, resumed there, ran to the end)"

#!/bin/bash
# The 42,180-sphere CTT of issue 15, resumable: prepares the unbonded packing
# if it is missing (not resumable, ~32 min CPU), then runs
# ctt_100kPa_<S>.prm, or resumes it from its newest checkpoint; a finished
# run (its series.tsv there, no checkpoint) is not repeated.
# Usage: run_ctt.sh [I|II] [femxdem-rve]
# The binary is copied once (femxdem-rve-<commit>) and that copy is used in
# every later session: a checkpoint is resumed only by the build that wrote
# it (femxdem-rve refuses another).
set -uo pipefail
cd "$(dirname "$0")"
sample=${1:-I}
bin=${2:-../../build/apps/femxdem-rve}
prm=ctt_100kPa_$sample.prm
out=output_ctt_100kPa_$sample
[[ -f $prm ]] || { echo "run_ctt.sh: no $prm (sample I or II)"; exit 1; }
if [[ -f $out/series.tsv && ! -d $out/checkpoint ]]; then
  echo "run_ctt.sh: $out/series.tsv is there: the run has finished"; exit 0
fi
copy=$(ls -t femxdem-rve-* 2>/dev/null | head -1)
if [[ -z $copy ]]; then
  copy=femxdem-rve-$(git rev-parse --short HEAD)
  cp "$bin" "$copy" || exit 1
fi
echo "start $(date -u +%FT%TZ) $copy $sample" >> sessions.log
if [[ ! -f paper_packing.h5 ]]; then
  nice -n 5 ./$copy packing_paper.prm > packing.log 2>&1
  rc=$?
  echo "packing $(date -u +%FT%TZ) rc=$rc" >> sessions.log
  [[ $rc == 0 ]] || exit $rc
fi
resume=""
[[ -d $out/checkpoint ]] && resume="--resume"
nice -n 5 ./$copy $resume $prm >> ctt_100kPa_$sample.log 2>&1
rc=$?
echo "end $(date -u +%FT%TZ) rc=$rc" >> sessions.log
exit $rc

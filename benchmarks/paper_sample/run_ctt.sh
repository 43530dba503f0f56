#!/bin/bash
# The 42,180-sphere CTT of issue 15, resumable: prepares the packing if it is
# missing (not resumable, ~32 min CPU), then runs ctt_100kPa_<S>.prm, or
# resumes it from its newest checkpoint. Usage: run_ctt.sh [I|II] [femxdem-rve]
# The binary is copied first (femxdem-rve-<commit>), so that later builds do
# not change it between sessions.
set -euo pipefail
cd "$(dirname "$0")"
sample=${1:-I}
bin=${2:-../../build/apps/femxdem-rve}
copy=$(ls femxdem-rve-* 2>/dev/null | head -1 || true)
if [[ -z $copy ]]; then
  copy=femxdem-rve-$(git rev-parse --short HEAD)
  cp "$bin" "$copy"
fi
echo "start $(date -u +%FT%TZ) $copy $sample" >> sessions.log
if [[ ! -f paper_packing.h5 ]]; then
  nice -n 5 ./$copy packing_paper.prm > packing.log 2>&1
fi
resume=""
[[ -d output_ctt_100kPa_$sample/checkpoint ]] && resume="--resume"
nice -n 5 ./$copy $resume ctt_100kPa_$sample.prm >> ctt_100kPa_$sample.log 2>&1
echo "end $(date -u +%FT%TZ) rc=$?" >> sessions.log

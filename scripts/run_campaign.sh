#!/usr/bin/env bash
# The paper's element-test campaign: scripts/paper_campaign.py (see its
# --help and docs/paper_reproduction.md) with the build and output folders
# as arguments and its sizes from the environment.
# Usage: scripts/run_campaign.sh [build dir] [output dir]
# Environment: PARTICLES (1000), SEEDS (1,2,3), FINAL_STRAIN (0.2),
#   RATE (50), JOBS (2), LARGE (0: no larger RVEs), VOID_RATIO (0.945)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exec /usr/bin/python3 "$root/scripts/paper_campaign.py" \
  --build "${1:-$root/build}" --out "${2:-$root/output/paper_campaign}" \
  --particles "${PARTICLES:-1000}" --seeds "${SEEDS:-1,2,3}" \
  --final-strain "${FINAL_STRAIN:-0.2}" --rate "${RATE:-50}" --jobs "${JOBS:-2}" \
  --large "${LARGE:-0}" --void-ratio "${VOID_RATIO:-0.945}"

#!/usr/bin/env bash
# ctest fixture: prepares apps/bvp/samples/sample_150.prm's bonded sample
# (sample_150.h5) in the current directory with femxdem-rve.
set -euo pipefail
cp "$2" sample.prm
"$1" sample.prm > make_sample.log
test -f sample_150.h5
echo SAMPLE_READY

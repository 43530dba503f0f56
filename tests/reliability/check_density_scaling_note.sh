#!/usr/bin/env bash
# check_density_scaling_note.sh <femxdem-bvp> <two_cells.prm> <sample.h5>:
# a sample file records the Density scaling it was prepared with
# (femxdem-rve); a FEM x DEM run with another value says so in its log (its
# masses follow the run's value), and one with the same value says nothing.
set -euo pipefail
bvp=$1 prm=$2 sample=$3
work=$(mktemp -d density_scaling.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
for s in 1 4; do
  sed -e "s|@DIR@|out_$s|" -e "s|@SAMPLE@|$sample|" -e "s|End time = 0.1|End time = 0.02|" \
      -e "s|    set Tangent = sample moduli|    set Tangent = sample moduli\n    subsection Numerics\n      set Density scaling = $s\n    end|" \
      "$prm" > scaling_$s.prm
  grep -q "Density scaling = $s" scaling_$s.prm
  "$bvp" --threads 1 scaling_$s.prm > scaling_$s.log
done
grep -q "^note: sample '.*' was prepared with Density scaling = 1; this run uses 4" scaling_4.log ||
  { echo "no note for a run at Density scaling 4"; cat scaling_4.log; exit 1; }
if grep -q "Density scaling" scaling_1.log; then echo "a note at the sample's own scaling"; cat scaling_1.log; exit 1; fi
echo DENSITY_SCALING_NOTE_OK

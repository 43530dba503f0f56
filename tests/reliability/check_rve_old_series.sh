#!/usr/bin/env bash
# check_rve_old_series.sh <femxdem-rve> <rve_too_few_particles.prm>: an
# earlier run's series.tsv in the output folder is moved aside
# (series.previous.tsv) once femxdem-rve accepts its input, so that a run
# that then fails leaves no older series that passes for its result.
set -uo pipefail
rve=$1 prm=$2
work=$(mktemp -d old_series.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
mkdir too_few_particles
echo "an earlier run's series" > too_few_particles/series.tsv
"$rve" --output too_few_particles "$prm" > log.txt 2>&1
rc=$?
cat log.txt
[ $rc -eq 1 ] || { echo "exit code $rc, expected the refusal (1)"; exit 1; }
[ ! -e too_few_particles/series.tsv ] || { echo "the earlier series.tsv is still there"; exit 1; }
grep -q "an earlier run's series" too_few_particles/series.previous.tsv || exit 1
echo OLD_SERIES_MOVED_ASIDE

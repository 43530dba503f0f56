#!/usr/bin/env bash
# bvp_dem_refusal.sh <femxdem-bvp> <two_cells.prm> <sample.h5> <sed expression> [debug]:
# the two-cell FEM x DEM case with one change (the sed expression) must be
# refused with exit code 1 and a one-line message (printed for the test's
# regular expression), without a developer location ("[file.cc:123]");
# with "debug", run with FEMXDEM_DEBUG=1, the location must be there.
set -uo pipefail
bvp=$1 prm=$2 sample=$3 change=$4 mode=${5:-}
work=$(mktemp -d dem_refusal.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
sed -e "s|@DIR@|out|" -e "s|@SAMPLE@|$sample|" -e "$change" "$prm" > case.prm
cmp -s case.prm <(sed -e "s|@DIR@|out|" -e "s|@SAMPLE@|$sample|" "$prm") &&
  { echo "the change '$change' changed nothing"; exit 1; }
if [ "$mode" = debug ]; then
  FEMXDEM_DEBUG=1 "$bvp" --threads 1 case.prm > log.txt 2>&1
else
  FEMXDEM_DEBUG= "$bvp" --threads 1 case.prm > log.txt 2>&1
fi
rc=$?
cat log.txt
[ $rc -eq 1 ] || { echo "NOT_A_REFUSAL: exit code $rc"; exit 1; }
located=0
grep -qE '\[[^]]*\.(cc|h):[0-9]+\]' log.txt && located=1
if [ "$mode" = debug ]; then
  [ $located = 1 ] || { echo "NO_DEVELOPER_LOCATION with FEMXDEM_DEBUG=1"; exit 1; }
elif [ $located = 1 ]; then
  echo "DEVELOPER_LOCATION in the message"; exit 1
fi
echo "REFUSED_CLEANLY"

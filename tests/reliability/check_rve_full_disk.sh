#!/usr/bin/env bash
# check_rve_full_disk.sh <femxdem-rve> <expect_failure.sh>: femxdem-rve on a
# disk that takes no more (a file-size limit, SIGXFSZ ignored, so writes fail
# with EFBIG as on a full disk) is refused with exit code 1 naming the file
# and the reason, and leaves no partial file (issue 13):
#  1. Save sample (40 KiB limit): it crashed with exit 139 in HDF5 and left
#     sample.h5.part;
#  2. the series (100 KiB limit; the whole series is 200 KiB): it was
#     reported only after the whole test, without a reason, and left
#     series.tsv.part.
set -uo pipefail
rve=$1 expect=$2
work=$(mktemp -d full_disk.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
run() { # name, file-size limit [KiB], Save sample line
  printf 'subsection Sample\n  set Number of particles = 60\n%s\nend\nsubsection Output\n  set Directory = %s\n  set Test mode = true\nend\n' \
    "$3" "$1" > "$1.prm"
  (trap '' XFSZ; ulimit -f "$2"; bash "$expect" "$rve" "$1.prm") > "$1.log"
  local rc=$?
  cat "$1.log"
  [ $rc -eq 0 ] || { echo "NOT_REFUSED_CLEANLY: $1"; exit 1; }
}
run save 40 '  set Save sample = sample.h5'
grep -q "cannot write '[^']*/sample.h5.part' (File too large); the partial file was removed" save.log ||
  { echo "NO_MESSAGE: save"; exit 1; }
run series 100 ''
grep -q "error while writing '[^']*/series/series.tsv.part' (File too large); the partial file was removed" series.log ||
  { echo "NO_MESSAGE: series"; exit 1; }
grep -q "stage 2" series.log && { echo "NOT_STOPPED_EARLY: series"; exit 1; }
left=$(ls sample.h5* series/*.part 2>/dev/null)
[ -z "$left" ] || { echo "LEFT_BEHIND: $left"; exit 1; }
echo FULL_DISK_REFUSED_CLEANLY

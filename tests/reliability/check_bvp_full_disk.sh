#!/usr/bin/env bash
# check_bvp_full_disk.sh <femxdem-bvp> <valid.prm> <expect_failure.sh>:
# femxdem-bvp writing onto a full disk (a small tmpfs) is refused with exit
# code 1 and a one-line message naming the file and the reason, and leaves
# no partial output (issue 13):
#  1. the VTU output (16 KiB): deal.II's bare "An input/output error has
#     occurred", no file named, and a 0-byte .pvtu left;
#  2. a checkpoint (24 KiB, VTU off): the message carried deal.II's banner
#     and stack trace.
# Needs mount (root): exits 77 (skipped) where tmpfs cannot be mounted.
set -uo pipefail
bvp=$1 valid=$2 expect=$3
work=$(mktemp -d "$PWD/full_disk.XXXX")
mkdir "$work/disk"
trap 'umount "$work/disk" 2>/dev/null; rm -rf "$work"' EXIT
cd "$work"
run() { # name, tmpfs size, VTU, Checkpoint every
  umount disk 2>/dev/null
  mount -t tmpfs -o size="$2" tmpfs disk 2>/dev/null || { echo "SKIPPED: cannot mount a tmpfs"; exit 77; }
  sed -e "s/set VTU       = false/set VTU = $3\n  set Checkpoint every = $4/" "$valid" > "$1.prm"
  bash "$expect" "$bvp" --threads 1 --output disk/out "$1.prm" > "$1.log"
  local rc=$?
  cat "$1.log"
  [ $rc -eq 0 ] || { echo "NOT_REFUSED_CLEANLY: $1"; exit 1; }
  if grep -q -e "Stacktrace" -e "^----" -e "An error occurred in line" "$1.log"; then
    echo "BANNER: $1"; exit 1
  fi
  ls -la disk/out
}
run vtu 16k true 0
grep -q "error: cannot write the VTU output of step 0: '[^']*/solution_0000.0.vtu' (this rank's piece) or '[^']*/solution_0000.pvtu' (No space left on device): .*; this rank's files of this step were removed" vtu.log ||
  { echo "NO_MESSAGE: vtu"; exit 1; }
left=$(ls disk/out/*vtu 2>/dev/null)
[ -z "$left" ] || { echo "LEFT_BEHIND: $left"; exit 1; }
run checkpoint 24k false 1
grep -q "error: checkpoint '[^']*/checkpoint' could not be written: cannot write '[^']*/checkpoint.tmp/rank_0.h5' (system: No space left on device)" checkpoint.log ||
  { echo "NO_MESSAGE: checkpoint"; exit 1; }
[ ! -e disk/out/checkpoint.tmp ] || { echo "LEFT_BEHIND: checkpoint.tmp"; exit 1; }
echo BVP_FULL_DISK_REFUSED_CLEANLY

#!/usr/bin/env bash
# The AVX2 contact kernel must be the only code of the DEM library that uses
# AVX registers: baseline code that did (for example an inline function
# emitted by the AVX2 translation unit and picked by the linker) would crash
# with SIGILL on processors without AVX2. Disassembles every member of the
# archive except contact_lanes_avx2.cc.o and fails on any %ymm/%zmm operand.
# Usage: check_avx_confined.sh <libfemxdem_dem.a>
set -euo pipefail
lib=$1
command -v objdump > /dev/null || { echo "objdump not found" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
(cd "$dir" && ar x "$lib")
[ -f "$dir/contact_lanes_avx2.cc.o" ] ||
  echo "note: no AVX2 kernel in this build (non-x86-64 or compiler without -mavx2)"
status=0
for o in "$dir"/*.o; do
  [ "$(basename "$o")" = contact_lanes_avx2.cc.o ] && continue
  n=$(objdump -d --no-show-raw-insn "$o" | grep -cE '%[yz]mm[0-9]' || true)
  if [ "$n" -gt 0 ]; then
    echo "$(basename "$o"): $n instructions with AVX registers outside the AVX2 kernel" >&2
    status=1
  fi
done
if [ -f "$dir/contact_lanes_avx2.cc.o" ]; then
  n=$(objdump -d --no-show-raw-insn "$dir/contact_lanes_avx2.cc.o" | grep -cE '%ymm[0-9]' || true)
  [ "$n" -gt 0 ] || { echo "contact_lanes_avx2.cc.o has no AVX instruction" >&2; status=1; }
  # Only the kernel's own symbols may be defined there.
  extra=$(nm -C --defined-only "$dir/contact_lanes_avx2.cc.o" | awk '$2 ~ /[TtWw]/' |
          grep -v 'femxdem::dem::lanes::compute_group' || true)
  [ -z "$extra" ] || { echo "contact_lanes_avx2.cc.o defines other code:" >&2; echo "$extra" >&2; status=1; }
fi
[ $status -eq 0 ] && echo "AVX confined to the AVX2 contact kernel"
exit $status

#!/usr/bin/env bash
# Runs femxdem-rve on rve_target_void_ratio.prm and checks that the prepared
# sample's void ratio is within the tolerance of the target (0.70 +- 0.01),
# that the search reported every preparation it made, and that the saved
# sample records the friction the search chose (not the entry's default).
# Usage: check_rve_target.sh <femxdem-rve> <prm>
set -euo pipefail
# The outputs go to the working directory (the .prm is in the source tree).
sed 's|^\(  set Preparation friction range.*\)$|\1\n  set Save sample = saved.h5|' "$2" > rve_target_void_ratio_save.prm
grep -q "set Save sample = saved.h5" rve_target_void_ratio_save.prm
rm -f saved.h5
out=$("$1" --output rve_target_void_ratio rve_target_void_ratio_save.prm 2>&1)
echo "$out"
line=$(echo "$out" | grep "prepared with friction")
e=$(echo "$line" | sed -E 's/.*: e = ([0-9.eE+-]+),.*/\1/')
n=$(echo "$line" | sed -E 's/.*\(([0-9]+) preparation.*/\1/')
reported=$(echo "$out" | grep -c "search: preparation friction .* -> e = .* (target 0.7)")
[ "$reported" = "$n" ] ||
  { echo "the search made $n preparations but reported $reported"; exit 1; }
mu=$(echo "$line" | sed -E 's/prepared with friction ([0-9.eE+-]+) .*/\1/')
/usr/bin/python3 - saved.h5 "$mu" <<'PY' || exit 1
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    v = f["metadata"].attrs["preparation_friction"]
recorded = float(v.decode() if isinstance(v, bytes) else v)
if abs(recorded - float(sys.argv[2])) > 1e-5 * max(1.0, abs(recorded)) or recorded == 0.5:
    sys.exit(f"saved sample records preparation_friction {recorded}, the search chose {sys.argv[2]}")
print(f"saved sample records the chosen friction {recorded}")
PY
/usr/bin/python3 -c "import sys; e=float('$e'); sys.exit(0 if abs(e-0.70) <= 0.01 else 1)" \
  && echo "TARGET_REACHED e=$e" || { echo "target missed: e=$e"; exit 1; }

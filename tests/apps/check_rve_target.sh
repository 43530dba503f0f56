#!/usr/bin/env bash
# Runs femxdem-rve on rve_target_void_ratio.prm and checks that the prepared
# sample's void ratio is within the tolerance of the target (0.70 +- 0.01),
# and that the search reported every preparation it made.
# Usage: check_rve_target.sh <femxdem-rve> <prm>
set -euo pipefail
# The outputs go to the working directory (the .prm is in the source tree).
out=$("$1" --output rve_target_void_ratio "$2" 2>&1)
echo "$out"
line=$(echo "$out" | grep "prepared with friction")
e=$(echo "$line" | sed -E 's/.*: e = ([0-9.eE+-]+),.*/\1/')
n=$(echo "$line" | sed -E 's/.*\(([0-9]+) preparation.*/\1/')
reported=$(echo "$out" | grep -c "search: preparation friction .* -> e = .* (target 0.7)")
[ "$reported" = "$n" ] ||
  { echo "the search made $n preparations but reported $reported"; exit 1; }
/usr/bin/python3 -c "import sys; e=float('$e'); sys.exit(0 if abs(e-0.70) <= 0.01 else 1)" \
  && echo "TARGET_REACHED e=$e" || { echo "target missed: e=$e"; exit 1; }

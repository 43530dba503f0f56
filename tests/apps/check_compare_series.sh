#!/usr/bin/env bash
# compare_series.py must pass a series against itself and fail on a
# perturbed cell, a missing row, an extra column, a NaN, an empty reference.
set -u
cmp=${1:?usage: check_compare_series.sh <compare_series.py> <series>}
ref=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
/usr/bin/python3 "$cmp" "$ref" "$ref" > /dev/null || { echo "FAIL: itself refused"; status=1; }
expect_fail() {
  local what=$1 file=$2
  if /usr/bin/python3 "$cmp" "$file" "$ref" > "$work/out" 2>&1; then
    echo "FAIL: not caught: $what"; status=1
  else
    echo "caught: $what: $(tail -1 "$work/out")"
  fi
}
# Row 5 (after the '#' lines), column 3 scaled by 1 + 1e-5.
awk 'BEGIN{OFS="\t"} /^#/ {print; next} {n++; if (n == 5) $3 = $3 * (1 + 1e-5); print}' "$ref" > "$work/perturbed"
expect_fail "a cell off by 1e-5" "$work/perturbed"
awk '/^#/ {print; next} {n++; if (n != 7) print}' "$ref" > "$work/short"
expect_fail "a missing row" "$work/short"
awk 'BEGIN{OFS="\t"} /^#/ {print; next} {n++; if (n == 3) $0 = $0 "\t1"; print}' "$ref" > "$work/wide"
expect_fail "an extra column" "$work/wide"
awk 'BEGIN{OFS="\t"} /^#/ {print; next} {n++; if (n == 4) $2 = "nan"; print}' "$ref" > "$work/nan"
expect_fail "a NaN" "$work/nan"
grep '^#' "$ref" > "$work/empty"
if /usr/bin/python3 "$cmp" "$ref" "$work/empty" > "$work/out" 2>&1; then
  echo "FAIL: an empty reference passed"; status=1
else
  echo "caught: an empty reference: $(tail -1 "$work/out")"
fi
[[ $status -eq 0 ]] && echo "compare_series.py catches every kind"
exit $status

#!/usr/bin/env bash
# Prepares a library of samples that differ only in their seed, for FEM x DEM
# runs in which every Gauss point draws one of them ('Sample files' with
# several files; the choice is a hash of the cell id and quadrature index).
#   make_library.sh <femxdem-rve> <template.prm> <number of seeds>
# For template NAME.prm it writes NAME_s1.h5 ... NAME_sN.h5 (and .log) in
# the template's directory; the template must contain 'set Seed = 1' and
# 'set Save sample = NAME_s1.h5'. Samples already there are kept.
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: $0 <femxdem-rve> <template.prm> <number of seeds>" >&2
  exit 1
fi
n=$3
[ -f "$2" ] || { echo "$0: template '$2' does not exist" >&2; exit 1; }
[ -x "$1" ] || { echo "$0: '$1' is not an executable femxdem-rve" >&2; exit 1; }
# Absolute paths: the script works in the template's directory.
rve=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
dir=$(cd "$(dirname "$2")" && pwd)
name=$(basename "$2" .prm)
template=$dir/$name.prm
grep -Eq "^ *set Seed *= *1 *$" "$template" ||
  { echo "$0: $template has no line 'set Seed = 1'" >&2; exit 1; }
grep -Eq "^ *set Save sample *= *${name}_s1.h5 *$" "$template" ||
  { echo "$0: $template has no line 'set Save sample = ${name}_s1.h5'" >&2; exit 1; }
[[ "$n" =~ ^[1-9][0-9]*$ ]] ||
  { echo "$0: number of seeds '$n' is not a positive integer" >&2; exit 1; }
cd "$dir"
for s in $(seq 1 "$n"); do
  out=${name}_s${s}.h5
  if [ -f "$out" ]; then continue; fi
  tmp=$(mktemp "${name}_s${s}.XXXXXX.prm")
  sed -e "s/^\( *set Seed *= *\)1 *$/\1${s}/" \
      -e "s/^\( *set Save sample *= *\)${name}_s1.h5 *$/\1${out}/" \
      -e "s/^\( *set Directory *= *\).*$/\1${name}_s${s}.out/" \
      "$template" > "$tmp"
  if ! "$rve" "$tmp" > "${name}_s${s}.log" 2>&1; then
    echo "$0: preparing seed $s failed, see $dir/${name}_s${s}.log" >&2
    rm -f "$tmp"
    exit 1
  fi
  rm -rf "$tmp" "${name}_s${s}.out"
  echo "$out: $(grep '^sample:' "${name}_s${s}.log")"
done

#!/usr/bin/env bash
# Fails if a file under dem/ includes deal.II, fem/ or coupling/ headers, or if
# a file under fem/ includes dem/ or coupling/ headers (STYLE.md section 2).
set -u
root=${1:?usage: check_layering.sh <repo root>}
status=0
check() {
  local dir=$1 pattern=$2
  [[ -d "$root/$dir" ]] || return 0
  local hits
  hits=$(grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($pattern)" \
           --include='*.h' --include='*.cc' --include='*.cpp' --include='*.hpp' "$root/$dir" || true)
  if [[ -n "$hits" ]]; then
    echo "layering violation in $dir/ (forbidden: $pattern):"
    echo "$hits"
    status=1
  fi
}
check dem 'deal\.II/|fem/|coupling/|mpi\.h'
check fem 'dem/|coupling/'
[[ $status -eq 0 ]] && echo "layering ok"
exit $status

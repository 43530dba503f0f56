#!/usr/bin/env bash
# Fails if a file under dem/ includes deal.II, MPI, fem/ or coupling/
# headers, if a file under fem/ includes dem/ or coupling/ headers, or if
# fem/ names a DEM type (STYLE.md section 2: fem/ never names a DEM type).
# Quoted includes are resolved against the including file's folder and the
# repository root, so "../fem/x.h" from dem/ is caught like "fem/x.h".
# The DEM types are the struct/class/using names declared in dem/ headers
# (a few generic ones, such as Error or Result, left out); in fem/ the
# namespace dem:: is refused as well.
set -u
root=${1:?usage: check_layering.sh <repo root>}
root=$(cd "$root" && pwd)
status=0
types=()

# The repository folder (dem, fem, coupling, ...) that a quoted include of
# $1 (a file) named $2 refers to, or nothing.
include_target() {
  local file=$1 name=$2 dir candidate
  dir=$(dirname "$file")
  for candidate in "$dir/$name" "$root/$name"; do
    if [[ -e "$candidate" ]]; then
      candidate=$(realpath -m "$candidate")
      candidate=${candidate#"$root"/}
      echo "${candidate%%/*}"
      return
    fi
  done
  # Not found: judge by the written path with ./ and ../ resolved from the
  # file's folder.
  candidate=$(realpath -m "$dir/$name")
  candidate=${candidate#"$root"/}
  echo "${candidate%%/*}"
}

check() {
  local dir=$1 system_pattern=$2 forbidden=$3
  [[ -d "$root/$dir" ]] || return 0
  local file line name target
  while IFS= read -r file; do
    while IFS= read -r line || [[ -n $line ]]; do
      if [[ $line =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\<([^>]*)\> ]]; then
        name=${BASH_REMATCH[1]}
        if [[ -n $system_pattern && $name =~ $system_pattern ]]; then
          echo "layering violation in ${file#"$root"/}: #include <$name>"
          status=1
        fi
      elif [[ $line =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([^\"]*)\" ]]; then
        name=${BASH_REMATCH[1]}
        target=$(include_target "$file" "$name")
        if [[ " $forbidden " == *" $target "* ]]; then
          echo "layering violation in ${file#"$root"/}: #include \"$name\" ($target/)"
          status=1
        elif [[ -n $system_pattern && $name =~ $system_pattern ]]; then
          echo "layering violation in ${file#"$root"/}: #include \"$name\""
          status=1
        fi
      fi
    done < "$file"
  done < <(find "$root/$dir" -type f \( -name '*.h' -o -name '*.cc' -o -name '*.cpp' -o -name '*.hpp' \))
}
for d in dem fem; do
  [[ -d "$root/$d" ]] || { echo "no $d/ folder under $root"; exit 1; }
done
check dem '^(deal\.II/|mpi\.h$|fem/|coupling/)' "fem coupling apps"
check fem '^(dem/|coupling/)' "dem coupling apps"

# fem/ names no DEM type.
if [[ -d "$root/fem" && -d "$root/dem" ]]; then
  generic=' Error Result Mask Ops Vec Real Rotation '
  types=()
  while IFS= read -r t; do
    [[ $generic == *" $t "* ]] || types+=("$t")
  done < <(grep -rhoE '^[[:space:]]*(struct|class|enum class|using)[[:space:]]+[A-Z][A-Za-z0-9_]+' \
             --include='*.h' "$root/dem" | awk '{print $NF}' | sort -u)
  if ((${#types[@]} == 0)); then
    echo "no DEM types found in dem/ headers: the extraction is broken"
    exit 1
  fi
  pattern='(^|[^A-Za-z0-9_])dem::'
  if ((${#types[@]})); then
    pattern+="|\\b($(IFS='|'; echo "${types[*]}"))\\b"
  fi
  hits=$(grep -rnE "$pattern" --include='*.h' --include='*.cc' --include='*.cpp' \
           --include='*.hpp' "$root/fem" || true)
  if [[ -n "$hits" ]]; then
    echo "layering violation: fem/ names a DEM type or dem:: (${#types[@]} DEM types known):"
    echo "${hits//"$root"\//}"
    status=1
  fi
fi
[[ $status -eq 0 ]] && echo "layering ok (${#types[@]} DEM types checked in fem/)"
exit $status

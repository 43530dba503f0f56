#!/usr/bin/env bash
# Fits the eq-27 strength envelope and the eq-28/29 evolution laws of a
# sample library (make_library.sh) in RVE mode, so that a FEM x DEM case
# that uses the library compares its B_sigma with a law of its own samples
# (Strength envelope = M, p_t, p_c, n and Law parameter a, b in 'Material
# N/dem rve').
#   fit_library.sh <build dir> <library prefix> <number of seeds> [output dir]
# For every seed s (PREFIX_s<s>.h5) it runs drained triaxial tests (CTT) at
# sigma_3 = 25, 50, 100 and 200 kPa to FINAL_STRAIN (default 0.06) on both
# cores, then femxdem-rve-analyze over all of them. It prints the lines to
# paste into the case's .prm. Environment: FINAL_STRAIN, RATE (50 1/s),
# JOBS (2), PRESSURES ("25e3 50e3 100e3 200e3").
set -euo pipefail
if [ $# -lt 3 ] || [ $# -gt 4 ]; then
  echo "usage: $0 <build dir> <library prefix> <number of seeds> [output dir]" >&2
  exit 1
fi
build=$(cd "$1" && pwd)
prefix=$2
n=$3
out=${4:-${prefix}_fit}
final=${FINAL_STRAIN:-0.06}
rate=${RATE:-50}
jobs=${JOBS:-2}
pressures=${PRESSURES:-25e3 50e3 100e3 200e3}
[[ "$n" =~ ^[1-9][0-9]*$ ]] ||
  { echo "$0: number of seeds '$n' is not a positive integer" >&2; exit 1; }
for s in $(seq 1 "$n"); do
  [ -f "${prefix}_s${s}.h5" ] ||
    { echo "$0: sample ${prefix}_s${s}.h5 is missing (make_library.sh)" >&2; exit 1; }
done
mkdir -p "$out/prm"
out=$(cd "$out" && pwd)
start=$(date +%s)
cases=()
for s in $(seq 1 "$n"); do
  sample=$(cd "$(dirname "${prefix}_s${s}.h5")" && pwd)/$(basename "${prefix}_s${s}.h5")
  for s3 in $pressures; do
    name=s${s}_ctt_${s3}
    cat > "$out/prm/$name.prm" <<PRM
subsection Sample
  set Source        = hdf5
  set Input file    = $sample
  set Install bonds = false
end
subsection Element test
  set Type               = ctt
  set Confining pressure = $s3
  set Axial strain rate  = $rate
  set Final axial strain = $final
end
subsection Output
  set Directory = $out/$name
  set Test mode = true
end
PRM
    cases+=("$name")
  done
done
printf '%s\n' "${cases[@]}" | xargs -P "$jobs" -I{} sh -c \
  "'$build/apps/femxdem-rve' '$out/prm/{}.prm' > '$out/{}.log' 2>&1 || { echo 'case {} failed:'; tail -3 '$out/{}.log'; exit 255; }"
"$build/apps/femxdem-rve-analyze" --output "$out/analysis" \
  --ctt "$out"/s*_ctt_*/series.tsv > "$out/analysis.log"
cat "$out/analysis.log"
get() { sed -n "s/^$1 *= *//p" "$out/analysis/analysis.txt" | head -1; }
# The evolution law with the better fit (R^2): eq. 28 or eq. 29.
if /usr/bin/python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) >= float(sys.argv[2]) else 1)" \
     "$(get eq28_r_squared)" "$(get eq29_r_squared)"; then
  law=exponential a=$(get eq28_c_a) b=$(get eq28_c_b) r2=$(get eq28_r_squared)
else
  law=hyperbolic a=$(get eq29_h_a) b=$(get eq29_h_b) r2=$(get eq29_r_squared)
fi
cat <<EOF
# fitted on ${#cases[@]} CTT runs in $(( $(date +%s) - start )) s (envelope R^2 = $(get envelope_r_squared),
# $law law R^2 = $r2; eq 28 $(get eq28_r_squared), eq 29 $(get eq29_r_squared)); paste into 'Material N/dem rve':
    set Strength envelope = $(get envelope_M), $(get envelope_p_t), $(get envelope_p_c), $(get envelope_n)
    set Evolution law    = $law
    set Law parameter a  = $a
    set Law parameter b  = $b
EOF

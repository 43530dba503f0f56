#!/usr/bin/env bash
# The paper's campaign (He, Li & Rui 2024, section 3) for samples I
# (sigma_c^b = 5 MPa) and II (25 MPa) bonded from ONE prepared packing, on
# both cores, then the degradation analysis and plots.
#   CTT  sigma_3 = 25, 50, 100, 200 kPa  (axial strain to FINAL_STRAIN)
#   CSR  0.4, 0.7, 1.0 and 1D            (25 ... 400 kPa increments)
#   TTT  p = 100 kPa, b = 0, 0.5, 1
# Usage: scripts/run_campaign.sh [build dir] [output dir]
# Environment: PARTICLES (300), SEED (1), FINAL_STRAIN (0.05), RATE (50), JOBS (2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
# Absolute: the .prm files written under $out/prm name paths in $out, and a
# .prm's relative paths start at its own folder.
out=$(realpath -m "${2:-$root/output/campaign}")
particles=${PARTICLES:-300}
seed=${SEED:-1}
final=${FINAL_STRAIN:-0.05}
rate=${RATE:-50}
jobs=${JOBS:-2}
rve="$build/apps/femxdem-rve"
mkdir -p "$out/prm"
start=$(date +%s)

# 1. One unbonded packing: generation, compaction, K0 at 12.5 kPa.
cat > "$out/prm/packing.prm" <<PRM
subsection Sample
  set Number of particles  = $particles
  set Seed                 = $seed
  set Preparation friction = 0.24
  set Install bonds        = false
  set Save unbonded sample = $out/packing.h5
end
subsection Element test
  set Type          = isotropic
  set Stress levels = 12500
end
subsection Output
  set Directory = $out/packing
  set Test mode = true
end
PRM
"$rve" "$out/prm/packing.prm" > "$out/packing.log"

# 2. All paths for both samples.
write_case() { # name strength type extra-lines
  local name=$1 strength=$2 type=$3 extra=$4
  cat > "$out/prm/$name.prm" <<PRM
subsection Contact model
  set Bond compressive strength = $strength
end
subsection Sample
  set Source        = hdf5
  set Input file    = $out/packing.h5
  set Install bonds = true
end
subsection Element test
  set Type               = $type
  set Axial strain rate  = $rate
  set Final axial strain = $final
  set Stress levels      = 25e3, 50e3, 100e3, 200e3, 400e3
$extra
end
subsection Output
  set Directory = $out/$name
  set Test mode = true
end
PRM
  echo "$name"
}
cases=()
for sample in I II; do
  strength=$([[ $sample == I ]] && echo 5e6 || echo 25e6)
  for s3 in 25e3 50e3 100e3 200e3; do
    cases+=("$(write_case "${sample}_ctt_$s3" $strength ctt "  set Confining pressure = $s3")")
  done
  for r in 0.4 0.7 1.0; do
    cases+=("$(write_case "${sample}_csr_$r" $strength csr "  set Stress ratio = $r")")
  done
  cases+=("$(write_case "${sample}_1d" $strength oedometric "")")
  for b in 0 0.5 1; do
    cases+=("$(write_case "${sample}_ttt_b$b" $strength ttt "  set Mean stress = 100e3
  set Intermediate coefficient = $b")")
  done
done
printf '%s\n' "${cases[@]}" | xargs -P "$jobs" -I{} sh -c "'$rve' '$out/prm/{}.prm' > '$out/{}.log' 2>&1 || { echo 'case {} failed:'; tail -3 '$out/{}.log'; exit 255; }"

# 3. Analysis, plots and the paper-claims check per sample.
for sample in I II; do
  "$build/apps/femxdem-rve-analyze" --output "$out/analysis_$sample" \
    --ctt "$out/${sample}"_ctt_*/series.tsv \
    --paths "$out/${sample}"_csr_*/series.tsv "$out/${sample}_1d/series.tsv" "$out/${sample}"_ttt_*/series.tsv \
    > "$out/analysis_$sample.log"
  cat "$out/analysis_$sample.log"
  if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    /usr/bin/python3 "$root/scripts/plot_series.py" "$out/${sample}"_ctt_*/series.tsv "$out/ctt_$sample.png"
    /usr/bin/python3 "$root/scripts/plot_series.py" "$out/${sample}"_csr_*/series.tsv "$out/${sample}_1d/series.tsv" "$out/compression_$sample.png"
    /usr/bin/python3 "$root/scripts/plot_series.py" "$out/${sample}"_ttt_*/series.tsv "$out/ttt_$sample.png"
    /usr/bin/python3 "$root/scripts/plot_degradation.py" "$out/analysis_$sample" "$out/degradation_$sample.png"
  fi
done
/usr/bin/python3 "$root/scripts/check_paper_claims.py" "$out" | tee "$out/claims.txt"
echo "campaign: ${#cases[@]} runs + packing in $(( $(date +%s) - start )) s with $jobs jobs; results in $out"

#!/usr/bin/env bash
# check_relative_paths.sh <femxdem-rve> <femxdem-bvp> <valid bvp .prm> <sample.h5> <sample_150.prm>
# Every path a .prm names is relative to the .prm's folder, not to the
# working directory (README, Conventions: "Paths"); --output DIR is relative
# to the working directory. Run from a folder 'elsewhere' beside the .prm's
# folder 'case':
#  1. femxdem-rve reads Sample/Input file and writes Output/Directory in
#     case/, and nothing in the working directory;
#  2. femxdem-rve --output o writes the series to ./o;
#  3. a generated sample (sample_150.prm) goes to case/ (Save sample, Save
#     unbonded sample);
#  4. femxdem-bvp writes Output/Directory in case/; --output o2 to ./o2.
set -euo pipefail
rve=$1 bvp=$2 valid=$3 sample=$4 generate=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/case" "$work/elsewhere"
cp "$sample" "$work/case/sample.h5"
cat > "$work/case/rve.prm" <<PRM
subsection Sample
  set Source      = hdf5
  set Input file  = sample.h5
end
subsection Element test
  set Type               = ctt
  set Confining pressure = 50e3
  set Axial strain rate  = 50
  set Final axial strain = 0.0005
  set Output interval    = 500
end
subsection Output
  set Directory = rve_out
  set Test mode = true
end
PRM
sed -e "s|set Directory = hostile_output|set Directory = bvp_out|" "$valid" > "$work/case/bvp.prm"
cd "$work/elsewhere"
fail() { echo "FAILED: $*"; ls -R "$work"; exit 1; }

"$rve" ../case/rve.prm > rve.log 2>&1 || { cat rve.log; fail "femxdem-rve run"; }
[ -f ../case/rve_out/series.tsv ] || fail "femxdem-rve: no case/rve_out/series.tsv"
[ ! -e rve_out ] && [ ! -e series.tsv ] ||
  fail "femxdem-rve wrote into the working directory"

"$rve" --output o ../case/rve.prm > rve2.log 2>&1 || { cat rve2.log; fail "femxdem-rve --output"; }
[ -f o/series.tsv ] || fail "femxdem-rve --output o: no ./o/series.tsv"
cmp -s o/series.tsv ../case/rve_out/series.tsv || fail "the two series differ"

sed -e "s|set Save sample *=.*|set Save sample = saved.h5\n  set Save unbonded sample = unbonded.h5|" \
    -e "s|set Directory *=.*|set Directory = gen_out|" "$generate" > ../case/gen.prm
"$rve" ../case/gen.prm > gen.log 2>&1 || { cat gen.log; fail "femxdem-rve generate"; }
[ -f ../case/saved.h5 ] && [ -f ../case/unbonded.h5 ] && [ -f ../case/gen_out/series.tsv ] ||
  fail "femxdem-rve: Save sample, Save unbonded sample or the series not in case/"
[ ! -e saved.h5 ] && [ ! -e unbonded.h5 ] && [ ! -e gen_out ] ||
  fail "femxdem-rve wrote a sample into the working directory"

"$bvp" --threads 1 ../case/bvp.prm > bvp.log 2>&1 || { cat bvp.log; fail "femxdem-bvp run"; }
[ -f ../case/bvp_out/load_displacement.tsv ] || fail "femxdem-bvp: no case/bvp_out/load_displacement.tsv"
[ ! -e bvp_out ] || fail "femxdem-bvp wrote into the working directory"
"$bvp" --threads 1 --output o2 ../case/bvp.prm > bvp2.log 2>&1 || { cat bvp2.log; fail "femxdem-bvp --output"; }
[ -f o2/load_displacement.tsv ] || fail "femxdem-bvp --output o2: no ./o2/load_displacement.tsv"
grep -q "set Directory *= *$(pwd -P)/o2" o2/parameters.prm ||
  fail "parameters.prm does not record the --output directory"
cmp -s o2/load_displacement.tsv ../case/bvp_out/load_displacement.tsv || fail "the two load tables differ"
echo RELATIVE_PATHS_OK

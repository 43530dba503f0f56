#!/bin/bash
# The commands of benchmarks/stability/README.md's table (issue 14,
# docs/stability.md, docs/energy_balance.md) with one command, in turn: the
# RVE sweeps on samples I and II, the energy balance over whole element
# tests (a CTT, undamped too, and a 1D compression), the 10^7-step holds,
# the energy conservation runs (safety 0.5, 0.25, 0.125; the packing
# about its equilibrium; the FCC lattice), the extreme inputs, the biaxial
# mesh study with its load curves and softening zones, and the cube's
# FEM x DEM convergence grid; with --with-ensembles also the biaxial
# run-to-run floors of the 13 and 10 mm meshes (six step sequences each,
# hours, in <build>/mesh_floor as the committed ones). Not in it: the other
# speeds of docs/energy_balance.md, plot_long_hold.py, the 6 x 1 x 12 mesh
# and the small triaxial's convergence grid (benchmarks/time_vs_error,
# hours).
#
#   benchmarks/stability/run_all.sh [--build build] [--with-ensembles] [--dry-run]
#                                   [--only STEP[,STEP...]]
#
# --only runs the steps named (as --dry-run lists them) and no others; what
# they read must exist: the holds and energy_balance read the sample that
# sweeps_I prepares, extreme_inputs and convergence_cube the one of the
# sample_150 step, mesh_study the dense_library, band_profile and
# mesh_study_load the mesh_study runs, convergence_cube_plot its rows. An
# --only run writes its times to times_only.tsv, not over times.tsv.
#
# Results go under <build>/stability, <build>/extreme_inputs,
# <build>/mesh_study (<build>/mesh_floor), <build>/time_vs_error and
# <build>/stability_all (each step's log and the times, times.tsv). Only
# two steps write into the source tree, into files git ignores: the
# 150-sphere sample apps/bvp/samples/sample_150.h5 that extreme_inputs.py
# and the cube grid use (made as scripts/quickstart.sh makes it, if
# missing) and the dense sample-II library apps/bvp/samples/dense_II_150_s*
# of the mesh study (likewise). Runs that the scripts cache (sweeps,
# mesh-study and grid runs) are not repeated when the command is started
# again. A step that fails is reported with its log named and the others
# still run; the command then exits 1, naming the failed steps (sample II's
# undamped sweep value fails by design, docs/stability.md "Sample II", and
# is passed to run_sweeps.py as an expected failure). On the idle 2-core
# development machine, from a fresh build folder (nothing cached), its
# first form (17 steps, run by eval) ran end to end in 2,801 s (47 min)
# without the ensembles and exited 0; this form then reran all 19 steps
# with the cached runs reused (2026-12-18; the step times in
# benchmarks/stability/README.md).
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build
ensembles=0
dry=0
only=
while [[ $# -gt 0 ]]; do
  case $1 in
    --build) [[ $# -ge 2 ]] || { echo "run_all.sh: --build needs a folder" >&2; exit 1; }
             build=$(cd "$2" 2>/dev/null && pwd) ||
               { echo "run_all.sh: --build '$2': no such folder" >&2; exit 1; }; shift 2 ;;
    --with-ensembles) ensembles=1; shift ;;
    --dry-run) dry=1; shift ;;
    --only) [[ $# -ge 2 && $2 =~ ^[^,]+(,[^,]+)*$ ]] ||
              { echo "run_all.sh: --only needs step names separated by commas (see --dry-run)" >&2; exit 1; }
            only=,$2,; shift 2 ;;
    -h|--help) sed -n '2,/^set -uo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run_all.sh: unknown argument '$1' (see --help)" >&2; exit 1 ;;
  esac
done
py=/usr/bin/python3
s=$root/benchmarks/stability
b=$build/benchmarks
# The steps: each a name and its words, kept as one string split on the
# unit separator (no eval: the words are passed as they are, so paths may
# hold spaces and quotes, though not a newline or that separator).
sep=$'\x1f'
steps=()
step() { # step NAME WORD...
  local name=$1 IFS=$sep
  shift
  steps+=("$name$sep$*")
}
step sweeps_I $py "$s/run_sweeps.py" --build "$build" --tests ctt,csr
step sweeps_I_rate_set $py "$s/run_sweeps.py" --build "$build" --sweeps rate_set --tests csr
step sweeps_II $py "$s/run_sweeps.py" --build "$build" --sample II --sweeps rate,safety,damping,density,floor \
  --tests ctt,csr --expected-failures damping=0
step energy_balance $py "$s/energy_runs.py" --build "$build" --out "$build/stability_all/energy_balance.tsv"
step hold_fixed "$b/femxdem-long-hold" "$build/stability/sample_150.h5" fixed 10000000
step hold_servo "$b/femxdem-long-hold" "$build/stability/sample_150.h5" servo 10000000
step energy_gas "$b/femxdem-energy-conservation" 1000000
step energy_gas_safety_0.25 "$b/femxdem-energy-conservation" 1000000 --safety 0.25
step energy_gas_safety_0.125 "$b/femxdem-energy-conservation" 1000000 --safety 0.125
step energy_equilibrium "$b/femxdem-energy-conservation" 1000000 --equilibrate 1e-6 --speed 1e-3
step energy_fcc "$b/femxdem-energy-conservation" 1000000 --fcc --speed 1e-3
# The two samples in the source tree (git ignores them), made only if
# missing; the paths are the scripts' arguments, not part of their text.
step sample_150 bash -c 'test -f "$1/apps/bvp/samples/sample_150.h5" || (cd "$1" && "$2" apps/bvp/samples/sample_150.prm > apps/bvp/samples/sample_150.log)' \
  sample_150 "$root" "$build/apps/femxdem-rve"
step extreme_inputs $py "$s/extreme_inputs.py" --build "$build"
step dense_library bash -c 'ls "$1"/dense_II_150_s{1,2,3,4}.h5 > /dev/null 2>&1 || "$3" "$2" "$1/dense_II_150.prm" 4' \
  dense_library "$root/apps/bvp/samples" "$build/apps/femxdem-rve" "$root/apps/bvp/samples/make_library.sh"
step mesh_study $py "$s/mesh_study.py" --build "$build" --meshes '2,1,4;3,1,6;4,1,8' --out "$build/stability_all/mesh_study.tsv"
step band_profile $py "$s/band_profile.py" "$build/mesh_study/m214" "$build/mesh_study/m316" "$build/mesh_study/m418" \
  --out "$build/stability_all/band_profile.tsv" --png "$build/stability_all/band_profile.png"
step mesh_study_load $py "$s/plot_mesh_study.py" "$build/mesh_study/m214" "$build/mesh_study/m316" \
  "$build/mesh_study/m418" --png "$build/stability_all/mesh_study_load.png"
step convergence_cube $py "$root/benchmarks/time_vs_error/run_grid.py" --build "$build" --grid convergence --cases cube \
  --out "$build/stability_all/convergence_cube.tsv"
step convergence_cube_plot $py "$root/benchmarks/time_vs_error/plot_convergence.py" \
  "$build/stability_all/convergence_cube.tsv" --case cube --png "$build/stability_all/convergence_cube.png"
if [[ $ensembles == 1 ]]; then
  step ensemble_3x1x6 $py "$s/mesh_study.py" --build "$build" --work "$build/mesh_floor" --meshes 3,1,6 \
    --step-factors 1,0.98,1.02,0.96,1.04,0.99,1.01 --threads 1 --out "$build/stability_all/ensemble_3x1x6.tsv"
  step ensemble_4x1x8 $py "$s/mesh_study.py" --build "$build" --work "$build/mesh_floor" --meshes 4,1,8 \
    --step-factors 0.98,1.02,0.96,1.04,0.99,1.01 --threads 1 --out "$build/stability_all/ensemble_4x1x8.tsv"
fi
words_of() { # words_of STEP: the step's name, then its words, into $name and ${words[@]}
  IFS=$sep read -r -a words <<< "$1"
  name=${words[0]}
  words=("${words[@]:1}")
}
# --only NAME[,NAME]: those steps alone, each name checked.
if [[ -n $only ]]; then
  chosen=()
  for entry in "${steps[@]}"; do
    words_of "$entry"
    [[ $only == *,"$name",* ]] && chosen+=("$entry")
  done
  names=,
  for entry in "${chosen[@]}"; do words_of "$entry"; names+=$name,; done
  IFS=, read -r -a wanted <<< "${only:1:${#only}-2}"
  for w in "${wanted[@]}"; do
    [[ $names == *,"$w",* ]] ||
      { echo "run_all.sh: --only: no step '$w' (see --dry-run; the ensembles need --with-ensembles)" >&2; exit 1; }
  done
  steps=("${chosen[@]}")
fi
if [[ $dry == 1 ]]; then
  for entry in "${steps[@]}"; do
    words_of "$entry"
    line="$name:"
    for w in "${words[@]}"; do
      if [[ $w =~ ^[A-Za-z0-9._/+,=:@%-]+$ ]]; then line+=" $w"
      else line+=" '${w//\'/\'\\\'\'}'"; fi
    done
    echo "$line"
  done
  exit 0
fi
for program in "$build/apps/femxdem-rve" "$build/apps/femxdem-bvp" "$b/femxdem-long-hold" \
               "$b/femxdem-energy-conservation"; do
  [[ -x $program ]] || { echo "run_all.sh: no $program: build first (cmake --build $build)" >&2; exit 1; }
done
out=$build/stability_all
mkdir -p "$out" || exit 1
times=$out/times.tsv
[[ -z $only ]] || times=$out/times_only.tsv
printf 'step\tseconds\n' > "$times"
start=$(date +%s)
failed=()
for entry in "${steps[@]}"; do
  words_of "$entry"
  echo "run_all.sh: $name ($(date -u +%H:%M:%S), $(( $(date +%s) - start )) s so far)"
  t0=$(date +%s)
  "${words[@]}" > "$out/$name.log" 2>&1
  rc=$?
  printf '%s\t%d\n' "$name" $(( $(date +%s) - t0 )) >> "$times"
  if [[ $rc != 0 ]]; then
    echo "run_all.sh: step $name failed (exit $rc); its log: $out/$name.log" >&2
    failed+=("$name")
  fi
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "run_all.sh: ${#steps[@]} steps in $(( $(date +%s) - start )) s; failed: ${failed[*]} (logs in $out); times in $times" >&2
  exit 1
fi
echo "run_all.sh: all ${#steps[@]} steps done in $(( $(date +%s) - start )) s; times in $times"

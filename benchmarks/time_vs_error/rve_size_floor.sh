#!/usr/bin/env bash
# rve_size_floor.sh <build dir> [work dir] [--with-reference]: the chaotic floor of the cube
# FEM x DEM case (apps/bvp/cases/cube_element/ctt.prm, 8 RVEs, as shipped)
# against the RVE size (issue 12: is the 0.02 RMS B_sigma goal reachable?).
# Prepares bonded samples of 300 and 1000 spheres as sample_150.prm does
# (seed 1, the same preparation), then for 150, 300 and 1000 spheres runs
# the shipped case and four copies with load steps x 0.96, 0.98, 1.02, 1.04
# (runs that differ only in their step sequence) through run_grid.py
# (--against default: floor_* columns, each copy against the size's own
# default run). Writes <work>/rve_<n>.tsv and <work>/rve_size_floor.tsv
# (all rows, with a column rve_spheres). The B_sigma of every size uses the
# eq-27 envelope fitted to the 150-sphere sample (the case's). Runs and
# samples are cached: a second call repeats nothing (run_grid.py's cache
# knows the sample by its path only: after re-preparing a sample, changing
# sample_150.h5 or rebuilding, pass another work dir or --rerun through
# run_grid.py by hand). About 3 min on 2 cores.
# --with-reference: then, for the 1,000-sphere sample, the cube's
# quasi-static reference (run_grid.py's reference_settings) and the shipped
# case with one of the reference's knobs each (half the load step, Newton at
# 1e-3, 5e-6 per DEM step), against it: <work>/rve_1000_knobs.tsv (about
# 6 min more).
set -euo pipefail
with_reference=0
args=()
for a in "$@"; do
  case $a in
    --with-reference) with_reference=1 ;;
    -*) echo "$0: unknown option '$a' (see the header)" >&2; exit 2 ;;
    *) args+=("$a") ;;
  esac
done
((${#args[@]} >= 1 && ${#args[@]} <= 2)) ||
  { echo "usage: rve_size_floor.sh <build dir> [work dir] [--with-reference]" >&2; exit 2; }
set -- "${args[@]}"
build=$(cd "${1:?usage: rve_size_floor.sh <build dir> [work dir] [--with-reference]}" && pwd)
work=${2:-$build/rve_size}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mkdir -p "$work"
work=$(cd "$work" && pwd)
cp "$root/apps/bvp/samples/sample_150.h5" "$work/sample_150.h5"
for n in 300 1000; do
  [[ -f "$work/sample_$n.h5" ]] && continue
  sed -e "s/Number of particles    = 150/Number of particles    = $n/" \
      -e "s/sample_150.h5/sample_$n.h5/" \
      -e "s|set Directory = .|set Directory = out_$n|" \
      "$root/apps/bvp/samples/sample_150.prm" > "$work/sample_$n.prm"
  grep -q "Number of particles    = $n" "$work/sample_$n.prm" ||
    { echo "$0: sample_150.prm no longer sets 'Number of particles    = 150'" >&2; exit 1; }
  (cd "$work" && "$build/apps/femxdem-rve" "sample_$n.prm" > "sample_$n.log" 2>&1) ||
    { tail "$work/sample_$n.log" >&2; exit 1; }
  echo "prepared: $(grep '^sample:' "$work/sample_$n.log")"
done
labels='default;default,floor_0.96;default,floor_0.98;default,floor_1.02;default,floor_1.04'
for n in 150 300 1000; do
  /usr/bin/python3 "$here/run_grid.py" --build "$build" --grid secant --cases cube \
    --against default --only "$labels" \
    --set "Material 0/dem rve/Sample files=$work/sample_$n.h5" \
    --work "$work/w$n" --out "$work/rve_$n.tsv" > "$work/grid_$n.log" 2>&1 ||
    { tail "$work/grid_$n.log" >&2; exit 1; }
done
/usr/bin/python3 - "$work" << 'PY'
import csv, sys, statistics
work = sys.argv[1]
rows = []
for n in (150, 300, 1000):
    with open(f"{work}/rve_{n}.tsv") as f:
        for r in csv.DictReader(f, delimiter="\t"):
            r = {"rve_spheres": str(n), **r}
            rows.append(r)
with open(f"{work}/rve_size_floor.tsv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]), delimiter="\t")
    w.writeheader()
    w.writerows(rows)
print("spheres  wall[s] (default)  Newton  floor: peak       curve      B_sigma RMS (mean)")
for n in (150, 300, 1000):
    d = [r for r in rows if r["rve_spheres"] == str(n)]
    base = next(r for r in d if r["label"] == "default")
    fl = [r for r in d if r["label"] != "default"]
    rng = lambda k: f"{min(float(r[k]) for r in fl):.3g}-{max(float(r[k]) for r in fl):.3g}"
    mean_b = statistics.mean(float(r["floor_B_sigma_rms"]) for r in fl)
    print(f"{n:>7}  {float(base['wall_time(s)']):>8.1f}  {base['newton_iterations']:>6}  "
          f"{rng('floor_peak'):>12} {rng('floor_curve'):>12} {rng('floor_B_sigma_rms'):>14} ({mean_b:.3f})")
print(f"wrote {work}/rve_size_floor.tsv")
PY
if ((with_reference)); then
  /usr/bin/python3 "$here/run_grid.py" --build "$build" --grid convergence --cases cube \
    --only 'default;default,step x0.5;default,tol=1e-3;default,strain/step=5e-6' \
    --set "Material 0/dem rve/Sample files=$work/sample_1000.h5" \
    --work "$work/w1000" --out "$work/rve_1000_knobs.tsv" > "$work/knobs_1000.log" 2>&1 ||
    { tail "$work/knobs_1000.log" >&2; exit 1; }
  /usr/bin/python3 - "$work/rve_1000_knobs.tsv" << 'PY'
import csv, sys
print("1,000 spheres, against their quasi-static reference (peak: signed):")
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
ref = float(next(r for r in rows if r["label"] == "reference")["peak"])
for r in rows:
    print(f"  {r['label']:<26} wall {float(r['wall_time(s)']):7.1f} s  Newton {r['newton_iterations']:>4}"
          f"  peak {float(r['peak']):9.0f} N  {100 * (float(r['peak']) / ref - 1):+6.2f} %"
          f"  curve {100 * float(r['curve_error']):5.2f} %  B_sigma RMS {float(r['B_sigma_rms']):.3f}")
PY
fi

#!/usr/bin/env bash
# check_tangents.sh <femxdem-bvp> <case.prm> <sample.h5> <python>: the
# 'probe' and 'contact stiffness' tangents in a FEM x DEM run converge
# (exit 0, a done line) to the answer of 'sample moduli': the force on the
# driven face at every output time within 2e-3 (observed 2e-4; the tangent
# changes only the Newton path, the converged strains differ within the
# Newton tolerance); and each takes another number of Newton iterations
# than 'sample moduli' (so that it is seen to be used).
set -euo pipefail
bvp=$1 prm=$2 sample=$3 python=$4
work=$(mktemp -d tangents.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
for t in "sample moduli" "probe" "contact stiffness"; do
  n=${t// /_}
  sed -e "s|@DIR@|$n|" -e "s|@SAMPLE@|$sample|" \
      -e "s|set Tangent = sample moduli|set Tangent = $t|" "$prm" > "$n.prm"
  grep -q "set Tangent = $t" "$n.prm"
  "$bvp" --threads 1 "$n.prm" > "$n.log"
  grep "^done:" "$n.log"
done
"$python" - sample_moduli probe contact_stiffness <<'PY'
import csv, sys
def force(d):
    rows = list(csv.DictReader(open(d + "/load_displacement.tsv"), delimiter="\t"))
    assert len(rows) >= 3, (d, len(rows))
    return {round(float(r["time (s)"]), 9): float(r["F_z_5 (N)"]) for r in rows}
ref = force(sys.argv[1])
for other in sys.argv[2:]:
    f = force(other)
    assert f.keys() == ref.keys(), (other, sorted(f), sorted(ref))
    worst = max(abs(f[t] - ref[t]) / abs(ref[t]) for t in ref if ref[t] != 0)
    print(f"{other}: largest relative difference of F_z_5 {worst:.2e}")
    assert worst < 2e-3, other
# The tangent is really used: a probe or contact-stiffness tangent silently
# replaced by the sample moduli would give the same Newton path. Their
# Newton iteration totals must differ from the sample-moduli run's
# (observed 41 and 49 against 33).
def newton(d):
    rows = list(csv.DictReader(open(d + "/steps.tsv"), delimiter="\t"))
    return [int(r["newton_iterations (-)"]) for r in rows]
counts = {d: newton(d) for d in sys.argv[1:]}
for d, c in counts.items():
    print(f"{d}: {sum(c)} Newton iterations, per step {c}")
for other in sys.argv[2:]:
    assert sum(counts[other]) != sum(counts[sys.argv[1]]), \
        f"{other} takes as many Newton iterations as {sys.argv[1]}: its tangent is not used"
PY
echo TANGENTS_AGREE

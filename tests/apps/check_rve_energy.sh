#!/bin/bash
# femxdem-rve with Output/Energy balance = true (docs/energy_balance.md): a
# CTT to 1 % on the 150-sphere bonded sample of the coupling.make_sample
# fixture. Every row carries the
# ten energy columns, finite; at the end the boundary work is positive,
# every dissipation term but FIRE's is positive, and the imbalance is at most
# (row 0, before the first step, holds nan in them)
# 1 % of the work (measured 2026-12-17: about 1e-6 of it).
#   check_rve_energy.sh femxdem-rve sample.h5
set -euo pipefail
rve=$1
sample=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/ctt.prm" <<PRM
subsection Sample
  set Source     = hdf5
  set Input file = $sample
end
subsection Element test
  set Type               = ctt
  set Confining pressure = 50e3
  set Axial strain rate  = 50
  set Final axial strain = 0.01
  set Output interval    = 2000
end
subsection Output
  set Directory      = $work/out
  set Test mode      = true
  set Energy balance = true
end
PRM
"$rve" "$work/ctt.prm" > "$work/log.txt"
awk -F'\t' '
  /^#/ { next }
  !header { header = 1; for (i = 1; i <= NF; i++) { name = $i; sub(/ \(.*$/, "", name); col[name] = i }; next }
  $1 == 0 {
    # Row 0, before the first step: the energy columns are nan.
    if ($(col["energy_imbalance"]) != "nan") { print "row 0: energy_imbalance = " $(col["energy_imbalance"]) ", not nan"; exit 1 }
    next
  }
  {
    rows++
    for (i = 1; i <= NF; i++)
      if ($i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) { print "row " rows ": column " i " = " $i " is not finite"; bad = 1 }
    last = $0
  }
  END {
    n = split("boundary_work stored_energy kinetic_energy dissipated_sliding dissipated_rolling dissipated_twisting dissipated_damping dissipated_bond_breakage dissipated_fire energy_imbalance", names, " ")
    for (k = 1; k <= n; k++)
      if (!(names[k] in col)) { print "no column " names[k]; exit 1 }
    if (bad || rows < 5) { print "bad rows (" rows ")"; exit 1 }
    split(last, v, "\t")
    w = v[col["boundary_work"]]; imb = v[col["energy_imbalance"]]
    for (k = 4; k <= 8; k++)
      if (v[col[names[k]]] <= 0) { print names[k] " = " v[col[names[k]]] " is not positive"; exit 1 }
    if (v[col["dissipated_fire"]] != 0) { print "FIRE work without FIRE"; exit 1 }
    a = imb < 0 ? -imb : imb
    printf "boundary work %g J, imbalance %g J (%g of it), %d rows\n", w, imb, a / w, rows
    if (!(w > 0) || a > 0.01 * w) { print "energy does not balance"; exit 1 }
    print "ENERGY_BALANCED"
  }' "$work/out/series.tsv"

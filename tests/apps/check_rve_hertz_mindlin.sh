#!/usr/bin/env bash
# check_rve_hertz_mindlin.sh <femxdem-rve>: the Hertz-Mindlin law chosen in
# the .prm (Contact model/Contact law = hertz mindlin, docs/model.md §1.10)
# runs a CTT on an unbonded 150-particle sample (K0 to 60 kPa) to 1 % (the deviator rises,
# the sample has no bond); with Install bonds = true, Energy balance = true
# or an unknown law name the run is refused, naming the cause, before any
# series is written.
set -euo pipefail
rve=$1
work=$(mktemp -d hertz_mindlin.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
write() { # name, extra Contact model line, Install bonds, Energy balance
  cat > "$1.prm" <<PRM
subsection Contact model
  set Contact law = $2
end
subsection Sample
  set Number of particles  = 150
  set Seed                 = 1
  set Preparation pressure = 50000
  set Initial solid fraction = 0.3
  set K0 vertical stress   = 60000
  set Install bonds        = $3
end
subsection Element test
  set Type               = ctt
  set Confining pressure = 50e3
  set Final axial strain = 0.01
  set Output interval    = 2000
end
subsection Output
  set Directory      = $1
  set Test mode      = true
  set Energy balance = $4
end
PRM
}
write hm "hertz mindlin" false false
"$rve" hm.prm > hm.log
cat hm.log
grep -q "^sample: 150 particles.*, 0 bonds after" hm.log
grep -q "^stage 2 (ctt shearing): strain reached" hm.log
# The deviator at 1 % axial strain: positive and of the order of p.
q=$(sed -n 's/^stage 2 .* q = \([-0-9.e+]*\) Pa.*/\1/p' hm.log)
/usr/bin/python3 -c "import sys; q = float('$q'); sys.exit(0 if 5e3 < q < 2e5 else 1)" ||
  { echo "hertz mindlin CTT: q = $q Pa at 1 % is not between 5 and 200 kPa"; exit 1; }
[ -s hm/series.tsv ]

refused() { # name, expected message
  if "$rve" "$1.prm" > "$1.log" 2>&1; then echo "$1: not refused"; exit 1; fi
  grep -q "$2" "$1.log" || { echo "$1: message lacks '$2':"; cat "$1.log"; exit 1; }
  [ ! -e "$1/series.tsv" ] || { echo "$1: wrote a series"; exit 1; }
}
write bonds "hertz mindlin" true false
refused bonds "contact law 'hertz mindlin' has no bonds"
write energy "hertz mindlin" false true
refused energy "energy tracking is not available for the contact law 'hertz mindlin'"
write unknown "hertz" false false
refused unknown "Contact law"
echo HERTZ_MINDLIN_OK

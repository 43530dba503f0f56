#!/usr/bin/env bash
# check_rve_unload_reload.sh <femxdem-rve>: the unload-reload entries of the
# Element test are read (they were declared and documented but ignored: an
# isotropic test with Unload fraction = 0.5 ran one stage). An isotropic
# test to 50 and 100 kPa unloads to half and reloads after each level (six
# stages); a CTT with Unload-reload strains = 0.002 unloads q to half once
# and reloads (four stages).
set -euo pipefail
rve=$1
work=$(mktemp -d unload_reload.XXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
write() { # name, Element test lines
  printf 'subsection Sample\n  set Number of particles = 60\nend\nsubsection Element test\n%b\nend\nsubsection Output\n  set Directory = %s\n  set Test mode = true\nend\n' "$2" "$1" > "$1.prm"
}
write iso '  set Type = isotropic\n  set Stress levels = 50e3, 100e3\n  set Unload fraction = 0.5'
write ctt '  set Type = ctt\n  set Final axial strain = 0.004\n  set Unload-reload strains = 0.002\n  set Unload fraction = 0.5'
"$rve" iso.prm > iso.log
"$rve" ctt.prm > ctt.log
cat iso.log ctt.log
grep -q "^stage 5 (isotropic 100000 Pa unload): equilibrium.*p = 4[89][0-9]*\.[0-9]* Pa\|^stage 5 (isotropic 100000 Pa unload): equilibrium.*p = 5[01][0-9][0-9][0-9]" iso.log
[ "$(grep -c '^stage ' iso.log)" = 6 ] || { echo "isotropic: not 6 stages"; exit 1; }
grep -q "^stage 3 (ctt shearing unload): stress reached" ctt.log
grep -q "^stage 4 (ctt shearing (reload)): strain reached" ctt.log
[ "$(grep -c '^stage ' ctt.log)" = 4 ] || { echo "ctt: not 4 stages"; exit 1; }
echo UNLOAD_RELOAD_OK

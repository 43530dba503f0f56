#!/usr/bin/env bash
# Every model tag the code cites resolves inside the repository: each
# "spec X" / bare tag (K1, P4, B10, F6, C5, V3, N4, PC4, MC1, T1, M4, HM3, ...),
# each "spec 2.5"-style section and each AMBIG-n cited in dem/, coupling/,
# fem/ and apps/ is defined in docs/model.md (as **TAG** or a "§X.Y"
# heading). With --self-test, also checks that a made-up tag is caught.
set -u
root=${1:?usage: check_model_tags.sh <repo root> [--self-test]}
model="$root/docs/model.md"
[[ -f $model ]] || { echo "missing $model"; exit 1; }
sources=("$root/dem" "$root/coupling" "$root/fem" "$root/apps")
extra=${2:-}
cited() {
  grep -rhoE --include='*.h' --include='*.cc' "$@" "${sources[@]}" 2>/dev/null
}
status=0
missing=" "
tags=$( {
  cited '\bspec (PC|MC|[KPVBFCNTM])[0-9]{1,2}\b' | sed 's/^spec //'
  cited '\b(PC|MC|[KPVBFCNT])[0-9]{1,2}\b' | grep -vE '^K0$'
  cited '\(M[1-7]\)' | tr -d '()'
  cited '\bHM[0-9]\b'
  cited '\bAMBIG-[0-9]+\b'
  [[ $extra == --self-test ]] && echo "ZZ99" && echo "AMBIG-99"
} | sort -u)
n=0
for t in $tags; do
  n=$((n + 1))
  if ! grep -q "\*\*$t\*\*" "$model"; then
    echo "tag $t is cited in the code but not defined in docs/model.md"
    missing+="$t "
    status=1
  fi
done
sections=$( {
  cited '\bspec (§|section )?[0-9]+(\.[0-9]+)?\b' | grep -oE '[0-9]+(\.[0-9]+)?$'
  [[ $extra == --self-test ]] && echo "9.9"
} | sort -u)
for s in $sections; do
  n=$((n + 1))
  if ! grep -qE "^#+ §${s//./\\.}( |$)" "$model"; then
    echo "section §$s is cited in the code but has no heading in docs/model.md"
    missing+="$s "
    status=1
  fi
done
# Extraction that finds (almost) nothing means the sources moved or a
# pattern broke: fail rather than pass on nothing (60 tags in 2026-12).
if (( n < 30 )); then
  echo "only $n cited tags and sections found: the extraction is broken"
  exit 1
fi
if [[ $extra == --self-test ]]; then
  # Each of the made-up tag, AMBIG-99 and §9.9 must have been reported.
  [[ $status -ne 0 && $missing == *" ZZ99 "* && $missing == *" AMBIG-99 "* &&
     $missing == *" 9.9 "* ]] && { echo "self-test: each made-up tag caught"; exit 0; }
  echo "self-test: made-up tags NOT all caught (reported:$missing)"; exit 1
fi
[[ $status -eq 0 ]] && echo "all $n cited model tags and sections resolve in docs/model.md"
exit $status

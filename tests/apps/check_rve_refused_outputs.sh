#!/bin/bash
# check_rve_refused_outputs.sh <femxdem-rve> <case.prm> <message regex>:
# femxdem-rve refuses the case (exit 1, the message on its output) and
# leaves no half-written result behind: no series.tsv, no NAME.part
# temporary file, and no nan or inf in any file it did write (issue 14:
# "above the critical time step ... never NaN written to a file").
set -uo pipefail
rve=$1 prm=$2 regex=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$rve" --output "$work/out" "$prm" > "$work/log.txt" 2>&1
rc=$?
cat "$work/log.txt"
[[ $rc == 1 ]] || { echo "exit code $rc, not 1"; exit 1; }
grep -Eq "$regex" "$work/log.txt" || { echo "no message matching '$regex'"; exit 1; }
if [[ -d $work/out ]]; then
  found=$(find "$work/out" -name series.tsv -o -name '*.part')
  [[ -z $found ]] || { echo "left behind: $found"; exit 1; }
  while IFS= read -r -d '' f; do
    if grep -Eiq '(^|[[:space:]])[-+]?(nan|inf)([[:space:]]|$)' "$f"; then
      echo "$f holds nan or inf"; exit 1
    fi
  done < <(find "$work/out" -type f -print0)
fi
echo "REFUSED_CLEANLY"

#!/usr/bin/env bash
# app.print_parameters_keeps_files: `--print-parameters case.prm` with an
# existing case.prm is refused by femxdem-rve and femxdem-bvp (non-zero exit,
# the file named), and the file is left byte for byte as it was.
#   check_print_parameters_keeps_files.sh <femxdem-rve> <femxdem-bvp>
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for app in "$@"; do
  printf 'subsection Sample\n  set Seed = 3\nend\n' > "$work/case.prm"
  cp "$work/case.prm" "$work/before.prm"
  if "$app" --print-parameters "$work/case.prm" 2> "$work/err.txt"; then
    echo "$(basename "$app") overwrote an existing file"; exit 1
  fi
  grep -q "case.prm' exists" "$work/err.txt" ||
    { echo "$(basename "$app") did not name the file:"; cat "$work/err.txt"; exit 1; }
  cmp -s "$work/case.prm" "$work/before.prm" ||
    { echo "$(basename "$app") changed the file"; exit 1; }
  # A new file is still written.
  "$app" --print-parameters "$work/new.prm"
  grep -q "^subsection" "$work/new.prm"
  rm "$work/new.prm"
done
echo KEPT_OK

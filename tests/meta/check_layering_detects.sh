#!/usr/bin/env bash
# The layering check must fail on each kind of violation: a fake repository
# with one violation at a time (and a clean one that must pass).
set -u
check=${1:?usage: check_layering_detects.sh <check_layering.sh>}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
make_tree() {
  rm -rf "$work/repo"
  mkdir -p "$work/repo/dem/laws" "$work/repo/fem" "$work/repo/coupling"
  printf '#pragma once\nnamespace femxdem::dem\n{\n  struct PeriodicRve\n  {\n  };\n}\n' > "$work/repo/dem/rve.h"
  printf '#include "dem/rve.h"\n#include "laws/law.h"\n#include <Eigen/Core>\n' > "$work/repo/dem/rve.cc"
  printf '#pragma once\n' > "$work/repo/dem/laws/law.h"
  printf '#pragma once\nnamespace femxdem::fem { struct Solver {}; }\n' > "$work/repo/fem/solver.h"
  printf '#include "fem/solver.h"\n#include <deal.II/base/point.h>\n' > "$work/repo/fem/solver.cc"
  printf '#include "dem/rve.h"\n#include "fem/solver.h"\n' > "$work/repo/coupling/point.cc"
}
status=0
make_tree
if ! bash "$check" "$work/repo" > "$work/out" 2>&1; then
  echo "FAIL: the clean tree was refused:"; cat "$work/out"; status=1
fi
expect_refusal() {
  local what=$1 file=$2 text=$3
  make_tree
  printf '%s\n' "$text" >> "$work/repo/$file"
  if bash "$check" "$work/repo" > "$work/out" 2>&1; then
    echo "FAIL: not caught: $what"; status=1
  else
    echo "caught: $what: $(grep -m1 violation "$work/out")"
  fi
}
expect_refusal "dem/ includes fem/" dem/rve.cc '#include "fem/solver.h"'
expect_refusal "dem/ includes ../fem/ (relative)" dem/rve.cc '#include "../fem/solver.h"'
expect_refusal "dem/laws/ includes ../../coupling/" dem/laws/law.h '#include "../../coupling/point.h"'
expect_refusal "dem/ includes deal.II" dem/rve.cc '#include <deal.II/base/point.h>'
expect_refusal "dem/ includes mpi.h" dem/rve.cc '#include <mpi.h>'
expect_refusal "fem/ includes dem/" fem/solver.cc '#include "dem/rve.h"'
expect_refusal "fem/ includes ../dem/ (relative)" fem/solver.cc '#include "../dem/rve.h"'
expect_refusal "fem/ names a DEM type" fem/solver.cc 'void f(const PeriodicRve &);'
expect_refusal "fem/ names dem::" fem/solver.cc 'using femxdem::dem::Foo;'
# An include on a last line without a newline.
make_tree
printf '#include "fem/solver.h"' >> "$work/repo/dem/rve.cc"
if bash "$check" "$work/repo" > "$work/out" 2>&1; then
  echo "FAIL: not caught: an include on a last line without newline"; status=1
else
  echo "caught: an include on a last line without newline"
fi
[[ $status -eq 0 ]] && echo "layering check catches every kind"
exit $status

#!/usr/bin/env bash
# check_law_plugin.sh <repo root> <work dir> <C++ compiler>: a third contact
# law is its two files. Copies dem/ and cmake/ into <work dir>, adds the
# made-up law of law_plugin/toy_kernel.h and law_plugin/toy.h to the copy's
# dem/laws/ (checked: the copy differs from dem/ by those two files only),
# builds the engine with it and runs law_plugin/toy_law_check.cc, which finds
# the law registered everywhere and its kernel run by the engine, on one,
# two and four lanes. Prints LAW_PLUGIN_OK. About a minute on 2 cores.
set -u
root=${1:?usage: check_law_plugin.sh <repo root> <work dir> <C++ compiler>}
work=${2:?usage: check_law_plugin.sh <repo root> <work dir> <C++ compiler>}
cxx=${3:?usage: check_law_plugin.sh <repo root> <work dir> <C++ compiler>}
here=$(cd "$(dirname "$0")" && pwd)
fail() {
  echo "FAIL: $*"
  exit 1
}
rm -rf "$work"
mkdir -p "$work/src"
cp -r "$root/dem" "$root/cmake" "$work/src/"
cp "$here/law_plugin/toy_kernel.h" "$here/law_plugin/toy.h" "$work/src/dem/laws/"
cp "$here/law_plugin/CMakeLists.txt" "$here/law_plugin/toy_law_check.cc" "$work/src/"
added=$(diff -rq "$root/dem" "$work/src/dem")
expected="Only in $work/src/dem/laws: toy.h
Only in $work/src/dem/laws: toy_kernel.h"
[[ "$added" == "$expected" ]] || fail "the copy of dem/ differs by more than the two files: $added"
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" > "$work/configure.log" 2>&1 ||
  { tail -30 "$work/configure.log"; fail "configure"; }
grep -q 'X(2, toy, ToyInteraction, without_bonds)' "$work/build/generated/dem/laws/law_registry.h" ||
  fail "the toy law is not in the generated registry"
cmake --build "$work/build" --target toy_law_check -j 2 > "$work/build.log" 2>&1 ||
  { grep -E "error|Error" "$work/build.log" | head -30; fail "build"; }
"$work/build/toy_law_check" || fail "toy_law_check"

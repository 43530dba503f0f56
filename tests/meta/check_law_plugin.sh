#!/usr/bin/env bash
# check_law_plugin.sh <repo root> <work dir> <C++ compiler> [<cmake>]: a third
# contact law is its two files.
# 1. Copies dem/ and cmake/ into <work dir> and configures the engine there
#    (two laws).
# 2. Adds the made-up law of law_plugin/toy_kernel.h and law_plugin/toy.h to
#    the copy's dem/laws/ (checked: the copy then differs from dem/ by those
#    two files only) and builds without configuring by hand: the build must
#    notice the new kernel header, reconfigure and register the law.
# 3. Runs law_plugin/toy_law_check.cc, which finds the law registered
#    everywhere, its kernel and its own pair history run by the engine (one,
#    two and four lanes; the HDF5 file and the byte image), and runs
#    check_avx_confined.sh on the copy's library (a law's header must not
#    make the AVX2 unit emit code that baseline code shares).
# Prints LAW_PLUGIN_OK. About a minute on 2 cores (it compiles dem/).
set -u
root=${1:?usage: check_law_plugin.sh <repo root> <work dir> <C++ compiler> [<cmake>]}
work=${2:?usage: check_law_plugin.sh <repo root> <work dir> <C++ compiler> [<cmake>]}
cxx=${3:?usage: check_law_plugin.sh <repo root> <work dir> <C++ compiler> [<cmake>]}
cmake=${4:-cmake}
here=$(cd "$(dirname "$0")" && pwd)
fail() {
  echo "FAIL: $*"
  exit 1
}
rm -rf "$work"
mkdir -p "$work/src"
cp -r "$root/dem" "$root/cmake" "$work/src/"
cp "$here/law_plugin/CMakeLists.txt" "$here/law_plugin/toy_law_check.cc" "$work/src/"
"$cmake" -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" > "$work/configure.log" 2>&1 ||
  { tail -30 "$work/configure.log"; fail "configure"; }
grep -q 'toy' "$work/build/generated/dem/laws/law_registry.h" &&
  fail "the toy law is registered before its files are added"

cp "$here/law_plugin/toy_kernel.h" "$here/law_plugin/toy.h" "$work/src/dem/laws/"
added=$(diff -rq "$root/dem" "$work/src/dem")
expected="Only in $work/src/dem/laws: toy.h
Only in $work/src/dem/laws: toy_kernel.h"
[[ "$added" == "$expected" ]] || fail "the copy of dem/ differs by more than the two files: $added"
"$cmake" --build "$work/build" --target toy_law_check -j 2 > "$work/build.log" 2>&1 ||
  { grep -E "error|Error" "$work/build.log" | head -30; fail "build"; }
grep -q 'X(2, toy, ToyInteraction, without_bonds)' "$work/build/generated/dem/laws/law_registry.h" ||
  fail "the build did not reconfigure for the new kernel header: the toy law is not in the generated registry"

(cd "$work" && "$work/build/toy_law_check") || fail "toy_law_check"
bash "$here/check_avx_confined.sh" "$work/build/dem/libfemxdem_dem.a" ||
  fail "check_avx_confined.sh on the library with the toy law"
echo LAW_PLUGIN_OK

#!/usr/bin/env bash
# check_law_registry.sh <repo root> <C++ compiler> [<cmake>]: the contact-law registry
# (cmake/contact_law_registry.cmake, dem/laws/law_registration.h) made from
# the laws' registration lines:
# - on dem/laws it lists the two laws in the order of their ids;
# - a third law added as two files (its kernel header with its line, its
#   traits header) appears in every generated file, with nothing else edited,
#   in the order of its id (its file sorts first);
# - a rerun with nothing changed rewrites no file;
# - each bad registration (no line, two lines, a repeated or missing id, a
#   name that is not its file's, no traits header, a bad bonds word) stops
#   the build's configuration with a message naming the file;
# - the line's C++ form refuses a bonds word that the policy's has_bonds
#   contradicts, and the compiler refuses a line that the build read but did
#   not compile (in a comment or an #if 0), which the build cannot tell.
# Prints LAW_REGISTRY_OK.
set -u
root=${1:?usage: check_law_registry.sh <repo root> <C++ compiler> [<cmake>]}
cxx=${2:?usage: check_law_registry.sh <repo root> <C++ compiler> [<cmake>]}
cmake=${3:-cmake}
script=$root/cmake/contact_law_registry.cmake
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}

generate() { # generate <law dir> <out dir>: exit status of the script
  "$cmake" -DLAW_DIR="$1" -DOUT_DIR="$2" -P "$script" > "$2.log" 2>&1
}

# 1. The repository's laws.
generate "$root/dem/laws" "$work/real" || { cat "$work/real.log"; fail "the repository's laws"; }
registry=$work/real/dem/laws/law_registry.h
grep -q 'X(0, bonded_rolling_twisting, LinearSpringInteraction, with_bonds)' "$registry" ||
  fail "law 0 missing: $(cat "$registry")"
grep -q 'X(1, hertz_mindlin, HertzMindlinInteraction, without_bonds)' "$registry" ||
  fail "law 1 missing: $(cat "$registry")"
grep -q '^#define FEMXDEM_CONTACT_LAW_POLICIES lanes::LinearSpringInteraction, lanes::HertzMindlinInteraction$' "$registry" ||
  fail "policies not in id order: $(cat "$registry")"
[[ "$(grep -c '#include' "$work/real/dem/laws/law_kernels.h")" == 2 ]] || fail "kernel includes"
grep -q '#include "dem/laws/hertz_mindlin.h"' "$work/real/dem/laws/law_traits.h" || fail "traits includes"

# 2. A third law: two new files, nothing else edited.
laws=$work/laws
mkdir "$laws"
cp "$root"/dem/laws/*.h "$laws/"
cat > "$laws/a_toy_kernel.h" << 'EOF'
namespace femxdem::dem::lanes
{
  struct ToyInteraction
  {
    static constexpr bool has_bonds = false;
  };
  FEMXDEM_CONTACT_LAW(2,
                      a_toy,
                      ToyInteraction,
                      without_bonds)
}
EOF
echo '// traits' > "$laws/a_toy.h"
generate "$laws" "$work/a_toy" || { cat "$work/a_toy.log"; fail "a third law"; }
grep -q 'X(2, a_toy, ToyInteraction, without_bonds)' "$work/a_toy/dem/laws/law_registry.h" ||
  fail "the third law (its line broken over lines) is not listed"
grep -q 'lanes::HertzMindlinInteraction, lanes::ToyInteraction$' "$work/a_toy/dem/laws/law_registry.h" ||
  fail "the third law is not last among the policies"
grep -q '#include "dem/laws/a_toy_kernel.h"' "$work/a_toy/dem/laws/law_kernels.h" || fail "a_toy kernel include"
grep -q '#include "dem/laws/a_toy.h"' "$work/a_toy/dem/laws/law_traits.h" || fail "a_toy traits include"

# 3. A rerun with nothing changed rewrites nothing.
touch -d '2000-01-01' "$work"/a_toy/dem/laws/*.h
generate "$laws" "$work/a_toy" || fail "rerun"
for f in "$work"/a_toy/dem/laws/*.h; do
  [[ $(stat -c %Y "$f") == $(date -d '2000-01-01' +%s) ]] || fail "rerun rewrote $(basename "$f")"
done

# 4. Bad registrations: each refused, naming the file.
refused() { # refused <what> <file the message must name>
  if generate "$laws" "$work/bad"; then
    fail "$1: accepted"
  fi
  # CMake wraps its messages: join the lines before matching.
  tr -s '\n ' '  ' < "$work/bad.log" > "$work/bad.txt"
  grep -q "$2" "$work/bad.txt" || fail "$1: the message does not name $2: $(cat "$work/bad.log")"
  grep -q "contact-law registry" "$work/bad.txt" || fail "$1: $(cat "$work/bad.log")"
}
set_toy() { # set_toy <registration text>
  printf 'struct ToyInteraction {};\n%s\n' "$1" > "$laws/a_toy_kernel.h"
}
set_toy 'FEMXDEM_CONTACT_LAW(1, a_toy, ToyInteraction, without_bonds)'
refused "a repeated id" "a_toy_kernel.h"
grep -q "id 1 is registered twice" "$work/bad.txt" || fail "repeated id: $(cat "$work/bad.log")"
set_toy 'FEMXDEM_CONTACT_LAW(3, a_toy, ToyInteraction, without_bonds)'
refused "a missing id" "no law has id 2"
grep -q "id 3: .*a_toy_kernel.h" "$work/bad.txt" || fail "the missing-id message does not list the files: $(cat "$work/bad.log")"
set_toy '// no registration'
refused "no line" "a_toy_kernel.h has 0 lines"
set_toy "$(printf 'FEMXDEM_CONTACT_LAW(2, a_toy, ToyInteraction, without_bonds)\nFEMXDEM_CONTACT_LAW(3, a_toy, ToyInteraction, without_bonds)')"
refused "two lines" "a_toy_kernel.h has 2 lines"
set_toy 'FEMXDEM_CONTACT_LAW(2, other, ToyInteraction, without_bonds)'
refused "a name that is not the file's" "a_toy_kernel.h registers the law 'other'"
set_toy 'FEMXDEM_CONTACT_LAW(2, a_toy, ToyInteraction, no_bonds)'
refused "a bad bonds word" "a_toy_kernel.h"
set_toy 'FEMXDEM_CONTACT_LAW(two, a_toy, ToyInteraction, without_bonds)'
refused "an id that is not a number" "a_toy_kernel.h"
set_toy 'FEMXDEM_CONTACT_LAW(02, a_toy, ToyInteraction, without_bonds)'
refused "an id with a leading zero" "a_toy_kernel.h"
set_toy 'FEMXDEM_CONTACT_LAW(2, a_toy, ToyInteraction, without_bonds)'
rm "$laws/a_toy.h"
refused "no traits header" "no traits header .*a_toy.h"

# 5. The C++ line checks has_bonds, and the compiler confirms each line the
#    build read (a line in a comment or an #if 0 is read, not compiled).
compiles() { # compiles <name> <source text>: ok or refused, log in $work/<name>.log
  printf '%s\n' "$2" > "$work/$1.cc"
  if "$cxx" -std=c++17 -fsyntax-only -I"$root" "$work/$1.cc" > "$work/$1.log" 2>&1; then
    echo ok
  else
    echo refused
  fi
}
for case in "false without_bonds ok" "true with_bonds ok" "false with_bonds refused" "true without_bonds refused"; do
  read -r has word expect <<< "$case"
  got=$(compiles line "#include \"dem/laws/law_registration.h\"
namespace femxdem::dem::lanes {
struct P { static constexpr bool has_bonds = $has; };
FEMXDEM_CONTACT_LAW(0, p, P, $word)
}
FEMXDEM_CONFIRM_CONTACT_LAW(0, p, P, $word)")
  [[ $got == "$expect" ]] || fail "has_bonds = $has with $word: $got ($(cat "$work/line.log"))"
  if [[ $got == refused ]]; then
    grep -q "has_bonds does not match" "$work/line.log" || fail "message: $(cat "$work/line.log")"
  fi
done
for hidden in "/* FEMXDEM_CONTACT_LAW(0, p, P, without_bonds) */" "#if 0
FEMXDEM_CONTACT_LAW(0, p, P, without_bonds)
#endif"; do
  got=$(compiles hidden "#include \"dem/laws/law_registration.h\"
namespace femxdem::dem::lanes {
struct P { static constexpr bool has_bonds = false; };
$hidden
}
FEMXDEM_CONFIRM_CONTACT_LAW(0, p, P, without_bonds)")
  [[ $got == refused ]] || fail "a line the compiler did not see was confirmed: $hidden"
  grep -q "the compiler did not see that line" "$work/hidden.log" ||
    fail "message for a hidden line: $(cat "$work/hidden.log")"
done
# ... and the CMake side reads such a line (the documented limitation the
# compiler's confirmation covers).
printf 'struct ToyInteraction {};\n#if 0\nFEMXDEM_CONTACT_LAW(2, a_toy, ToyInteraction, without_bonds)\n#endif\n' > "$laws/a_toy_kernel.h"
echo '// traits' > "$laws/a_toy.h"
generate "$laws" "$work/hidden_reg" || fail "a line in #if 0: $(cat "$work/hidden_reg.log")"
grep -q 'X(2, a_toy, ToyInteraction, without_bonds)' "$work/hidden_reg/dem/laws/law_registry.h" ||
  fail "the #if 0 line is not read (update the documented limitation)"
echo LAW_REGISTRY_OK

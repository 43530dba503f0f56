#ifndef femxdem_dem_laws_law_registration_h
#define femxdem_dem_laws_law_registration_h

/**
 * @file
 * The registration line of a contact law (dem/README.md, "Adding a contact
 * law"). A law's kernel header dem/laws/<name>_kernel.h ends with one line
 *
 *   FEMXDEM_CONTACT_LAW(<id>, <name>, <InteractionPolicy>, with_bonds)
 *
 * (or without_bonds), at the start of a line, inside namespace
 * femxdem::dem::lanes after the policy's definition. The build reads these
 * lines (cmake/contact_law_registry.cmake) and makes from them the enum
 * ContactLaw (contact_parameters.h: ContactLaw::<name> = <id>), the list
 * ContactLawKernels (law_list.h), the includes of every law's kernel and
 * traits header and the AVX2 instantiations (contact_lanes_avx2.cc); nothing
 * else names the law. Ids run 0, 1, 2, ... without a gap (they index the
 * list and the engine's feature table); files store a law by its name
 * (LawTraits::name), so ids may be renumbered, names must not change.
 *
 * The build reads the line as text: it does not see comments around it or
 * #if/#ifdef, so a line inside them is still registered. The compiler
 * therefore confirms every line the build read: the line, compiled, defines
 * RegisteredLaw<id>; law_list.h checks (FEMXDEM_CONFIRM_CONTACT_LAW) that
 * every law of the generated registry has it, naming the line that was read
 * but not compiled. In C++ the line also checks that the policy's has_bonds
 * says what the line says (the bonded kernels are made only for laws with
 * bonds).
 *
 * Plain data only: the AVX2 unit includes it.
 */

#include <type_traits>

namespace femxdem::dem::lanes
{
  /** The policy of law @p id, defined by its compiled registration line
   *  (void: no line with this id was compiled). */
  template <int id>
  struct RegisteredLaw
  {
    using type = void;
  };
} // namespace femxdem::dem::lanes

#define FEMXDEM_LAW_HAS_BONDS_with_bonds true
#define FEMXDEM_LAW_HAS_BONDS_without_bonds false

#define FEMXDEM_CONTACT_LAW(id, name, Interaction, bonds)                \
  static_assert(Interaction::has_bonds == FEMXDEM_LAW_HAS_BONDS_##bonds, \
                #Interaction "::has_bonds does not match '" #bonds       \
                             "' in its FEMXDEM_CONTACT_LAW line");       \
  template <>                                                            \
  struct RegisteredLaw<id>                                               \
  {                                                                      \
    using type = Interaction;                                            \
  };

/** For X(id, name, Interaction, bonds) of the generated registry: the
 *  compiler saw that law's registration line. */
#define FEMXDEM_CONFIRM_CONTACT_LAW(id, name, Interaction, bonds)           \
  static_assert(                                                            \
    std::is_same_v<typename ::femxdem::dem::lanes::RegisteredLaw<id>::type, \
                   ::femxdem::dem::lanes::Interaction>,                     \
    "the build registered FEMXDEM_CONTACT_LAW(" #id ", " #name              \
    ", " #Interaction ", " #bonds ") from dem/laws/" #name                  \
    "_kernel.h, but the compiler did not see that line: is it inside a "    \
    "comment or an #if? (dem/README.md, 'Adding a contact law')");

#endif

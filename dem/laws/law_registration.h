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
 * else names the law. Ids run 0, 1, 2, ... (checkpoints store them).
 *
 * In C++ the line checks that the policy's has_bonds says what the line
 * says (the bonded kernels are made only for laws with bonds).
 *
 * Plain data only: the AVX2 unit includes it.
 */

#define FEMXDEM_LAW_HAS_BONDS_with_bonds true
#define FEMXDEM_LAW_HAS_BONDS_without_bonds false

#define FEMXDEM_CONTACT_LAW(id, name, Interaction, bonds)                \
  static_assert(Interaction::has_bonds == FEMXDEM_LAW_HAS_BONDS_##bonds, \
                #Interaction "::has_bonds does not match '" #bonds       \
                             "' in its FEMXDEM_CONTACT_LAW line");

#endif

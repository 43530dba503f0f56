#ifndef femxdem_dem_laws_law_list_h
#define femxdem_dem_laws_law_list_h

/**
 * @file
 * The registry of contact laws: ContactLawKernels lists every law's
 * interaction policy (its per-step update on W contacts at a time), in the
 * order of the enum ContactLaw. Both are made by the build from the one
 * registration line in each law's kernel header (law_registration.h,
 * cmake/contact_law_registry.cmake). What the engine does per law is
 * generated from this list or checked against it at compile time
 * (dem/README.md, "Adding a contact law"):
 * - PeriodicRve's feature dispatch (rve.cc: law index x 8 + bonds, rolling,
 *   adhesion) and its four-lane AVX2 kernels (contact_lanes_avx2.cc, whose
 *   explicit instantiations are made from the same registration lines);
 * - the law's name, per-pair constants and stiffnesses at an overlap
 *   (LawTraits, specialised in the law's own header; contact_law.h).
 *
 * An interaction policy (lanes::LinearSpringInteraction,
 * lanes::HertzMindlinInteraction) provides
 * - static constexpr bool has_bonds: whether the law has cementation bonds
 *   (the bonded kernels are instantiated only for such laws);
 * - static constexpr bool overlap_dependent, stiffness_scale(overlap);
 * - template <int W, bool Rolling, bool Adhesion, bool Energy>
 *   static ParticleOutcome<W> interact(parameters, constants, kinematics,
 *   old).
 *
 * Plain data only (no Eigen, no non-template inline function): the AVX2
 * unit includes it (lanes.h).
 */

#include "dem/laws/law_kernels.h"
#include "dem/laws/law_registration.h"
#include "dem/laws/law_registry.h"

#include <cstddef>

namespace femxdem::dem
{
  /** A list of interaction policies. */
  template <class... Interactions>
  struct InteractionList
  {
    static constexpr int size = sizeof...(Interactions);
  };

  /** Every contact law, in the order of ContactLaw (checked in
   *  contact_law.h): made by the build from the laws' registration lines
   *  (law_registration.h; law_registry.h is generated). */
  using ContactLawKernels = InteractionList<FEMXDEM_CONTACT_LAW_POLICIES>;

  // Every law the build read is one the compiler saw (law_registration.h).
  FEMXDEM_CONTACT_LAWS(FEMXDEM_CONFIRM_CONTACT_LAW)

  /** The number of contact laws. */
  constexpr int n_contact_laws = ContactLawKernels::size;

  namespace internal
  {
    template <int Index, class List>
    struct ListElement;

    template <class First, class... Rest>
    struct ListElement<0, InteractionList<First, Rest...>>
    {
      using type = First;
    };

    template <int Index, class First, class... Rest>
    struct ListElement<Index, InteractionList<First, Rest...>>
      : ListElement<Index - 1, InteractionList<Rest...>>
    {};

  } // namespace internal

  /** The interaction policy of law number @p Index (0 .. n_contact_laws - 1).
   */
  template <int Index>
  using ContactLawKernel =
    typename internal::ListElement<Index, ContactLawKernels>::type;

  /** A law's name, per-pair constants and stiffnesses, specialised in its
   *  header for its interaction policy (bonded_rolling_twisting.h,
   *  hertz_mindlin.h):
   *  - static constexpr ContactLaw id; static constexpr const char *name
   *    (its .prm and HDF5 name); static constexpr const char *description
   *    (what it is, for the .prm help);
   *  - static constexpr bool tracks_energy: whether its kernel computes the
   *    energy terms (docs/energy_balance.md);
   *  - static PairStiffness constants(parameters, radius_1, radius_2): the
   *    per-pair constants made when a pair enters the neighbour list;
   *  - static PairStiffness at_overlap(constants, overlap): the
   *    stiffnesses at an overlap [m] (the critical time step, the servo,
   *    the network tangent). */
  template <class Interaction>
  struct LawTraits;

  namespace lanes
  {
    /** compute_group<4, ...> for law @p Interaction with the features
     *  @p Bonds, @p Rolling, @p Adhesion, compiled for AVX2
     *  (contact_lanes_avx2.cc, instantiated there for every law of
     *  ContactLawKernels); call it only where avx2_available(). */
    template <class Interaction, bool Bonds, bool Rolling, bool Adhesion>
    void
    compute_group_avx2(const ContactParameters &parameters,
                       const BlockView         &v,
                       std::size_t              t,
                       ContactResults          &results) noexcept;

    /** Whether this build has the AVX2 kernel and the processor runs it. */
    bool
    avx2_available();
  } // namespace lanes
} // namespace femxdem::dem

#endif

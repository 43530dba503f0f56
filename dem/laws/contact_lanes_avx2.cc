// The four-lane (AVX2) kernels of lanes::compute_group, for every contact
// law of the registry (law_list.h) and feature set. This file is compiled
// with -mavx2 (and without -mfma, so that nothing is contracted); it
// includes only the plain-data kernel headers, so it emits no inline
// function that baseline translation units also emit (meta.avx_confined:
// every function it defines is named compute_group...). PeriodicRve calls
// it only when lanes::avx2_available().
#include "dem/laws/law_list.h"

#include <type_traits>

namespace femxdem::dem::lanes
{
  template <class Interaction, bool Bonds, bool Rolling, bool Adhesion>
  void
  compute_group_avx2(const ContactParameters &parameters,
                     const BlockView         &v,
                     const std::size_t        t,
                     ContactResults          &results) noexcept
  {
    compute_group<4, Interaction, Bonds, Rolling, Adhesion>(parameters,
                                                            v,
                                                            t,
                                                            results);
  }

  // Explicit instantiations, every feature set of every law (PeriodicRve
  // calls them directly), with bonds only for a law that has them (more
  // code here would make the compiler emit helpers out of line, which
  // meta.avx_confined refuses).
#define FEMXDEM_INSTANTIATE(I, B, R, A)                                   \
  template void compute_group_avx2<I, B, R, A>(const ContactParameters &, \
                                               const BlockView &,         \
                                               std::size_t,               \
                                               ContactResults &) noexcept;
#define FEMXDEM_INSTANTIATE_FEATURES(I)       \
  FEMXDEM_INSTANTIATE(I, false, false, false) \
  FEMXDEM_INSTANTIATE(I, false, false, true)  \
  FEMXDEM_INSTANTIATE(I, false, true, false)  \
  FEMXDEM_INSTANTIATE(I, false, true, true)
#define FEMXDEM_INSTANTIATE_WITHOUT_BONDS(I)                      \
  static_assert(!I::has_bonds,                                    \
                #I " has bonds: FEMXDEM_INSTANTIATE_WITH_BONDS"); \
  FEMXDEM_INSTANTIATE_FEATURES(I)
#define FEMXDEM_INSTANTIATE_WITH_BONDS(I)                             \
  static_assert(I::has_bonds, #I " has no bonds: ..._WITHOUT_BONDS"); \
  FEMXDEM_INSTANTIATE_FEATURES(I)                                     \
  FEMXDEM_INSTANTIATE(I, true, false, false)                          \
  FEMXDEM_INSTANTIATE(I, true, false, true)                           \
  FEMXDEM_INSTANTIATE(I, true, true, false)                           \
  FEMXDEM_INSTANTIATE(I, true, true, true)

  FEMXDEM_INSTANTIATE_WITH_BONDS(LinearSpringInteraction)
  FEMXDEM_INSTANTIATE_WITHOUT_BONDS(HertzMindlinInteraction)
#undef FEMXDEM_INSTANTIATE_WITH_BONDS
#undef FEMXDEM_INSTANTIATE_WITHOUT_BONDS
#undef FEMXDEM_INSTANTIATE_FEATURES
#undef FEMXDEM_INSTANTIATE

  // A law added to the registry is a compile error here until this list
  // names it; a law named here but not instantiated above is a link error
  // (never a silently older kernel).
  static_assert(std::is_same_v<ContactLawKernels,
                               InteractionList<LinearSpringInteraction,
                                               HertzMindlinInteraction>>,
                "instantiate every law of ContactLawKernels (law_list.h) "
                "in contact_lanes_avx2.cc");
} // namespace femxdem::dem::lanes

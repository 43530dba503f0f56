// The four-lane (AVX2) kernels of lanes::compute_group, for every contact
// law of the registry (law_list.h) and feature set. This file is compiled
// with -mavx2 (and without -mfma, so that nothing is contracted); it
// includes only the plain-data kernel headers, so it emits no inline
// function that baseline translation units also emit (meta.avx_confined:
// every function it defines is named compute_group...). PeriodicRve calls
// it only when lanes::avx2_available().
#include "dem/laws/law_list.h"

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
#define FEMXDEM_INSTANTIATE_without_bonds(I) FEMXDEM_INSTANTIATE_FEATURES(I)
#define FEMXDEM_INSTANTIATE_with_bonds(I)    \
  FEMXDEM_INSTANTIATE_FEATURES(I)            \
  FEMXDEM_INSTANTIATE(I, true, false, false) \
  FEMXDEM_INSTANTIATE(I, true, false, true)  \
  FEMXDEM_INSTANTIATE(I, true, true, false)  \
  FEMXDEM_INSTANTIATE(I, true, true, true)
  // Every law of the registry (law_registry.h, made by the build from the
  // laws' registration lines, as ContactLawKernels is), so none can be left
  // out: its has_bonds is checked against the line's bonds word where the
  // line stands (law_registration.h).
#define FEMXDEM_INSTANTIATE_LAW(id, name, Interaction, bonds) \
  FEMXDEM_INSTANTIATE_##bonds(Interaction)

  FEMXDEM_CONTACT_LAWS(FEMXDEM_INSTANTIATE_LAW)
#undef FEMXDEM_INSTANTIATE_LAW
#undef FEMXDEM_INSTANTIATE_with_bonds
#undef FEMXDEM_INSTANTIATE_without_bonds
#undef FEMXDEM_INSTANTIATE_FEATURES
#undef FEMXDEM_INSTANTIATE
} // namespace femxdem::dem::lanes

// The four-lane (AVX2) instantiations of lanes::compute_group. This file is
// compiled with -mavx2 (and without -mfma, so that nothing is contracted);
// it includes only the plain-data kernel headers, so it emits no inline
// function that baseline translation units also emit. PeriodicRve calls it
// only when lanes::avx2_available().
#include "dem/laws/bonded_rolling_twisting_kernel.h"
#include "dem/laws/hertz_mindlin_kernel.h"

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

#define FEMXDEM_INSTANTIATE(I, B, R, A)                                   \
  template void compute_group_avx2<I, B, R, A>(const ContactParameters &, \
                                               const BlockView &,         \
                                               std::size_t,               \
                                               ContactResults &) noexcept;
  FEMXDEM_INSTANTIATE(LinearSpringInteraction, false, false, false)
  FEMXDEM_INSTANTIATE(LinearSpringInteraction, false, false, true)
  FEMXDEM_INSTANTIATE(LinearSpringInteraction, false, true, false)
  FEMXDEM_INSTANTIATE(LinearSpringInteraction, false, true, true)
  FEMXDEM_INSTANTIATE(LinearSpringInteraction, true, false, false)
  FEMXDEM_INSTANTIATE(LinearSpringInteraction, true, false, true)
  FEMXDEM_INSTANTIATE(LinearSpringInteraction, true, true, false)
  FEMXDEM_INSTANTIATE(LinearSpringInteraction, true, true, true)
  // The Hertz-Mindlin law has no bonds.
  FEMXDEM_INSTANTIATE(HertzMindlinInteraction, false, false, false)
  FEMXDEM_INSTANTIATE(HertzMindlinInteraction, false, false, true)
  FEMXDEM_INSTANTIATE(HertzMindlinInteraction, false, true, false)
  FEMXDEM_INSTANTIATE(HertzMindlinInteraction, false, true, true)
#undef FEMXDEM_INSTANTIATE
} // namespace femxdem::dem::lanes

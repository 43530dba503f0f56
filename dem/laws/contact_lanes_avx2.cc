// The four-lane (AVX2) instantiations of lanes::compute_group. This file is
// compiled with -mavx2 (and without -mfma, so that nothing is contracted);
// it includes only the plain-data kernel header, so it emits no inline
// function that baseline translation units also emit. PeriodicRve calls it
// only when lanes::avx2_available().
#include "dem/laws/bonded_rolling_twisting_kernel.h"

namespace femxdem::dem::lanes
{
  template <bool Bonds, bool Rolling, bool Adhesion>
  void
  compute_group_avx2(const ContactParameters &parameters,
                     const BlockView         &v,
                     const std::size_t        t,
                     ContactResults          &results) noexcept
  {
    compute_group<4, Bonds, Rolling, Adhesion>(parameters, v, t, results);
  }

#define FEMXDEM_INSTANTIATE(B, R, A)                                   \
  template void compute_group_avx2<B, R, A>(const ContactParameters &, \
                                            const BlockView &,         \
                                            std::size_t,               \
                                            ContactResults &) noexcept;
  FEMXDEM_INSTANTIATE(false, false, false)
  FEMXDEM_INSTANTIATE(false, false, true)
  FEMXDEM_INSTANTIATE(false, true, false)
  FEMXDEM_INSTANTIATE(false, true, true)
  FEMXDEM_INSTANTIATE(true, false, false)
  FEMXDEM_INSTANTIATE(true, false, true)
  FEMXDEM_INSTANTIATE(true, true, false)
  FEMXDEM_INSTANTIATE(true, true, true)
#undef FEMXDEM_INSTANTIATE
} // namespace femxdem::dem::lanes

// The four-lane (AVX2) kernels of lanes::compute_group, one per contact law
// of the registry (law_list.h) and feature set. This file is compiled with
// -mavx2 (and without -mfma, so that nothing is contracted); it includes
// only the plain-data kernel headers, so it emits no inline function that
// baseline translation units also emit (meta.avx_confined: every function it
// defines is named compute_group...). PeriodicRve calls it only when
// lanes::avx2_available().
#include "dem/laws/law_list.h"

#include <utility>

namespace femxdem::dem::lanes
{
  /** compute_group<4, ...> for law @p Interaction with features @p Bonds,
   *  @p Rolling, @p Adhesion, compiled here for AVX2. */
  template <class Interaction, bool Bonds, bool Rolling, bool Adhesion>
  void
  compute_group_avx2_kernel(const ContactParameters &parameters,
                            const BlockView         &v,
                            const std::size_t        t,
                            ContactResults          &results) noexcept
  {
    compute_group<4, Interaction, Bonds, Rolling, Adhesion>(parameters,
                                                            v,
                                                            t,
                                                            results);
  }

  namespace
  {
    /** Entry @p K of the table: law K / 8, features K % 8 (bit 2 bonds,
     *  only for a law that has them; bit 1 rolling, bit 0 adhesion). */
    template <int K>
    constexpr GroupKernel entry =
      &compute_group_avx2_kernel<ContactLawKernel<K / 8>,
                                 (K & 4) != 0 &&
                                   ContactLawKernel<K / 8>::has_bonds,
                                 (K & 2) != 0,
                                 (K & 1) != 0>;

    struct Table
    {
      GroupKernel kernel[8 * n_contact_laws];
    };

    template <int... K>
    constexpr Table
    make_table(std::integer_sequence<int, K...>)
    {
      return Table{{entry<K>...}};
    }

    constexpr Table table =
      make_table(std::make_integer_sequence<int, 8 * n_contact_laws>());
  } // namespace

  GroupKernel
  compute_group_avx2(const int law, const int features)
  {
    return table.kernel[8 * law + features];
  }
} // namespace femxdem::dem::lanes

#ifndef femxdem_dem_laws_toy_h
#define femxdem_dem_laws_toy_h

// The traits of the made-up law of toy_kernel.h (meta.law_plugin): the
// Hertz-Mindlin constants and stiffnesses.

#include "dem/laws/hertz_mindlin.h"
#include "dem/laws/toy_kernel.h"

namespace femxdem::dem
{
  template <>
  struct LawTraits<lanes::ToyInteraction>
  {
    static constexpr ContactLaw  id            = ContactLaw::toy;
    static constexpr const char *name          = "toy";
    static constexpr const char *description   = "a made-up test law";
    static constexpr bool        tracks_energy = false;

    static PairStiffness
    constants(const ContactParameters &parameters,
              const double             radius_1,
              const double             radius_2)
    {
      return hertz_mindlin_constants(parameters, radius_1, radius_2);
    }

    static PairStiffness
    at_overlap(const PairStiffness &constants, const double overlap)
    {
      return hertz_mindlin_stiffness(constants, overlap);
    }
  };
} // namespace femxdem::dem

#endif

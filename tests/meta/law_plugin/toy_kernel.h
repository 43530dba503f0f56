#ifndef femxdem_dem_laws_toy_kernel_h
#define femxdem_dem_laws_toy_kernel_h

// A made-up third contact law for meta.law_plugin (not part of femxdem): the
// Hertz-Mindlin interaction with twice its normal force, keeping two values
// of history of its own per pair (lanes::LawHistorySize): the largest
// overlap it has seen [m] and the number of steps it has touched [-]. The test
// copies dem/ into a scratch folder, adds this file and toy.h to its laws/,
// edits nothing else, and builds the engine with it. Start a new law from these
// two files.

#include "dem/laws/hertz_mindlin_kernel.h"
#include "dem/laws/law_registration.h"

namespace femxdem::dem::lanes
{
  struct ToyInteraction
  {
    static constexpr bool has_bonds         = false;
    static constexpr bool overlap_dependent = true;
    /** Its own per-pair history: two values, named for the HDF5 files. */
    static constexpr std::size_t law_history_size     = 2;
    static constexpr const char *law_history_names[2] = {"max_overlap",
                                                         "touching_steps"};

    static double
    stiffness_scale(const double overlap)
    {
      return HertzMindlinInteraction::stiffness_scale(overlap);
    }

    template <int W, bool Rolling, bool Adhesion, bool Energy>
    static FEMXDEM_KERNEL_INLINE ParticleOutcome<W>
                                 interact(const ContactParameters &parameters,
                                          const PairConstants<W>  &constants,
                                          const Kinematics<W>     &kinematics,
                                          const ParticleState<W>  &old,
                                          const LawHistory<W, 2>  &old_law,
                                          LawHistory<W, 2>        &new_law)
    {
      ParticleOutcome<W> out =
        HertzMindlinInteraction::interact<W, Rolling, Adhesion, Energy>(
          parameters,
          constants,
          kinematics,
          old);
      out.normal_force = Ops<W>::broadcast(2.) * out.normal_force;
      using O          = Ops<W>;
      const auto touch = kinematics.overlap >= O::broadcast(0.);
      new_law.value[0] = kinematics.overlap > old_law.value[0] ?
                           kinematics.overlap :
                           old_law.value[0];
      new_law.value[1] =
        touch ? old_law.value[1] + O::broadcast(1.) : old_law.value[1];
      return out;
    }
  };

  FEMXDEM_CONTACT_LAW(2, toy, ToyInteraction, without_bonds)
} // namespace femxdem::dem::lanes

#endif

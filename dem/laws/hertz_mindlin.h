#ifndef femxdem_dem_laws_hertz_mindlin_h
#define femxdem_dem_laws_hertz_mindlin_h

/**
 * @file
 * The Hertz-Mindlin contact law with the paper's rolling and twisting
 * resistance and no bonds (docs/model.md §1.10, HM1-HM6): the
 * per-pair constants (made when a pair enters the neighbour list) and the
 * scalar law with Eigen types for tests; the update itself is
 * lanes::HertzMindlinInteraction (hertz_mindlin_kernel.h), the code the
 * engine runs on 1, 2 or 4 contacts at a time.
 *
 * Material: Young's modulus E and Poisson's ratio nu of the grains
 * (ContactParameters::young_modulus, poisson_ratio), the same for every
 * grain. For spheres R1, R2 (HM2, HM3):
 *   R* = R1 R2 / (R1 + R2),  E* = E / (2 (1 - nu^2)),
 *   G  = E / (2 (1 + nu)),   G* = G / (2 (2 - nu)),
 *   R_c = beta R with the common radius R = 2 R* (as the bonded law).
 * Units SI.
 */

#include "dem/contact_parameters.h"
#include "dem/laws/bonded_rolling_twisting.h"
#include "dem/laws/hertz_mindlin_kernel.h"

#include <cmath>

namespace femxdem::dem
{
  /**
   * Per-pair constants of the Hertz-Mindlin law in the PairStiffness fields:
   * each stiffness divided by sqrt(overlap) (hertz_mindlin_kernel.h), and
   * R_c [m].
   */
  inline PairStiffness
  hertz_mindlin_constants(const ContactParameters &parameters,
                          const double             radius_1,
                          const double             radius_2)
  {
    const double  nu     = parameters.poisson_ratio;
    const double  e_star = parameters.young_modulus / (2. * (1. - nu * nu));
    const double  g      = parameters.young_modulus / (2. * (1. + nu));
    const double  g_star = g / (2. * (2. - nu));
    const double  r_star = radius_1 * radius_2 / (radius_1 + radius_2);
    PairStiffness k;
    k.normal         = 2. * e_star * std::sqrt(r_star);
    k.shear          = 8. * g_star * std::sqrt(r_star);
    k.contact_radius = parameters.shape_factor * 2. * r_star;
    k.rolling        = 0.25 * k.normal * k.contact_radius * k.contact_radius;
    k.twisting       = 0.5 * k.shear * k.contact_radius * k.contact_radius;
    return k;
  }

  /** The stiffnesses of constants @p c at overlap @p overlap [m] (zero
   *  where the spheres do not touch). */
  inline PairStiffness
  hertz_mindlin_stiffness(const PairStiffness &c, const double overlap)
  {
    const double  s = lanes::HertzMindlinInteraction::stiffness_scale(overlap);
    PairStiffness k = c;
    k.normal *= s;
    k.shear *= s;
    k.rolling *= s;
    k.twisting *= s;
    return k;
  }

  /** The registry's entry of the Hertz-Mindlin law (law_list.h). */
  template <>
  struct LawTraits<lanes::HertzMindlinInteraction>
  {
    static constexpr ContactLaw  id   = ContactLaw::hertz_mindlin;
    static constexpr const char *name = "hertz mindlin";
    /** What the law is, for the .prm help (contact_law_descriptions()). */
    static constexpr const char *description =
      "Hertz-Mindlin with the paper's rolling and twisting resistance and no "
      "bonds (§1.10; uses Young modulus and Poisson ratio instead of Particle "
      "modulus and Stiffness ratio, and needs Sample/Install bonds = false)";
    /** Its kernel computes no energy terms (HM6). */
    static constexpr bool tracks_energy = false;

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

  /**
   * The scalar Hertz-Mindlin law with Eigen types
   * (lanes::HertzMindlinInteraction on one lane): new force and history of
   * a pair; zero where the spheres do not touch. Features: rolling and
   * adhesion as in ContactFeatures (it has no bonds).
   */
  template <class Features>
  using HertzMindlinLaw =
    ParticleInteractionLaw<ContactFeatures<false,
                                           Features::rolling,
                                           Features::adhesion,
                                           lanes::HertzMindlinInteraction>>;
} // namespace femxdem::dem

#endif

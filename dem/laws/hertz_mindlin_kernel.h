#ifndef femxdem_dem_laws_hertz_mindlin_kernel_h
#define femxdem_dem_laws_hertz_mindlin_kernel_h

/**
 * @file
 * The Hertz-Mindlin particle interaction with the rolling and twisting
 * resistance of the paper (docs/model.md §1.10, HM1-HM6), no bonds,
 * as an interaction policy of lanes::compute_group()
 * (bonded_rolling_twisting_kernel.h): the same kinematics (K1-K7), the same
 * history fields (ParticleState: shear force, rolling moment, twisting
 * moment), the same W-lane code for W = 1, 2 and 4.
 *
 * Per-pair constants (hertz_mindlin.h, stored in the PairStiffness fields):
 * the stiffnesses per square root of overlap, so that at overlap delta
 *   k_n = normal sqrt(delta)    = 2 E* sqrt(R* delta)    [N/m]   (HM2)
 *   k_t = shear sqrt(delta)     = 8 G* sqrt(R* delta)    [N/m]   (HM3)
 *   k_r = rolling sqrt(delta)   = 0.25 k_n R_c^2         [N m/rad] (HM4)
 *   k_w = twisting sqrt(delta)  = 0.5 k_t R_c^2          [N m/rad] (HM4)
 * and the normal force is F_n = (2/3) k_n delta = (4/3) E* sqrt(R*)
 * delta^{3/2} (HM1), less the constant van der Waals attraction F_v where it
 * is on. The tangential, rolling and twisting springs are incremental with
 * the current (overlap-dependent) stiffness and the limits of the bonded
 * law's eqs. 2-4 (HM5): mu (F_n + F_v), 0.25 zeta_c R_c (F_n + F_v),
 * 0.65 mu R_c (F_n + F_v). Units SI.
 *
 * Energy terms are not computed (they stay zero): PeriodicRve refuses energy
 * tracking with this law (HM6).
 *
 * Plain data only (no Eigen): the AVX2 unit includes it.
 */

#include "dem/laws/bonded_rolling_twisting_kernel.h"
#include "dem/laws/law_registration.h"

namespace femxdem::dem::lanes
{
  struct HertzMindlinInteraction
  {
    /** No cementation bonds. */
    static constexpr bool has_bonds = false;

    /** The stiffnesses grow with the overlap: the engine evaluates them at
     *  the current overlap (stiffness_scale()) for the servo, the network
     *  tangent and the critical time step. */
    static constexpr bool overlap_dependent = true;

    /** sqrt(max(delta, 0)): the factor of the per-pair constants. */
    static double
    stiffness_scale(const double overlap)
    {
      return overlap > 0. ? std::sqrt(overlap) : 0.;
    }

    template <int W, bool Rolling, bool Adhesion, bool Energy>
    static FEMXDEM_KERNEL_INLINE ParticleOutcome<W>
                                 interact(const ContactParameters &parameters,
                                          const PairConstants<W>  &constants,
                                          const Kinematics<W>     &kinematics,
                                          const ParticleState<W>  &old)
    {
      using O                         = Ops<W>;
      using Real                      = typename O::Real;
      const Real             zero     = O::broadcast(0.);
      const typename O::Mask touching = kinematics.overlap >= zero;
      const Real             delta    = touching ? kinematics.overlap : zero;
      const Real             root     = O::sqrt(delta);
      const Real             k_n      = constants.normal * root;
      // HM1: F_n + F_v = (2/3) k_n delta, the base of every limit.
      const Real limit_base = O::broadcast(2. / 3.) * k_n * delta;
      const Real normal_force =
        Adhesion ? limit_base - O::broadcast(parameters.van_der_waals_force) :
                   limit_base;
      // HM3-HM5: the bonded law's three incremental sliders with the
      // current Hertz-Mindlin stiffnesses (no energy terms: HM6).
      return particle_outcome<W>(
        touching,
        normal_force,
        incremental_sliders<W, Rolling, false>(parameters,
                                               constants.shear * root,
                                               constants.rolling * root,
                                               constants.twisting * root,
                                               constants.contact_radius,
                                               limit_base,
                                               kinematics,
                                               old));
    }
  };

  // The law's registration (law_registration.h): ContactLaw 1.
  FEMXDEM_CONTACT_LAW(1, hertz_mindlin, HertzMindlinInteraction, without_bonds)
} // namespace femxdem::dem::lanes

#endif

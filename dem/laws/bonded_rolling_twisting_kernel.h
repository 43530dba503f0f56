#ifndef femxdem_dem_laws_bonded_rolling_twisting_kernel_h
#define femxdem_dem_laws_bonded_rolling_twisting_kernel_h

/**
 * @file
 * The one source of the bonded contact law of He, Li & Rui (2024), Fractal
 * Fract. 8(2):119, eqs. 1-16 (docs/model.md section 1: kinematics K1-K7,
 * particle interaction P1-P9 and V1-V4, bond B10, failure F6, contact
 * states C1-C5), written once on W contacts at a time (lanes.h) and
 * instantiated for W = 1 (the scalar law that bonded_rolling_twisting.h
 * offers with Eigen types, and the engine's remainder contacts), 2 (SSE2)
 * and 4 (AVX2, contact_lanes_avx2.cc). Since every width runs this code,
 * the widths agree bitwise by construction; the test
 * PeriodicRve.ContactLanesMatchScalarLawBitwise checks it on whole RVE
 * states for every compiled feature set.
 *
 * Units SI; F_n > 0 repulsive, overlap > 0; vectors (forces, moments) act on
 * particle 2, particle 1 receives the opposite (plus lever-arm torques).
 *
 * The per-contact data the engine keeps in arrays (pair stiffnesses, pair
 * and bond histories, bond properties) are read and written through the
 * named field layouts below; bonded_rolling_twisting.h checks that they
 * match the structs (static_asserts).
 *
 * Plain data only (no Eigen): see lanes.h for why.
 */

#include "dem/contact_parameters.h"
#include "dem/laws/lanes.h"
#include "dem/laws/law_registration.h"

#include <cstddef>
#include <cstdint>
#include <type_traits>

/** The kernel's parts are inlined into compute_group(): as out-of-line
 *  templates they would cost a call per group, and the AVX2 unit would
 *  define code other than its kernel (meta.avx_confined). */
#if defined(__GNUC__)
#  define FEMXDEM_KERNEL_INLINE inline __attribute__((always_inline))
#else
#  define FEMXDEM_KERNEL_INLINE inline
#endif

namespace femxdem::dem::lanes
{
  /** Field positions (in doubles) of the engine's per-pair and per-bond
   *  arrays: PairStiffness, ParticleContactHistory, BondProperties,
   *  BondHistory of bonded_rolling_twisting.h. */
  struct PairStiffnessLayout
  {
    enum : std::size_t
    {
      normal,
      shear,
      rolling,
      twisting,
      contact_radius,
      size
    };
  };
  struct ParticleHistoryLayout
  {
    enum : std::size_t
    {
      shear_force     = 0, ///< 3 doubles
      rolling_moment  = 3, ///< 3 doubles
      twisting_moment = 6,
      size            = 7
    };
  };
  struct BondPropertiesLayout
  {
    enum : std::size_t
    {
      normal_stiffness,
      shear_stiffness,
      rolling_stiffness,
      twisting_stiffness,
      radius,
      thickness,
      compressive_capacity,
      tensile_capacity,
      inverse_capacity_range,
      shear_factor,
      rolling_factor,
      twisting_factor,
      size
    };
  };
  struct BondHistoryLayout
  {
    enum : std::size_t
    {
      normal_force    = 0,
      shear_force     = 1, ///< 3 doubles
      rolling_moment  = 4, ///< 3 doubles
      twisting_moment = 7,
      size            = 8
    };
  };

  /** f (ln 1/f)^{3/5} of the Shen envelope (bond_envelope_shape()), out of
   *  line so that no SIMD translation unit compiles it. */
  double
  envelope_shape(double normalized_normal_force);

  /** Kinematics of W contacts over one step (spec K1-K7). */
  template <int W>
  struct Kinematics
  {
    using O = Ops<W>;
    typename O::Vec  normal;             ///< n from 1 to 2 (K1)
    typename O::Real overlap;            ///< R1 + R2 - |x2 - x1| [m] (K2)
    typename O::Vec  lever_1;            ///< x_c - x_1 [m] (K4)
    typename O::Vec  lever_2;            ///< x_c - x_2 [m] (K4)
    typename O::Real normal_increment;   ///< > 0 opening [m] (K5)
    typename O::Vec  shear_increment;    ///< of 2 wrt 1 [m] (K5)
    typename O::Real twisting_increment; ///< [rad] (K6)
    typename O::Vec  rolling_increment;  ///< [rad] (K6)
    /** Carries stored tangential vectors with the contact frame (K7, 2.6). */
    typename O::Rotation frame;
  };

  /**
   * Kinematics (spec K1-K7) of pairs with centre offset @p branch (x2 +
   * periodic image shift - x1) at @p distance = |branch|, relative centre
   * velocity @p relative_velocity (v2 - v1 + L branch, spec PC3), spins
   * @p w1, @p w2, radii @p radius_1, @p radius_2, previous normal
   * @p old_normal, over the step @p dt [s].
   *
   * Frame rotation (docs/model.md 2.6): rotation vector n_old x n + twist n,
   * twist = 1/2 dt (w1 + w2) . n, in Cayley form with q = half of it and
   * g = 2 / (1 + |q|^2): exactly orthogonal, O(|theta|^3) per step.
   */
  template <int W>
  FEMXDEM_KERNEL_INLINE Kinematics<W>
                        contact_kinematics(const typename Ops<W>::Vec &branch,
                                           const typename Ops<W>::Real distance,
                                           const typename Ops<W>::Vec &relative_velocity,
                                           const typename Ops<W>::Vec &w1,
                                           const typename Ops<W>::Vec &w2,
                                           const typename Ops<W>::Real radius_1,
                                           const typename Ops<W>::Real radius_2,
                                           const typename Ops<W>::Vec &old_normal,
                                           const double                dt)
  {
    using O = Ops<W>;
    Kinematics<W> k;
    const auto    dt_lanes = O::broadcast(dt);
    k.normal  = {branch.x / distance, branch.y / distance, branch.z / distance};
    k.overlap = radius_1 + radius_2 - distance;
    k.lever_1 = O::scale(radius_1 - O::broadcast(0.5) * k.overlap, k.normal);
    k.lever_2 = O::sub(k.lever_1, branch);
    const typename O::Vec contact_velocity =
      O::sub(O::add(relative_velocity, O::cross(w2, k.lever_2)),
             O::cross(w1, k.lever_1));
    const typename O::Vec increment = O::scale(dt_lanes, contact_velocity);
    k.normal_increment              = O::dot(increment, k.normal);
    k.shear_increment =
      O::sub(increment, O::scale(k.normal_increment, k.normal));
    const typename O::Vec rotation = O::scale(dt_lanes, O::sub(w2, w1));
    k.twisting_increment           = O::dot(rotation, k.normal);
    k.rolling_increment =
      O::sub(rotation, O::scale(k.twisting_increment, k.normal));
    const auto twist =
      O::broadcast(0.5 * dt) * O::dot(O::add(w1, w2), k.normal);
    const typename O::Vec q = O::scale(O::broadcast(0.5),
                                       O::add(O::cross(old_normal, k.normal),
                                              O::scale(twist, k.normal)));
    k.frame =
      O::cayley_rotation(q,
                         O::broadcast(2.) / (O::broadcast(1.) + O::dot(q, q)));
    return k;
  }

  /** Particle-interaction stiffnesses of W pairs (PairStiffness). */
  template <int W>
  struct PairConstants
  {
    typename Ops<W>::Real normal, shear, rolling, twisting, contact_radius;
  };

  /** History of W particle interactions (ParticleContactHistory). */
  template <int W>
  struct ParticleState
  {
    typename Ops<W>::Vec  shear_force;     ///< F_s^p on 2 [N]
    typename Ops<W>::Vec  rolling_moment;  ///< M_r^p on 2 [N m]
    typename Ops<W>::Real twisting_moment; ///< M_t^p on 2 about n [N m]
  };

  /** What the particle interaction of W contacts gives. */
  template <int W>
  struct ParticleOutcome
  {
    /** The new history; zero where the spheres do not touch (spec P4). */
    ParticleState<W>      history;
    typename Ops<W>::Real normal_force; ///< F_n^p [N], 0 where not touching
    typename Ops<W>::Vec  moment;       ///< M_r + M_t n [N m]
    typename Ops<W>::Mask touching;     ///< overlap >= 0
    /** Energies (docs/energy_balance.md), computed only by the Energy
     *  instantiation, else zero [J]: stored in the springs after the step
     *  (normal 1/2 k_n delta^2 - F_v delta, shear, rolling, twisting), and
     *  dissipated in the step by each slider, (F_trial - F) . (F + R F_old)
     *  / (2 k) (with F = 0 where the spheres stopped touching). */
    typename Ops<W>::Real elastic, sliding, rolling, twisting;
  };

  /** x / (2 k) on W lanes, 0 where k = 0 [J]: with x = |f|^2 the energy of
   *  a linear incremental spring of stiffness k that carries f; with x a
   *  product of two of its forces, a slider's or a release's loss. */
  template <int W>
  FEMXDEM_KERNEL_INLINE typename Ops<W>::Real
  half_over_stiffness(const typename Ops<W>::Real x,
                      const typename Ops<W>::Real k)
  {
    using O         = Ops<W>;
    const auto zero = O::broadcast(0.);
    return k > zero ? x / (O::broadcast(2.) * k) : zero;
  }

  /** The three sliders of W contacts after one step (spec P5-P7, V3). */
  template <int W>
  struct SliderState
  {
    typename Ops<W>::Vec  shear;    ///< F_s on 2 [N]
    typename Ops<W>::Vec  rolling;  ///< M_r on 2 [N m]
    typename Ops<W>::Real twisting; ///< M_t on 2 about n [N m]
    typename Ops<W>::Vec  moment;   ///< M_r + M_t n [N m]
    /** Before the limits (Energy only, else zero). */
    typename Ops<W>::Vec  shear_trial, rolling_trial;
    typename Ops<W>::Real twisting_trial;
  };

  /**
   * The incremental shear, rolling and twisting springs of eqs. 2-4 with
   * stiffnesses @p k_s, @p k_r, @p k_w (at this step) and their independent
   * limits mu L, 0.25 zeta_c R_c L and 0.65 mu R_c L, L = @p limit_base =
   * F_n^p + F_v (spec P5-P7, V3), on the old histories carried with the
   * contact frame (K7). Shared by the particle interactions of both laws
   * (the Hertz-Mindlin law passes its overlap-dependent stiffnesses).
   */
  template <int W, bool Rolling, bool Energy>
  FEMXDEM_KERNEL_INLINE SliderState<W>
                        incremental_sliders(const ContactParameters    &parameters,
                                            const typename Ops<W>::Real k_s,
                                            const typename Ops<W>::Real k_r,
                                            const typename Ops<W>::Real k_w,
                                            const typename Ops<W>::Real contact_radius,
                                            const typename Ops<W>::Real limit_base,
                                            const Kinematics<W>        &kinematics,
                                            const ParticleState<W>     &old)
  {
    using O              = Ops<W>;
    using Real           = typename O::Real;
    using Vec            = typename O::Vec;
    const Real     zero  = O::broadcast(0.);
    const Real     one   = O::broadcast(1.);
    const Vec      vzero = {zero, zero, zero};
    const Vec     &n     = kinematics.normal;
    SliderState<W> out;
    // Eq. 2 with the Coulomb limit.
    Vec shear = O::sub(kinematics.frame.rotate_tangential(old.shear_force, n),
                       O::scale(k_s, kinematics.shear_increment));
    // Trials before the sliders (Energy only).
    out.shear_trial = out.rolling_trial = vzero;
    out.twisting_trial                  = zero;
    {
      const Real limit =
        O::broadcast(parameters.friction_coefficient) * limit_base;
      const Real m2 = O::dot(shear, shear);
      if constexpr (Energy)
        out.shear_trial = shear;
      shear = O::scale(m2 > limit * limit ? limit / O::sqrt(m2) : one, shear);
    }
    Vec  rolling  = vzero;
    Real twisting = zero;
    Vec  moment   = vzero;
    if constexpr (Rolling)
      {
        rolling =
          O::sub(kinematics.frame.rotate_tangential(old.rolling_moment, n),
                 O::scale(k_r, kinematics.rolling_increment));
        const Real rolling_limit =
          O::broadcast(0.25 * parameters.crushing_parameter) * contact_radius *
          limit_base;
        const Real m2 = O::dot(rolling, rolling);
        if constexpr (Energy)
          out.rolling_trial = rolling;
        rolling = O::scale(m2 > rolling_limit * rolling_limit ?
                             rolling_limit / O::sqrt(m2) :
                             one,
                           rolling);
        twisting = old.twisting_moment - k_w * kinematics.twisting_increment;
        const Real twisting_limit =
          O::broadcast(0.65 * parameters.friction_coefficient) *
          contact_radius * limit_base;
        if constexpr (Energy)
          out.twisting_trial = twisting;
        twisting = O::abs(twisting) > twisting_limit ?
                     O::copysign(twisting_limit, twisting) :
                     twisting;
        moment   = O::add(rolling, O::scale(twisting, n));
      }
    out.shear    = shear;
    out.rolling  = rolling;
    out.twisting = twisting;
    out.moment   = moment;
    return out;
  }

  /** The outcome of W particle interactions with normal force
   *  @p normal_force and sliders @p sliders: zero force and history where
   *  the spheres do not touch (spec P4); energies zero. */
  template <int W>
  FEMXDEM_KERNEL_INLINE ParticleOutcome<W>
                        particle_outcome(const typename Ops<W>::Mask touching,
                                         const typename Ops<W>::Real normal_force,
                                         const SliderState<W>       &sliders)
  {
    using O                      = Ops<W>;
    const typename O::Real zero  = O::broadcast(0.);
    const typename O::Vec  vzero = {zero, zero, zero};
    ParticleOutcome<W>     out;
    out.touching                = touching;
    out.history.shear_force     = O::select(touching, sliders.shear, vzero);
    out.history.rolling_moment  = O::select(touching, sliders.rolling, vzero);
    out.history.twisting_moment = touching ? sliders.twisting : zero;
    out.normal_force            = touching ? normal_force : zero;
    out.moment                  = O::select(touching, sliders.moment, vzero);
    out.elastic = out.sliding = out.rolling = out.twisting = zero;
    return out;
  }

  /**
   * The particle (unbonded) interaction of He et al. (2024) eqs. 1-4: linear
   * normal spring with constant van der Waals attraction F_v (eq. 1),
   * incremental shear spring with Coulomb limit mu (F_n^p + F_v) (eq. 2),
   * rolling (eq. 3, limit 0.25 zeta_c R_c (F_n^p + F_v)) and twisting (eq.
   * 4, limit 0.65 mu R_c (F_n^p + F_v)) springs of Jiang et al. (2015), each
   * an independent slider. Where the spheres do not touch the interaction
   * does not exist: zero force and history (spec P4).
   */
  template <int W, bool Rolling, bool Adhesion, bool Energy = false>
  FEMXDEM_KERNEL_INLINE ParticleOutcome<W>
  particle_interaction(const ContactParameters &parameters,
                       const PairConstants<W>  &stiffness,
                       const Kinematics<W>     &kinematics,
                       const ParticleState<W>  &old)
  {
    using O         = Ops<W>;
    using Real      = typename O::Real;
    using Vec       = typename O::Vec;
    const Real zero = O::broadcast(0.);
    // k_n delta_n = F_n^p + F_v is the base of every limit (spec V3).
    const Real limit_base = stiffness.normal * kinematics.overlap;
    const Real normal_force =
      Adhesion ? limit_base - O::broadcast(parameters.van_der_waals_force) :
                 limit_base;
    const SliderState<W> sliders =
      incremental_sliders<W, Rolling, Energy>(parameters,
                                              stiffness.shear,
                                              stiffness.rolling,
                                              stiffness.twisting,
                                              stiffness.contact_radius,
                                              limit_base,
                                              kinematics,
                                              old);
    ParticleOutcome<W> out =
      particle_outcome<W>(kinematics.overlap >= zero, normal_force, sliders);
    if constexpr (Energy)
      {
        const Vec  &n              = kinematics.normal;
        const Vec  &shear_trial    = sliders.shear_trial;
        const Vec  &rolling_trial  = sliders.rolling_trial;
        const Real &twisting_trial = sliders.twisting_trial;
        const auto &h              = out.history;
        const Real  shear2         = O::dot(h.shear_force, h.shear_force);
        const Real  rolling2       = O::dot(h.rolling_moment, h.rolling_moment);
        const Real  twisting2      = h.twisting_moment * h.twisting_moment;
        const Real  delta          = kinematics.overlap;
        Real normal = O::broadcast(0.5) * stiffness.normal * delta * delta;
        if constexpr (Adhesion)
          normal =
            normal - O::broadcast(parameters.van_der_waals_force) * delta;
        out.elastic =
          out.touching ?
            normal + half_over_stiffness<W>(shear2, stiffness.shear) +
              half_over_stiffness<W>(rolling2, stiffness.rolling) +
              half_over_stiffness<W>(twisting2, stiffness.twisting) :
            zero;
        // Each slider's loss over the step, (F_trial - F) . (F + R F_old)
        // / (2 k): the work of the final forces (trapezoidal, as the
        // integrator does it) less the change of stored energy. Where the
        // spheres stopped touching F = 0, and the springs' energy goes with
        // the history (docs/energy_balance.md).
        const Vec old_shear =
          kinematics.frame.rotate_tangential(old.shear_force, n);
        out.sliding =
          half_over_stiffness<W>(O::dot(O::sub(shear_trial, h.shear_force),
                                        O::add(h.shear_force, old_shear)),
                                 stiffness.shear);
        if constexpr (Rolling)
          {
            const Vec old_rolling =
              kinematics.frame.rotate_tangential(old.rolling_moment, n);
            out.rolling = half_over_stiffness<W>(
              O::dot(O::sub(rolling_trial, h.rolling_moment),
                     O::add(h.rolling_moment, old_rolling)),
              stiffness.rolling);
            out.twisting =
              half_over_stiffness<W>((twisting_trial - h.twisting_moment) *
                                       (h.twisting_moment +
                                        old.twisting_moment),
                                     stiffness.twisting);
          }
      }
    return out;
  }

  /**
   * The particle interaction of the bonded law (particle_interaction()) as
   * the kernel's interaction policy: compute_group() is written once for
   * any policy with this static member (hertz_mindlin_kernel.h is the
   * other), reading the same PairStiffness fields and ParticleState history.
   */
  struct LinearSpringInteraction
  {
    /** The law has cementation bonds (B1-B10). */
    static constexpr bool has_bonds = true;

    /** Constant stiffnesses: the engine uses the PairStiffness values as
     *  they are. */
    static constexpr bool overlap_dependent = false;

    static constexpr double
    stiffness_scale(double)
    {
      return 1.;
    }

    template <int W, bool Rolling, bool Adhesion, bool Energy>
    static FEMXDEM_KERNEL_INLINE ParticleOutcome<W>
                                 interact(const ContactParameters &parameters,
                                          const PairConstants<W>  &stiffness,
                                          const Kinematics<W>     &kinematics,
                                          const ParticleState<W>  &old)
    {
      return particle_interaction<W, Rolling, Adhesion, Energy>(parameters,
                                                                stiffness,
                                                                kinematics,
                                                                old);
    }
  };

  /** Bond properties of W bonds that the update needs (BondProperties). */
  template <int W>
  struct BondConstants
  {
    typename Ops<W>::Real normal_stiffness, shear_stiffness, rolling_stiffness,
      twisting_stiffness, tensile_capacity, inverse_capacity_range,
      shear_factor, rolling_factor, twisting_factor;
  };

  /** History of W bonds (BondHistory). */
  template <int W>
  struct BondState
  {
    typename Ops<W>::Real normal_force;    ///< F_n^b, compression > 0 [N]
    typename Ops<W>::Vec  shear_force;     ///< F_s^b on 2 [N]
    typename Ops<W>::Vec  rolling_moment;  ///< M_r^b on 2 [N m]
    typename Ops<W>::Real twisting_moment; ///< M_t^b on 2 about n [N m]
  };

  /**
   * Failure test of spec F6 for W bond states @p h: crushing (f_n >= 1),
   * tension (f_n <= 0), or the eq. 16 surface Q >= g(f_n)^2 with
   * g = f (ln 1/f)^{3/5} reached. The transcendental g is evaluated, per
   * lane and out of line, only for the lanes of @p candidates where the
   * cheap bound f (1 - f) <= g cannot exclude failure.
   */
  template <int W>
  FEMXDEM_KERNEL_INLINE typename Ops<W>::Mask
  bond_fails(const BondConstants<W>     &bond,
             const BondState<W>         &h,
             const typename Ops<W>::Mask candidates)
  {
    using O         = Ops<W>;
    using Real      = typename O::Real;
    using Mask      = typename O::Mask;
    const Real zero = O::broadcast(0.);
    const Real one  = O::broadcast(1.);
    const Real f_n =
      (h.normal_force + bond.tensile_capacity) * bond.inverse_capacity_range;
    const Mask in_range = O::mask_and(f_n > zero, f_n < one);
    const Real load =
      O::dot(h.shear_force, h.shear_force) * bond.shear_factor +
      O::dot(h.rolling_moment, h.rolling_moment) * bond.rolling_factor +
      h.twisting_moment * h.twisting_moment * bond.twisting_factor;
    const Real lower = f_n * (one - f_n);
    Mask       fails = O::mask_not(in_range);
    const Mask doubt =
      O::mask_and(O::mask_and(in_range, load >= lower * lower), candidates);
    if (O::any(doubt))
      for (int s = 0; s < W; ++s)
        if (O::get(doubt, s))
          {
            const double g = envelope_shape(O::get(f_n, s));
            O::set(fails, s, O::get(load, s) >= g * g);
          }
    return fails;
  }

  /** What the bond update of W contacts gives. */
  template <int W>
  struct BondOutcome
  {
    /** The new history; zero where broken or not bonded. */
    BondState<W>          history;
    typename Ops<W>::Mask broken; ///< bonded and failed in this step
    typename Ops<W>::Mask intact; ///< bonded and not failed
    /** Energy instantiation only, else zero [J]: stored in the intact
     *  bonds' springs after the step; released by the bonds that broke,
     *  R h_old . h_trial / (2 k) per spring. */
    typename Ops<W>::Real elastic, breakage;
  };

  /** Energy of W bond states' four springs [J]. */
  template <int W>
  FEMXDEM_KERNEL_INLINE typename Ops<W>::Real
  bond_energy(const BondConstants<W> &bond, const BondState<W> &h)
  {
    using O = Ops<W>;
    return half_over_stiffness<W>(h.normal_force * h.normal_force,
                                  bond.normal_stiffness) +
           half_over_stiffness<W>(O::dot(h.shear_force, h.shear_force),
                                  bond.shear_stiffness) +
           half_over_stiffness<W>(O::dot(h.rolling_moment, h.rolling_moment),
                                  bond.rolling_stiffness) +
           half_over_stiffness<W>(h.twisting_moment * h.twisting_moment,
                                  bond.twisting_stiffness);
  }

  /**
   * The cementation bond of He et al. (2024) eqs. 7-16 on the lanes of
   * @p bonded: incremental springs (eqs. 7-12) until the Shen et al. (2016)
   * envelope (eqs. 15-16) is reached, then removed with its forces in the
   * same step (spec C3, F6).
   */
  template <int W, bool Energy = false>
  FEMXDEM_KERNEL_INLINE BondOutcome<W>
                        cementation_bond(const BondConstants<W>     &bond,
                                         const Kinematics<W>        &kinematics,
                                         const BondState<W>         &old,
                                         const typename Ops<W>::Mask bonded)
  {
    using O            = Ops<W>;
    using Real         = typename O::Real;
    using Vec          = typename O::Vec;
    const Real   zero  = O::broadcast(0.);
    const Vec    vzero = {zero, zero, zero};
    const Vec   &n     = kinematics.normal;
    BondState<W> h;
    h.normal_force =
      old.normal_force - bond.normal_stiffness * kinematics.normal_increment;
    h.shear_force =
      O::sub(kinematics.frame.rotate_tangential(old.shear_force, n),
             O::scale(bond.shear_stiffness, kinematics.shear_increment));
    h.rolling_moment =
      O::sub(kinematics.frame.rotate_tangential(old.rolling_moment, n),
             O::scale(bond.rolling_stiffness, kinematics.rolling_increment));
    h.twisting_moment = old.twisting_moment -
                        bond.twisting_stiffness * kinematics.twisting_increment;
    const typename O::Mask fails = bond_fails<W>(bond, h, bonded);
    BondOutcome<W>         out;
    out.broken                 = O::mask_and(fails, bonded);
    out.intact                 = O::mask_and(O::mask_not(fails), bonded);
    out.history.normal_force   = out.intact ? h.normal_force : zero;
    out.history.shear_force    = O::select(out.intact, h.shear_force, vzero);
    out.history.rolling_moment = O::select(out.intact, h.rolling_moment, vzero);
    out.history.twisting_moment = out.intact ? h.twisting_moment : zero;
    out.elastic = out.breakage = zero;
    if constexpr (Energy)
      {
        // A bond that breaks takes R h_old . h_trial / (2 k) per spring
        // (the energy it stored, plus the work of the final forces, without
        // it, over the step: docs/energy_balance.md).
        const Real released =
          half_over_stiffness<W>(old.normal_force * h.normal_force,
                                 bond.normal_stiffness) +
          half_over_stiffness<W>(
            O::dot(kinematics.frame.rotate_tangential(old.shear_force, n),
                   h.shear_force),
            bond.shear_stiffness) +
          half_over_stiffness<W>(
            O::dot(kinematics.frame.rotate_tangential(old.rolling_moment, n),
                   h.rolling_moment),
            bond.rolling_stiffness) +
          half_over_stiffness<W>(old.twisting_moment * h.twisting_moment,
                                 bond.twisting_stiffness);
        out.elastic  = out.intact ? bond_energy<W>(bond, out.history) : zero;
        out.breakage = out.broken ? released : zero;
      }
    return out;
  }

  /**
   * One block of the engine's pairs (PeriodicRve::compute_forces) as plain
   * arrays: the block scratch (indexed by block position l), the pairs and
   * bonds, the particles.
   */
  struct BlockView
  {
    // Block scratch, indexed by the block position l.
    const double *bx, *by, *bz;     ///< branch [m]
    const double *squared_distance; ///< |branch|^2 [m^2]
    /** Normal [-]: written by the kernel (the caller reads it back). */
    double              *nx, *ny, *nz;
    const std::uint32_t *near;       ///< block positions of the near pairs
    std::size_t          first_pair; ///< pair index of block position 0
    // Pairs (indexed by pair k) and bonds (by bond b).
    const std::uint64_t *keys;            ///< pair_key(i, j)
    const std::int32_t  *bond;            ///< bond of the pair or -1
    const double        *stiffness;       ///< PairStiffnessLayout per pair
    double              *history;         ///< ParticleHistoryLayout per pair
    const double        *bond_properties; ///< BondPropertiesLayout per bond
    double              *bond_history;    ///< BondHistoryLayout per bond
    const double *old_normal; ///< 3 per pair: the previous step's normal [-]
    // Particles.
    const double *velocity;         ///< 3 per particle [m/s]
    const double *angular_velocity; ///< 3 per particle [rad/s]
    const double *radius;           ///< [m]
    // Cell and step.
    const double *velocity_gradient; ///< L, 9, column-major [1/s]
    double        dt;                ///< [s]
    /** The law's own history, LawHistorySize<Interaction> values per pair
     *  (unused by a law without one). */
    double *law_history;
  };

  /** What finishing a contact needs, per contact of a group. */
  struct ContactResults
  {
    double       force[3][max_width];    ///< total force on particle 2 [N]
    double       torque_2[3][max_width]; ///< lever_2 x force + moment [N m]
    double       torque_1[3][max_width]; ///< lever_1 x force + moment [N m]
    double       force_norm[max_width];  ///< |force| [N]
    std::int64_t touching[max_width];    ///< overlap >= 0
    std::int64_t broken[max_width];      ///< bonded and failed this step
    /** Written by the Energy instantiation only [J]: stored in the contact
     *  (particle springs and bond), dissipated by the sliders (shear,
     *  rolling, twisting) and released by a bond that broke, in the step. */
    double elastic[max_width], sliding[max_width], rolling[max_width],
      twisting[max_width], breakage[max_width];
  };

  /** The law's own per-pair history on W lanes: N values per contact,
   *  value[f] the f-th of the law's law_history_names. */
  template <int W, std::size_t N>
  struct LawHistory
  {
    typename Ops<W>::Real value[N];
  };

  /**
   * The number of values of per-pair history that law @p Interaction keeps
   * beside the sliders' (ParticleState, which every law shares): its
   * `static constexpr std::size_t law_history_size` where it declares one,
   * else 0. A law with N > 0 also declares `static constexpr const char
   * *law_history_names[N]` (their HDF5 names) and takes them in and out of
   * its interact() as two more arguments, `const LawHistory<W, N> &old_law`
   * and `LawHistory<W, N> &new_law` (pure: the old values in, the new ones
   * out). The engine keeps them in PairList::law_history, zero for a new
   * pair and once a pair stops being active, as the sliders' history.
   */
  template <class Interaction, class = void>
  struct LawHistorySize : std::integral_constant<std::size_t, 0>
  {};
  template <class Interaction>
  struct LawHistorySize<Interaction,
                        std::void_t<decltype(Interaction::law_history_size)>>
    : std::integral_constant<std::size_t, Interaction::law_history_size>
  {};

  /** @p Interaction's interact() on contacts @p k of block @p v for a law
   *  with history of its own (LawHistorySize > 0; compute_group calls a law
   *  without one directly): its values gathered from v.law_history, the
   *  new ones scattered back. */
  template <int W, class Interaction, bool Rolling, bool Adhesion, bool Energy>
  FEMXDEM_KERNEL_INLINE ParticleOutcome<W>
  interact_with_law_history(const ContactParameters &parameters,
                            const PairConstants<W>  &constants,
                            const Kinematics<W>     &kinematics,
                            const ParticleState<W>  &old,
                            const BlockView         &v,
                            const std::size_t (&k)[W])
  {
    using O                 = Ops<W>;
    constexpr std::size_t N = LawHistorySize<Interaction>::value;
    static_assert(N > 0, "a law without history of its own: call interact()");
    static_assert(std::extent_v<decltype(Interaction::law_history_names)> == N,
                  "law_history_names must name law_history_size values");
    LawHistory<W, N> old_law;
    for (std::size_t f = 0; f < N; ++f)
      old_law.value[f] = O::gather(v.law_history, k, N, f);
    // A value the law does not write stays the old one.
    LawHistory<W, N>         new_law = old_law;
    const ParticleOutcome<W> out =
      Interaction::template interact<W, Rolling, Adhesion, Energy>(parameters,
                                                                   constants,
                                                                   kinematics,
                                                                   old,
                                                                   old_law,
                                                                   new_law);
    for (std::size_t f = 0; f < N; ++f)
      O::scatter(v.law_history, k, N, f, new_law.value[f]);
    return out;
  }

  /**
   * Contacts near[t], ..., near[t + W - 1] of block @p v: kinematics and the
   * whole contact of spec 1.7 (particle interaction of @p Interaction
   * (LinearSpringInteraction, HertzMindlinInteraction) while the spheres touch,
   * in parallel with an intact bond, spec C1), new particle and (intact) bond
   * histories written to the pair and bond arrays, force and torque
   * contributions to @p results. The caller finishes each contact in order
   * (bond removal, particle sums).
   */
  template <int W,
            class Interaction,
            bool Bonds,
            bool Rolling,
            bool Adhesion,
            bool Energy = false>
  void
  compute_group(const ContactParameters &parameters,
                const BlockView         &v,
                const std::size_t        t,
                ContactResults          &results) noexcept
  {
    using O    = Ops<W>;
    using Real = typename O::Real;
    using Mask = typename O::Mask;
    using Vec  = typename O::Vec;
    using PS   = PairStiffnessLayout;
    using PH   = ParticleHistoryLayout;
    using BP   = BondPropertiesLayout;
    using BH   = BondHistoryLayout;
    std::size_t l[W], k[W], i[W], j[W], b[W];
    Mask        bonded = O::broadcast_mask(false);
    for (int s = 0; s < W; ++s)
      {
        l[s]                    = v.near[t + s];
        k[s]                    = v.first_pair + l[s];
        const std::uint64_t key = v.keys[k[s]];
        i[s]                    = std::size_t(key >> 32);
        j[s]                    = std::size_t(key & 0xffffffffu);
        const std::int32_t bs   = Bonds ? v.bond[k[s]] : -1;
        O::set(bonded, s, bs >= 0);
        b[s] = bs >= 0 ? std::size_t(bs) : 0;
      }
    const Vec branch{O::gather(v.bx, l, 1, 0),
                     O::gather(v.by, l, 1, 0),
                     O::gather(v.bz, l, 1, 0)};
    // Distance (spec K1-K2): |b| = sqrt(|b|^2).
    const Real distance = O::sqrt(O::gather(v.squared_distance, l, 1, 0));
    // v2 - v1 + L branch (rows as in lanes.h).
    const double *L  = v.velocity_gradient; // column-major
    const Vec     dv = O::sub(O::gather_vec(v.velocity, j, 3, 0),
                          O::gather_vec(v.velocity, i, 3, 0));
    const Vec     relative_velocity{
      dv.x + (L[0] * branch.x + L[3] * branch.y + L[6] * branch.z),
      dv.y + (L[1] * branch.x + L[4] * branch.y + L[7] * branch.z),
      dv.z + (L[2] * branch.x + (L[5] * branch.y + L[8] * branch.z))};
    const Kinematics<W> kin =
      contact_kinematics<W>(branch,
                            distance,
                            relative_velocity,
                            O::gather_vec(v.angular_velocity, i, 3, 0),
                            O::gather_vec(v.angular_velocity, j, 3, 0),
                            O::gather(v.radius, i, 1, 0),
                            O::gather(v.radius, j, 1, 0),
                            O::gather_vec(v.old_normal, k, 3, 0),
                            v.dt);
    const Vec &n = kin.normal;
    for (int s = 0; s < W; ++s)
      {
        v.nx[l[s]] = O::get(n.x, s);
        v.ny[l[s]] = O::get(n.y, s);
        v.nz[l[s]] = O::get(n.z, s);
      }

    // Particle interaction (eqs. 1-4).
    const double          *ks = v.stiffness;
    const PairConstants<W> stiffness{
      O::gather(ks, k, PS::size, PS::normal),
      O::gather(ks, k, PS::size, PS::shear),
      Rolling ? O::gather(ks, k, PS::size, PS::rolling) : O::broadcast(0.),
      Rolling ? O::gather(ks, k, PS::size, PS::twisting) : O::broadcast(0.),
      Rolling ? O::gather(ks, k, PS::size, PS::contact_radius) :
                O::broadcast(0.)};
    const Real       zero = O::broadcast(0.);
    ParticleState<W> old{O::gather_vec(v.history, k, PH::size, PH::shear_force),
                         Vec{zero, zero, zero},
                         zero};
    if constexpr (Rolling)
      {
        old.rolling_moment =
          O::gather_vec(v.history, k, PH::size, PH::rolling_moment);
        old.twisting_moment =
          O::gather(v.history, k, PH::size, PH::twisting_moment);
      }
    ParticleOutcome<W> particle;
    if constexpr (LawHistorySize<Interaction>::value == 0)
      particle =
        Interaction::template interact<W, Rolling, Adhesion, Energy>(parameters,
                                                                     stiffness,
                                                                     kin,
                                                                     old);
    else
      particle =
        interact_with_law_history<W, Interaction, Rolling, Adhesion, Energy>(
          parameters,
          stiffness,
          kin,
          old,
          v,
          k);
    O::scatter_vec(v.history,
                   k,
                   PH::size,
                   PH::shear_force,
                   particle.history.shear_force);
    O::scatter_vec(v.history,
                   k,
                   PH::size,
                   PH::rolling_moment,
                   particle.history.rolling_moment);
    O::scatter(v.history,
               k,
               PH::size,
               PH::twisting_moment,
               particle.history.twisting_moment);
    Real total_normal = particle.normal_force;
    Vec  total_shear  = particle.history.shear_force;
    Vec  total_moment = particle.moment;

    // Bond in parallel (eqs. 7-16), where there is one.
    Mask broken        = O::broadcast_mask(false);
    Real bond_elastic  = zero;
    Real bond_breakage = zero;
    if constexpr (Bonds)
      if (O::any(bonded))
        {
          const double          *bp = v.bond_properties;
          const double          *bh = v.bond_history;
          const BondConstants<W> bond{
            O::gather(bp, b, BP::size, BP::normal_stiffness),
            O::gather(bp, b, BP::size, BP::shear_stiffness),
            O::gather(bp, b, BP::size, BP::rolling_stiffness),
            O::gather(bp, b, BP::size, BP::twisting_stiffness),
            O::gather(bp, b, BP::size, BP::tensile_capacity),
            O::gather(bp, b, BP::size, BP::inverse_capacity_range),
            O::gather(bp, b, BP::size, BP::shear_factor),
            O::gather(bp, b, BP::size, BP::rolling_factor),
            O::gather(bp, b, BP::size, BP::twisting_factor)};
          const BondState<W> old_bond{
            O::gather(bh, b, BH::size, BH::normal_force),
            O::gather_vec(bh, b, BH::size, BH::shear_force),
            O::gather_vec(bh, b, BH::size, BH::rolling_moment),
            O::gather(bh, b, BH::size, BH::twisting_moment)};
          const BondOutcome<W> bond_outcome =
            cementation_bond<W, Energy>(bond, kin, old_bond, bonded);
          const BondState<W> &h = bond_outcome.history;
          broken                = bond_outcome.broken;
          bond_elastic          = bond_outcome.elastic;
          bond_breakage         = bond_outcome.breakage;
          for (int s = 0; s < W; ++s)
            if (O::get(bond_outcome.intact, s))
              {
                double *out                 = v.bond_history + BH::size * b[s];
                out[BH::normal_force]       = O::get(h.normal_force, s);
                out[BH::shear_force]        = O::get(h.shear_force.x, s);
                out[BH::shear_force + 1]    = O::get(h.shear_force.y, s);
                out[BH::shear_force + 2]    = O::get(h.shear_force.z, s);
                out[BH::rolling_moment]     = O::get(h.rolling_moment.x, s);
                out[BH::rolling_moment + 1] = O::get(h.rolling_moment.y, s);
                out[BH::rolling_moment + 2] = O::get(h.rolling_moment.z, s);
                out[BH::twisting_moment]    = O::get(h.twisting_moment, s);
              }
          total_normal += h.normal_force;
          total_shear = O::add(total_shear, h.shear_force);
          total_moment =
            O::add(total_moment,
                   O::add(h.rolling_moment, O::scale(h.twisting_moment, n)));
        }

    const Vec force = O::add(O::scale(total_normal, n), total_shear);
    O::store(results.force, force);
    const Real force_norm = O::sqrt(O::dot(force, force));
    O::store(results.torque_2,
             O::add(O::cross(kin.lever_2, force), total_moment));
    O::store(results.torque_1,
             O::add(O::cross(kin.lever_1, force), total_moment));
    for (int s = 0; s < W; ++s)
      {
        results.force_norm[s] = O::get(force_norm, s);
        results.touching[s]   = O::get(particle.touching, s);
        results.broken[s]     = O::get(broken, s);
      }
    if constexpr (Energy)
      for (int s = 0; s < W; ++s)
        {
          results.elastic[s]  = O::get(particle.elastic + bond_elastic, s);
          results.sliding[s]  = O::get(particle.sliding, s);
          results.rolling[s]  = O::get(particle.rolling, s);
          results.twisting[s] = O::get(particle.twisting, s);
          results.breakage[s] = O::get(bond_breakage, s);
        }
  }

  // compute_group<4, ...> compiled for AVX2: law_list.h
  // (compute_group_avx2, avx2_available).

  // The law's registration (law_registration.h): ContactLaw 0.
  FEMXDEM_CONTACT_LAW(0,
                      bonded_rolling_twisting,
                      LinearSpringInteraction,
                      with_bonds)
} // namespace femxdem::dem::lanes

#endif

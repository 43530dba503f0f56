#ifndef femxdem_dem_laws_bonded_rolling_twisting_h
#define femxdem_dem_laws_bonded_rolling_twisting_h

/**
 * @file
 * Bonded contact law of He, Li & Rui (2024), Fractal Fract. 8(2):119, eqs.
 * 1-16, as resolved in docs/model.md section 1:
 *
 *  - particle interaction (spec P1-P9, V1-V4): linear normal spring with a
 *    constant van der Waals attraction F_v (eq. 1), incremental shear spring
 *    with Coulomb limit mu (F_n^p + F_v) (eq. 2), rolling (eq. 3) and twisting
 *    (eq. 4) springs with the limits of Jiang et al. (2015); the limits are
 *    independent sliders;
 *  - cementation bond in parallel (spec B1-B10): series stiffness of the
 *    reconstructed eq. 11, failure by the Shen et al. (2016) envelope with
 *    size effect (eqs. 13-16, spec F1-F6); a broken bond is removed with its
 *    forces, the contact continues as a particle interaction (spec C1-C5).
 *
 * All quantities SI. Contact scalars: F_n > 0 repulsive, overlap > 0.
 * Vectors: the force, shear force and moment are those acting ON PARTICLE 2;
 * particle 1 receives the opposite force and moment (plus lever-arm torques).
 *
 * Rotations are incremental: stored shear forces and rolling moments are
 * carried with the contact frame (spec K7, 2.6, Cundall-Thornton two-step
 * rotation followed by a projection onto the tangent plane and a rescale to
 * the old magnitude, as LAMMPS gk_rotate_rescale_vec does) and then
 * incremented. The total (quaternion) form is not used because the particle
 * part is plastic (YADE warns that plasticity with the total form is wrong).
 *
 * The functions here are pure: old history in, new history out, so that a
 * trial RVE run can be thrown away. The compile-time switches select which
 * terms exist, so a scene without rolling resistance (beta = 0) or without
 * van der Waals attraction (F_v = 0) pays nothing for them.
 */

#include "dem/contact_parameters.h"
#include "dem/field_list.h"
#include "dem/laws/bonded_rolling_twisting_kernel.h"
#include "dem/laws/law_list.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <type_traits>

namespace femxdem::dem
{
  /**
   * Compile-time feature set of a scene. Bonds: bonded contacts exist.
   * Rolling: the particle interaction has rolling and twisting springs
   * (beta > 0). Adhesion: van der Waals attraction (F_v > 0). Interaction:
   * the particle interaction's kernel policy (the contact law:
   * lanes::LinearSpringInteraction of this law, or
   * lanes::HertzMindlinInteraction).
   */
  template <bool Bonds,
            bool Rolling,
            bool Adhesion,
            class Interaction = lanes::LinearSpringInteraction>
  struct ContactFeatures
  {
    static constexpr bool bonds    = Bonds;
    static constexpr bool rolling  = Rolling;
    static constexpr bool adhesion = Adhesion;
    using interaction              = Interaction;
  };

  /** Particle-interaction stiffnesses of a pair (spec P1-P3, eqs. 5-6). */
  struct PairStiffness
  {
    /** k_n = pi R^2 E* / (R1 + R2), R = 2 R1 R2/(R1+R2) [N/m] (eq. 5). */
    double normal;
    /** k_s = k_n / kappa* [N/m] (eq. 6). */
    double shear;
    /** k_r = 0.25 k_n R_c^2 [N m/rad]. */
    double rolling;
    /** k_t = 0.5 k_s R_c^2 [N m/rad]. */
    double twisting;
    /** R_c = beta R [m]. */
    double contact_radius;
  };

  /** Common radius R = 2 R1 R2 / (R1 + R2) (spec K3) [m]. */
  inline double
  common_radius(const double radius_1, const double radius_2)
  {
    return 2. * radius_1 * radius_2 / (radius_1 + radius_2);
  }

  /** Stiffnesses of the particle interaction of spheres @p radius_1, @p
   * radius_2. */
  inline PairStiffness
  pair_stiffness(const ContactParameters &parameters,
                 const double             radius_1,
                 const double             radius_2)
  {
    // One division: R = 2 R1 R2 / (R1 + R2), k_n = pi R^2 E* / (R1 + R2).
    PairStiffness k;
    const double  inverse_sum = 1. / (radius_1 + radius_2);
    const double  R           = 2. * radius_1 * radius_2 * inverse_sum;
    k.normal         = M_PI * R * R * parameters.particle_modulus * inverse_sum;
    k.shear          = k.normal / parameters.stiffness_ratio;
    k.contact_radius = parameters.shape_factor * R;
    k.rolling        = 0.25 * k.normal * k.contact_radius * k.contact_radius;
    k.twisting       = 0.5 * k.shear * k.contact_radius * k.contact_radius;
    return k;
  }

  /** The registry's entry of the bonded law (law_list.h). */
  template <>
  struct LawTraits<lanes::LinearSpringInteraction>
  {
    static constexpr ContactLaw id = ContactLaw::bonded_rolling_twisting;
    /** What the law is, for the .prm help (contact_law_descriptions()). */
    static constexpr const char *description =
      "the paper's bonded law (eqs. 1-16)";
    static constexpr const char *name          = "bonded rolling twisting";
    static constexpr bool        tracks_energy = true;

    static PairStiffness
    constants(const ContactParameters &parameters,
              const double             radius_1,
              const double             radius_2)
    {
      return pair_stiffness(parameters, radius_1, radius_2);
    }

    /** Constant springs: the constants themselves. */
    static PairStiffness
    at_overlap(const PairStiffness &constants, double)
    {
      return constants;
    }
  };

  /**
   * Bond properties fixed at installation (spec B1-B9, F1-F2; eqs. 11-14).
   */
  struct BondProperties
  {
    /** k_n^b from the series compliances of eq. 11 [N/m]. */
    double normal_stiffness;
    /** k_s^b = k_n^b / kappa-bar* [N/m] (eq. 12). */
    double shear_stiffness;
    /** k_r^b = 0.25 k_n^b R_b^2 [N m/rad]. */
    double rolling_stiffness;
    /** k_t^b = 0.5 k_s^b R_b^2 [N m/rad]. */
    double twisting_stiffness;
    /** R_b = lambda_b R [m]. */
    double radius;
    /** h0 = max(gap at installation, 0) [m]. */
    double thickness;
    /** R_nc^b = chi_c sigma_c^b pi R_b^2 [N] (eq. 13). */
    double compressive_capacity;
    /** R_nt^b = sigma_t^b pi R_b^2, sigma_t^b = eta_sigma sigma_c^b [N] (eq.
     * 14). */
    double tensile_capacity;
    /** 1 / (R_nc + R_nt) [1/N], precomputed for the failure test. */
    double inverse_capacity_range;
    /** 1/(m_s (R_nc+R_nt))^2, 1/(m_r (R_nc+R_nt) R_b)^2, 1/(m_t (R_nc+R_nt)
     * R_b)^2. */
    double shear_factor;
    double rolling_factor;
    double twisting_factor;

    /** Its fields in order (dem/field_list.h): the HDF5 image's
     *  bonds/properties columns and BondList::operator==. */
    static constexpr auto
    fields()
    {
      using B = BondProperties;
      return std::make_tuple(
        field("normal_stiffness", &B::normal_stiffness),
        field("shear_stiffness", &B::shear_stiffness),
        field("rolling_stiffness", &B::rolling_stiffness),
        field("twisting_stiffness", &B::twisting_stiffness),
        field("radius", &B::radius),
        field("thickness", &B::thickness),
        field("compressive_capacity", &B::compressive_capacity),
        field("tensile_capacity", &B::tensile_capacity),
        field("inverse_capacity_range", &B::inverse_capacity_range),
        field("shear_factor", &B::shear_factor),
        field("rolling_factor", &B::rolling_factor),
        field("twisting_factor", &B::twisting_factor));
    }
  };

  /** Series compliances of the bond (spec B5-B7) for one particle side [m/N].
   */
  struct BondCompliances
  {
    double core;  ///< delta_A: particle core up to the cap plane
    double cap;   ///< delta_B: composite cap section (spec B6, AMBIG-1)
    double layer; ///< delta_C: half the bond layer (spec B7, AMBIG-2)
  };

  /**
   * Compliances of side @p particle_radius of a bond of radius @p bond_radius
   * and thickness @p thickness (spec B4-B7).
   */
  BondCompliances
  bond_compliances(const ContactParameters &parameters,
                   const double             particle_radius,
                   const double             bond_radius,
                   const double             thickness);

  /**
   * Properties of a bond installed between spheres of radii @p radius_1 and
   * @p radius_2 whose surface gap is @p gap (negative = overlap).
   */
  BondProperties
  bond_properties(const ContactParameters &parameters,
                  const double             radius_1,
                  const double             radius_2,
                  const double             gap);

  /**
   * Shape function of the Shen envelope, $f (\ln 1/f)^{3/5}$ (eq. 15 without
   * m_i), defined for 0 < f < 1. Its maximum is 0.4039 at f = e^{-0.6}.
   */
  inline double
  bond_envelope_shape(const double normalized_normal_force)
  {
    return normalized_normal_force *
           std::pow(-std::log(normalized_normal_force), 0.6);
  }

  /** Shear, rolling and twisting strengths of a bond at a given F_n^b (eq. 15).
   */
  struct BondStrengths
  {
    double shear;    ///< R_s^b [N]
    double rolling;  ///< R_r^b [N m]
    double twisting; ///< R_t^b [N m]
  };

  /**
   * Strengths of eq. 15 for bond normal force @p normal_force (compression
   * positive). Zero outside the normal capacity range.
   */
  inline BondStrengths
  bond_strengths(const ContactParameters &parameters,
                 const BondProperties    &bond,
                 const double             normal_force)
  {
    const double total = bond.compressive_capacity + bond.tensile_capacity;
    const double f_n   = (normal_force + bond.tensile_capacity) / total;
    if (!(f_n > 0. && f_n < 1.))
      return {0., 0., 0.};
    const double shape = bond_envelope_shape(f_n) * total;
    return {parameters.envelope_shear * shape,
            parameters.envelope_rolling * shape * bond.radius,
            parameters.envelope_twisting * shape * bond.radius};
  }

  /** History of the particle interaction of one contact (spec P4-P7). */
  struct ParticleContactHistory
  {
    Eigen::Vector3d shear_force = Eigen::Vector3d::Zero(); ///< F_s^p on 2 [N]
    Eigen::Vector3d rolling_moment =
      Eigen::Vector3d::Zero();   ///< M_r^p on 2 [N m]
    double twisting_moment = 0.; ///< M_t^p on 2 about n [N m]

    /** Its fields in order (dem/field_list.h): compared, and written to the
     *  HDF5 image as pairs/<name>. */
    static constexpr auto
    fields()
    {
      using H = ParticleContactHistory;
      return std::make_tuple(field("shear_force", &H::shear_force),
                             field("rolling_moment", &H::rolling_moment),
                             field("twisting_moment", &H::twisting_moment));
    }

    bool
    operator==(const ParticleContactHistory &other) const
    {
      return fields_equal(*this, other);
    }
  };

  /** History of a bond (spec B10), zero at installation. */
  struct BondHistory
  {
    double          normal_force = 0.; ///< F_n^b, compression positive [N]
    Eigen::Vector3d shear_force  = Eigen::Vector3d::Zero(); ///< F_s^b on 2 [N]
    Eigen::Vector3d rolling_moment =
      Eigen::Vector3d::Zero();   ///< M_r^b on 2 [N m]
    double twisting_moment = 0.; ///< M_t^b on 2 about n [N m]

    /** Its fields in order (dem/field_list.h): compared, and written to the
     *  HDF5 image as bonds/<name>. */
    static constexpr auto
    fields()
    {
      using H = BondHistory;
      return std::make_tuple(field("normal_force", &H::normal_force),
                             field("shear_force", &H::shear_force),
                             field("rolling_moment", &H::rolling_moment),
                             field("twisting_moment", &H::twisting_moment));
    }

    bool
    operator==(const BondHistory &other) const
    {
      return fields_equal(*this, other);
    }
  };
  static_assert(fields_cover<BondProperties>() &&
                  fields_cover<ParticleContactHistory>() &&
                  fields_cover<BondHistory>(),
                "a member of a law's pair data is missing from its fields()");

  /**
   * Kinematics of one contact over one step (spec K1-K7).
   */
  struct ContactKinematics
  {
    Eigen::Vector3d normal;  ///< n from 1 to 2 (K1)
    double          overlap; ///< delta_n = R1 + R2 - |x2 - x1| [m] (K2)
    double          normal_increment;   ///< Delta delta_n, > 0 opening [m] (K5)
    Eigen::Vector3d shear_increment;    ///< Delta delta_s of 2 wrt 1 [m] (K5)
    double          twisting_increment; ///< Delta theta_t [rad] (K6)
    Eigen::Vector3d rolling_increment;  ///< Delta theta_r [rad] (K6)
    /**
     * Rotation carrying stored tangential vectors with the contact frame
     * (spec K7, 2.6; lanes::contact_kinematics()).
     */
    Eigen::Matrix3d frame_rotation;
    Eigen::Vector3d lever_1; ///< x_c - x_1 [m] (K4)
    Eigen::Vector3d lever_2; ///< x_c - x_2 [m] (K4)
  };

  /** Force and moment of one contact on particle 2. */
  struct ContactForce
  {
    double          normal_force = 0.; ///< along n, > 0 repulsive [N]
    Eigen::Vector3d shear_force  = Eigen::Vector3d::Zero(); ///< tangential [N]
    Eigen::Vector3d moment = Eigen::Vector3d::Zero(); ///< M_r + M_t n [N m]

    /** Total force on particle 2. */
    Eigen::Vector3d
    force(const Eigen::Vector3d &normal) const
    {
      return normal_force * normal + shear_force;
    }
  };

  /** Result of the particle interaction. */
  struct ParticleContactResult
  {
    ContactForce           force;
    ParticleContactHistory history;
  };

  /** Result of a bond update. */
  struct BondResult
  {
    ContactForce force;
    BondHistory  history;
    bool         broken = false;
  };

  // The named field layouts of the kernel (bonded_rolling_twisting_kernel.h)
  // are those of the structs the engine keeps in its arrays.
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));
  static_assert(sizeof(PairStiffness) ==
                  lanes::PairStiffnessLayout::size * sizeof(double) &&
                offsetof(PairStiffness, shear) ==
                  lanes::PairStiffnessLayout::shear * sizeof(double) &&
                offsetof(PairStiffness, rolling) ==
                  lanes::PairStiffnessLayout::rolling * sizeof(double) &&
                offsetof(PairStiffness, twisting) ==
                  lanes::PairStiffnessLayout::twisting * sizeof(double) &&
                offsetof(PairStiffness, contact_radius) ==
                  lanes::PairStiffnessLayout::contact_radius * sizeof(double));
  static_assert(
    sizeof(BondProperties) ==
      lanes::BondPropertiesLayout::size * sizeof(double) &&
    offsetof(BondProperties, shear_stiffness) ==
      lanes::BondPropertiesLayout::shear_stiffness * sizeof(double) &&
    offsetof(BondProperties, rolling_stiffness) ==
      lanes::BondPropertiesLayout::rolling_stiffness * sizeof(double) &&
    offsetof(BondProperties, twisting_stiffness) ==
      lanes::BondPropertiesLayout::twisting_stiffness * sizeof(double) &&
    offsetof(BondProperties, tensile_capacity) ==
      lanes::BondPropertiesLayout::tensile_capacity * sizeof(double) &&
    offsetof(BondProperties, inverse_capacity_range) ==
      lanes::BondPropertiesLayout::inverse_capacity_range * sizeof(double) &&
    offsetof(BondProperties, shear_factor) ==
      lanes::BondPropertiesLayout::shear_factor * sizeof(double) &&
    offsetof(BondProperties, rolling_factor) ==
      lanes::BondPropertiesLayout::rolling_factor * sizeof(double) &&
    offsetof(BondProperties, twisting_factor) ==
      lanes::BondPropertiesLayout::twisting_factor * sizeof(double));
  // The histories hold Eigen vectors (not standard layout for offsetof):
  // their sizes here, their field positions in the test
  // BondedContactLaw.KernelLayoutsMatchTheStructs.
  static_assert(sizeof(ParticleContactHistory) ==
                lanes::ParticleHistoryLayout::size * sizeof(double));
  static_assert(sizeof(BondHistory) ==
                lanes::BondHistoryLayout::size * sizeof(double));

  /**
   * The scalar law with Eigen types: each function converts to the one-lane
   * form and runs the kernel (bonded_rolling_twisting_kernel.h), the same
   * code the engine runs on 1, 2 or 4 contacts at a time.
   */
  namespace scalar
  {
    using O = lanes::Ops<1>;

    inline O::Vec
    lane(const Eigen::Vector3d &v)
    {
      return {v[0], v[1], v[2]};
    }

    inline Eigen::Vector3d
    eigen(const O::Vec &v)
    {
      return {v.x, v.y, v.z};
    }

    inline lanes::Kinematics<1>
    lane(const ContactKinematics &k)
    {
      lanes::Kinematics<1> l;
      l.normal             = lane(k.normal);
      l.overlap            = k.overlap;
      l.lever_1            = lane(k.lever_1);
      l.lever_2            = lane(k.lever_2);
      l.normal_increment   = k.normal_increment;
      l.shear_increment    = lane(k.shear_increment);
      l.twisting_increment = k.twisting_increment;
      l.rolling_increment  = lane(k.rolling_increment);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          l.frame.r[a][b] = k.frame_rotation(a, b);
      return l;
    }

    inline lanes::PairConstants<1>
    lane(const PairStiffness &k)
    {
      return {k.normal, k.shear, k.rolling, k.twisting, k.contact_radius};
    }

    inline lanes::BondConstants<1>
    lane(const BondProperties &b)
    {
      return {b.normal_stiffness,
              b.shear_stiffness,
              b.rolling_stiffness,
              b.twisting_stiffness,
              b.tensile_capacity,
              b.inverse_capacity_range,
              b.shear_factor,
              b.rolling_factor,
              b.twisting_factor};
    }

    inline lanes::BondState<1>
    lane(const BondHistory &h)
    {
      return {h.normal_force,
              lane(h.shear_force),
              lane(h.rolling_moment),
              h.twisting_moment};
    }

    inline BondHistory
    eigen(const lanes::BondState<1> &h)
    {
      BondHistory out;
      out.normal_force    = h.normal_force;
      out.shear_force     = eigen(h.shear_force);
      out.rolling_moment  = eigen(h.rolling_moment);
      out.twisting_moment = h.twisting_moment;
      return out;
    }
  } // namespace scalar

  /**
   * Kinematics of a pair (spec K1-K7; lanes::contact_kinematics()).
   * @param branch x2 (+ periodic image shift) - x1 [m]
   * @param relative_velocity v2 - v1 of the centres, including the affine
   *        part L H k of a periodic image (spec PC3) [m/s]
   * @param angular_velocity_1, angular_velocity_2 [rad/s]
   * @param old_normal the previous step's normal [-]
   * @param dt time step [s]
   */
  inline ContactKinematics
  compute_contact_kinematics(const Eigen::Vector3d &branch,
                             const Eigen::Vector3d &relative_velocity,
                             const Eigen::Vector3d &angular_velocity_1,
                             const Eigen::Vector3d &angular_velocity_2,
                             const double           radius_1,
                             const double           radius_2,
                             const Eigen::Vector3d &old_normal,
                             const double           dt)
  {
    using namespace scalar;
    const lanes::Kinematics<1> l =
      lanes::contact_kinematics<1>(lane(branch),
                                   std::sqrt(branch.squaredNorm()),
                                   lane(relative_velocity),
                                   lane(angular_velocity_1),
                                   lane(angular_velocity_2),
                                   radius_1,
                                   radius_2,
                                   lane(old_normal),
                                   dt);
    ContactKinematics k;
    k.normal             = eigen(l.normal);
    k.overlap            = l.overlap;
    k.lever_1            = eigen(l.lever_1);
    k.lever_2            = eigen(l.lever_2);
    k.normal_increment   = l.normal_increment;
    k.shear_increment    = eigen(l.shear_increment);
    k.twisting_increment = l.twisting_increment;
    k.rolling_increment  = eigen(l.rolling_increment);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        k.frame_rotation(a, b) = l.frame.r[a][b];
    return k;
  }

  /**
   * The particle (unbonded) interaction with Eigen types on one lane: that
   * of Features::interaction, by default He et al. (2024) eqs. 1-4 with van
   * der Waals attraction and Jiang et al. (2015) rolling/twisting limits
   * (lanes::particle_interaction()); HertzMindlinLaw (hertz_mindlin.h) is
   * this with lanes::HertzMindlinInteraction.
   */
  template <class Features>
  struct ParticleInteractionLaw
  {
    /**
     * New force and history for a pair in contact (kinematics.overlap >= 0).
     * For overlap < 0 the interaction does not exist: the result is zero
     * (spec P4).
     */
    static ParticleContactResult
    compute(const ContactParameters      &parameters,
            const PairStiffness          &stiffness,
            const ContactKinematics      &kinematics,
            const ParticleContactHistory &old_history) noexcept
    {
      using namespace scalar;
      const lanes::ParticleOutcome<1> out = Features::interaction::
        template interact<1, Features::rolling, Features::adhesion, false>(
          parameters,
          lane(stiffness),
          lane(kinematics),
          {lane(old_history.shear_force),
           lane(old_history.rolling_moment),
           old_history.twisting_moment});
      ParticleContactResult result;
      result.force.normal_force      = out.normal_force;
      result.force.shear_force       = eigen(out.history.shear_force);
      result.force.moment            = eigen(out.moment);
      result.history.shear_force     = eigen(out.history.shear_force);
      result.history.rolling_moment  = eigen(out.history.rolling_moment);
      result.history.twisting_moment = out.history.twisting_moment;
      return result;
    }
  };

  /**
   * The cementation bond of He et al. (2024) eqs. 7-16: elastic until the
   * Shen et al. (2016) envelope is reached, then removed (spec C3;
   * lanes::cementation_bond()).
   */
  struct CementationBondLaw
  {
    /**
     * New bond force and history. If the bond fails in this step,
     * result.broken is set and the force is zero (spec F6: a broken bond's
     * forces are removed in the same step).
     */
    static BondResult
    compute(const ContactParameters &parameters,
            const BondProperties    &bond,
            const ContactKinematics &kinematics,
            const BondHistory       &old_history) noexcept
    {
      (void)parameters; // the envelope constants are folded into @p bond
      using namespace scalar;
      const lanes::BondOutcome<1> out =
        lanes::cementation_bond<1>(lane(bond),
                                   lane(kinematics),
                                   lane(old_history),
                                   true);
      BondResult result;
      result.broken             = out.broken;
      result.history            = eigen(out.history);
      result.force.normal_force = out.history.normal_force;
      result.force.shear_force  = eigen(out.history.shear_force);
      result.force.moment       = eigen(
        O::add(out.history.rolling_moment,
               O::scale(out.history.twisting_moment, lane(kinematics.normal))));
      return result;
    }

    /** Failure test of spec F6 (lanes::bond_fails()). */
    static bool
    fails(const ContactParameters &parameters,
          const BondProperties    &bond,
          const BondHistory       &h) noexcept
    {
      (void)parameters; // the envelope constants are folded into @p bond
      using namespace scalar;
      return lanes::bond_fails<1>(lane(bond), lane(h), true);
    }
  };

  /**
   * The whole contact of spec 1.7: particle interaction while the spheres
   * touch (spec P4: switched off with its history reset when they do not) in
   * parallel with an intact bond (spec C1). @p bond is nullptr for a pair
   * without an intact bond. The engine runs the same kernel
   * (lanes::compute_group()).
   */
  template <class Features>
  struct BondedRollingTwistingLaw
  {
    static_assert(std::is_same_v<typename Features::interaction,
                                 lanes::LinearSpringInteraction>,
                  "BondedRollingTwistingLaw is the linear-spring law; the "
                  "Hertz-Mindlin law is HertzMindlinLaw (hertz_mindlin.h)");
    struct Result
    {
      ContactForce           force;               ///< total force on particle 2
      ParticleContactHistory particle_history;    ///< new particle history
      BondHistory            bond_history;        ///< new bond history
      bool                   touching    = false; ///< overlap >= 0
      bool                   bond_broken = false; ///< failed in this step
    };

    static Result
    compute(const ContactParameters      &parameters,
            const PairStiffness          &stiffness,
            const ContactKinematics      &kinematics,
            const ParticleContactHistory &old_particle_history,
            const BondProperties         *bond,
            const BondHistory            &old_bond_history) noexcept
    {
      const ParticleContactResult particle =
        ParticleInteractionLaw<Features>::compute(parameters,
                                                  stiffness,
                                                  kinematics,
                                                  old_particle_history);
      Result result;
      result.force            = particle.force;
      result.particle_history = particle.history;
      result.touching         = kinematics.overlap >= 0.;
      if constexpr (Features::bonds)
        if (bond != nullptr)
          {
            const BondResult b  = CementationBondLaw::compute(parameters,
                                                             *bond,
                                                             kinematics,
                                                             old_bond_history);
            result.bond_history = b.history;
            result.bond_broken  = b.broken;
            result.force.normal_force += b.force.normal_force;
            result.force.shear_force += b.force.shear_force;
            result.force.moment += b.force.moment;
          }
      return result;
    }
  };
} // namespace femxdem::dem

#endif

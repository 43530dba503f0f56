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

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace femxdem::dem
{
  /**
   * Compile-time feature set of a scene. Bonds: bonded contacts exist.
   * Rolling: the particle interaction has rolling and twisting springs
   * (beta > 0). Adhesion: van der Waals attraction (F_v > 0).
   */
  template <bool Bonds, bool Rolling, bool Adhesion>
  struct ContactFeatures
  {
    static constexpr bool bonds    = Bonds;
    static constexpr bool rolling  = Rolling;
    static constexpr bool adhesion = Adhesion;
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

    bool
    operator==(const ParticleContactHistory &other) const
    {
      return shear_force == other.shear_force &&
             rolling_moment == other.rolling_moment &&
             twisting_moment == other.twisting_moment;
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

    bool
    operator==(const BondHistory &other) const
    {
      return normal_force == other.normal_force &&
             shear_force == other.shear_force &&
             rolling_moment == other.rolling_moment &&
             twisting_moment == other.twisting_moment;
    }
  };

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
     * (spec K7, 2.6), see frame_rotation_matrix().
     */
    Eigen::Matrix3d frame_rotation;
    Eigen::Vector3d lever_1; ///< x_c - x_1 [m] (K4)
    Eigen::Vector3d lever_2; ///< x_c - x_2 [m] (K4)
  };

  /**
   * The two steps of the Cundall-Thornton frame update (spec 2.6) as one
   * rotation: rotation vector theta = n_old x n_new + twist n_new (the
   * tilt of the normal plus the twist by the mean spin,
   * twist = 1/2 dt (w1 + w2) . n_new), applied in Cayley form
   * R = I + g ([q]x + [q]x^2), q = theta/2, g = 2/(1 + |q|^2). R is exactly
   * orthogonal (no magnitude drift, no rescale needed) and matches the true
   * rotation to O(|theta|^3) per step, where the first-order form
   * F - F x theta of YADE/PFC errs at O(|theta|^2) and needs a rescale: over
   * a quarter turn at 1e-3 rad per step this keeps a rigidly rotated contact
   * objective to ~1e-6 instead of ~1e-4 (test
   * BondedContactLaw.RigidRotationIsObjective). Built once per contact, it
   * serves the four stored vectors of a bonded contact.
   */
  inline Eigen::Vector3d
  frame_rotation_half_vector(const Eigen::Vector3d &old_normal,
                             const Eigen::Vector3d &new_normal,
                             const double           twist)
  {
    return 0.5 * (old_normal.cross(new_normal) + twist * new_normal);
  }

  /** Cayley factor g = 2 / (1 + |q|^2) of frame_rotation_matrix(). */
  inline double
  cayley_factor(const Eigen::Vector3d &q)
  {
    return 2. / (1. + q.squaredNorm());
  }

  /** R = I + g ([q]x + [q]x^2) of frame_rotation_matrix(). */
  inline Eigen::Matrix3d
  cayley_rotation(const Eigen::Vector3d &q, const double g)
  {
    const double    s = q.squaredNorm();
    Eigen::Matrix3d r;
    r << 1. + g * (q[0] * q[0] - s), g * (q[0] * q[1] - q[2]),
      g * (q[0] * q[2] + q[1]), g * (q[1] * q[0] + q[2]),
      1. + g * (q[1] * q[1] - s), g * (q[1] * q[2] - q[0]),
      g * (q[2] * q[0] - q[1]), g * (q[2] * q[1] + q[0]),
      1. + g * (q[2] * q[2] - s);
    return r;
  }

  inline Eigen::Matrix3d
  frame_rotation_matrix(const Eigen::Vector3d &old_normal,
                        const Eigen::Vector3d &new_normal,
                        const double           twist)
  {
    const Eigen::Vector3d q =
      frame_rotation_half_vector(old_normal, new_normal, twist);
    return cayley_rotation(q, cayley_factor(q));
  }

  /**
   * Kinematics of a pair (spec K1-K6) whose normal and centre distance are
   * already known (PeriodicRve computes them for all pairs in a separate
   * pass, so that the square root and divisions are off each contact's
   * dependency chain).
   * @param branch x2 (+ periodic image shift) - x1 [m]
   * @param normal branch / |branch| [-]
   * @param distance |branch| [m]
   * @param relative_velocity v2 - v1 of the centres, including the affine
   *        part L H k of a periodic image (spec PC3) [m/s]
   * @param angular_velocity_1, angular_velocity_2 [rad/s]
   * @param frame_half_vector, frame_factor q and g of the frame rotation
   *        (frame_rotation_half_vector(), cayley_factor())
   * @param dt time step [s]
   */
  inline ContactKinematics
  compute_contact_kinematics(const Eigen::Vector3d &branch,
                             const Eigen::Vector3d &normal,
                             const double           distance,
                             const Eigen::Vector3d &relative_velocity,
                             const Eigen::Vector3d &angular_velocity_1,
                             const Eigen::Vector3d &angular_velocity_2,
                             const double           radius_1,
                             const double           radius_2,
                             const Eigen::Vector3d &frame_half_vector,
                             const double           frame_factor,
                             const double           dt)
  {
    ContactKinematics k;
    k.normal  = normal;
    k.overlap = radius_1 + radius_2 - distance;
    k.lever_1 = (radius_1 - 0.5 * k.overlap) * k.normal;
    k.lever_2 = k.lever_1 - branch;
    const Eigen::Vector3d contact_velocity =
      relative_velocity + angular_velocity_2.cross(k.lever_2) -
      angular_velocity_1.cross(k.lever_1);
    const Eigen::Vector3d increment = contact_velocity * dt;
    k.normal_increment              = increment.dot(k.normal);
    k.shear_increment               = increment - k.normal_increment * k.normal;
    const Eigen::Vector3d rotation =
      (angular_velocity_2 - angular_velocity_1) * dt;
    k.twisting_increment = rotation.dot(k.normal);
    k.rolling_increment  = rotation - k.twisting_increment * k.normal;
    k.frame_rotation     = cayley_rotation(frame_half_vector, frame_factor);
    return k;
  }

  /** Kinematics of a pair (spec K1-K6), the normal computed from @p branch. */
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
    const double          distance = branch.norm();
    const Eigen::Vector3d normal   = branch / distance;
    const Eigen::Vector3d q        = frame_rotation_half_vector(
      old_normal,
      normal,
      0.5 * dt * (angular_velocity_1 + angular_velocity_2).dot(normal));
    return compute_contact_kinematics(branch,
                                      normal,
                                      distance,
                                      relative_velocity,
                                      angular_velocity_1,
                                      angular_velocity_2,
                                      radius_1,
                                      radius_2,
                                      q,
                                      cayley_factor(q),
                                      dt);
  }

  /**
   * Carry a tangential vector with the contact frame (spec K7, 2.6): apply
   * the frame rotation and project onto the new tangent plane (removing
   * round-off drift only, since the rotation is orthogonal).
   */
  inline Eigen::Vector3d
  rotate_tangential(const Eigen::Vector3d   &vector,
                    const ContactKinematics &kinematics)
  {
    Eigen::Vector3d rotated = kinematics.frame_rotation * vector;
    rotated -= rotated.dot(kinematics.normal) * kinematics.normal;
    return rotated;
  }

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

  /** Scale @p vector to magnitude at most @p limit >= 0. */
  inline void
  cap_magnitude(Eigen::Vector3d &vector, const double limit)
  {
    const double magnitude_squared = vector.squaredNorm();
    if (magnitude_squared > limit * limit)
      vector *= limit / std::sqrt(magnitude_squared);
  }

  /**
   * The particle (unbonded) interaction of He et al. (2024) eqs. 1-4 with
   * van der Waals attraction and Jiang et al. (2015) rolling/twisting limits.
   */
  template <class Features>
  struct ParticleInteractionLaw
  {
    /**
     * New force and history for a pair in contact (kinematics.overlap >= 0).
     * For overlap < 0 the interaction does not exist: callers reset the
     * history (spec P4).
     */
    static ParticleContactResult
    compute(const ContactParameters      &parameters,
            const PairStiffness          &stiffness,
            const ContactKinematics      &kinematics,
            const ParticleContactHistory &old_history) noexcept
    {
      ParticleContactResult result;
      // k_n delta_n = F_n^p + F_v is the base of every limit (spec V3).
      const double limit_base = stiffness.normal * kinematics.overlap;
      result.force.normal_force =
        Features::adhesion ? limit_base - parameters.van_der_waals_force :
                             limit_base;

      // Eq. 2 with Coulomb limit.
      Eigen::Vector3d shear =
        rotate_tangential(old_history.shear_force, kinematics) -
        stiffness.shear * kinematics.shear_increment;
      cap_magnitude(shear, parameters.friction_coefficient * limit_base);
      result.history.shear_force = shear;
      result.force.shear_force   = shear;

      if constexpr (Features::rolling)
        {
          // Eq. 3, limit 0.25 zeta_c R_c (F_n^p + F_v).
          Eigen::Vector3d rolling =
            rotate_tangential(old_history.rolling_moment, kinematics) -
            stiffness.rolling * kinematics.rolling_increment;
          cap_magnitude(rolling,
                        0.25 * parameters.crushing_parameter *
                          stiffness.contact_radius * limit_base);
          // Eq. 4, limit 0.65 mu R_c (F_n^p + F_v).
          double twisting = old_history.twisting_moment -
                            stiffness.twisting * kinematics.twisting_increment;
          const double twisting_limit = 0.65 * parameters.friction_coefficient *
                                        stiffness.contact_radius * limit_base;
          if (std::abs(twisting) > twisting_limit)
            twisting = std::copysign(twisting_limit, twisting);
          result.history.rolling_moment  = rolling;
          result.history.twisting_moment = twisting;
          result.force.moment = rolling + twisting * kinematics.normal;
        }
      return result;
    }
  };

  /**
   * The cementation bond of He et al. (2024) eqs. 7-16: elastic until the
   * Shen et al. (2016) envelope is reached, then removed (spec C3).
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
      BondResult   result;
      BondHistory &h = result.history;
      h.normal_force = old_history.normal_force -
                       bond.normal_stiffness * kinematics.normal_increment;
      h.shear_force = rotate_tangential(old_history.shear_force, kinematics) -
                      bond.shear_stiffness * kinematics.shear_increment;
      h.rolling_moment =
        rotate_tangential(old_history.rolling_moment, kinematics) -
        bond.rolling_stiffness * kinematics.rolling_increment;
      h.twisting_moment =
        old_history.twisting_moment -
        bond.twisting_stiffness * kinematics.twisting_increment;

      if (fails(parameters, bond, h))
        {
          result.broken  = true;
          result.history = BondHistory();
          return result;
        }
      result.force.normal_force = h.normal_force;
      result.force.shear_force  = h.shear_force;
      result.force.moment =
        h.rolling_moment + h.twisting_moment * kinematics.normal;
      return result;
    }

    /**
     * Failure test of spec F6: crushing (f_n >= 1), tension (f_n <= 0), or the
     * eq. 16 surface reached. The transcendental shape function is evaluated
     * only when the cheap lower bound f (1 - f) <= f (ln 1/f)^{3/5} cannot
     * exclude failure.
     */
    static bool
    fails(const ContactParameters &parameters,
          const BondProperties    &bond,
          const BondHistory       &h) noexcept
    {
      (void)parameters; // the envelope constants are folded into @p bond
      const double f_n =
        (h.normal_force + bond.tensile_capacity) * bond.inverse_capacity_range;
      if (!(f_n > 0. && f_n < 1.))
        return true;
      // Eq. 16 written as Q >= g(f_n)^2 with g = f (ln 1/f)^{3/5}.
      const double load =
        h.shear_force.squaredNorm() * bond.shear_factor +
        h.rolling_moment.squaredNorm() * bond.rolling_factor +
        h.twisting_moment * h.twisting_moment * bond.twisting_factor;
      const double lower_bound = f_n * (1. - f_n);
      if (load < lower_bound * lower_bound)
        return false;
      const double g = bond_envelope_shape(f_n);
      return load >= g * g;
    }
  };

  /**
   * The whole contact of spec 1.7: particle interaction while the spheres
   * touch (spec P4: switched off with its history reset when they do not) in
   * parallel with an intact bond (spec C1). @p bond is nullptr for a pair
   * without an intact bond.
   */
  template <class Features>
  struct BondedRollingTwistingLaw
  {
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
      Result result;
      if (kinematics.overlap >= 0.)
        {
          const ParticleContactResult particle =
            ParticleInteractionLaw<Features>::compute(parameters,
                                                      stiffness,
                                                      kinematics,
                                                      old_particle_history);
          result.force            = particle.force;
          result.particle_history = particle.history;
          result.touching         = true;
        }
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

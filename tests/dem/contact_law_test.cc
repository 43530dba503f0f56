// Unit tests of the bonded contact law against the numbers of
// docs/model.md section 0 (numbers in docs/verification.md), and single-contact loading
// paths driven through BondedRollingTwistingLaw::compute.
#include "contact_kinematics.h"
#include "dem/laws/bonded_rolling_twisting.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace femxdem::dem;

namespace
{
  using FullLaw = BondedRollingTwistingLaw<ContactFeatures<true, true, true>>;

  constexpr double R10 = 10e-6;

  // 4 significant digits.
  void
  expect_4_digits(const double actual, const double expected)
  {
    EXPECT_NEAR(actual, expected, 5e-4 * std::abs(expected))
      << "actual " << actual << " expected " << expected;
  }

  // Kinematics of a pair along x with prescribed increments.
  ContactKinematics
  kinematics_along_x(const double           overlap,
                     const double           normal_increment,
                     const Eigen::Vector3d &shear_increment,
                     const Eigen::Vector3d &rolling_increment,
                     const double           twisting_increment)
  {
    // Equal spheres of R10: each lever reaches the middle of the overlap.
    const Eigen::Vector3d lever =
      (R10 - 0.5 * overlap) * Eigen::Vector3d::UnitX();
    return femxdem::testing::kinematics_along_x(overlap,
                                                normal_increment,
                                                shear_increment,
                                                rolling_increment,
                                                twisting_increment,
                                                lever,
                                                -lever);
  }
} // namespace

TEST(BondedContactLaw, ParticleStiffnessesMatchSpec)
{
  const ContactParameters p;
  const PairStiffness     k = pair_stiffness(p, R10, R10);
  expect_4_digits(k.normal, 1.2566e4);
  expect_4_digits(k.shear, 8378.);
  expect_4_digits(k.contact_radius, 2.1e-6);
  expect_4_digits(k.rolling, 1.385e-8);
  expect_4_digits(k.twisting, 1.847e-8);
}

TEST(BondedContactLaw, BondStiffnessThinAndThickMatchSpec)
{
  const ContactParameters p;
  const BondProperties    thin = bond_properties(p, R10, R10, 0.);
  expect_4_digits(thin.radius, 3.5e-6);
  expect_4_digits(thin.normal_stiffness, 362.1);
  expect_4_digits(thin.shear_stiffness, 181.0);
  expect_4_digits(thin.rolling_stiffness, 1.109e-9);
  expect_4_digits(thin.twisting_stiffness, 1.109e-9);

  const BondCompliances c = bond_compliances(p, R10, 3.5e-6, 0.35e-6);
  expect_4_digits(c.core, 1.217e-3);
  expect_4_digits(c.cap, 1.639e-4);
  expect_4_digits(c.layer, 1.137e-4);

  const BondProperties thick = bond_properties(p, R10, R10, 0.35e-6);
  expect_4_digits(thick.normal_stiffness, 334.5);
  expect_4_digits(thick.shear_stiffness, 167.3);
  expect_4_digits(thick.rolling_stiffness, 1.024e-9);
  // An overlapping pair gets a thin bond (h0 = 0).
  EXPECT_EQ(bond_properties(p, R10, R10, -1e-8).normal_stiffness,
            thin.normal_stiffness);
}

TEST(BondedContactLaw, UnitModulusRatioGivesParallelBondLimit)
{
  ContactParameters p;
  p.bond_modulus_reduction = 1.;
  const BondProperties b   = bond_properties(p, R10, R10, 0.);
  expect_4_digits(b.normal_stiffness,
                  p.bond_modulus * M_PI * 3.5e-6 * 3.5e-6 / (2. * R10));
  expect_4_digits(b.normal_stiffness, 384.85);
}

TEST(BondedContactLaw, StrengthsMatchSpec)
{
  ContactParameters    p;
  const BondProperties b1   = bond_properties(p, R10, R10, 0.);
  const double         area = M_PI * b1.radius * b1.radius;
  expect_4_digits(b1.compressive_capacity / (5e6 * area), 1.727);
  expect_4_digits(b1.compressive_capacity, 3.324e-4);
  expect_4_digits(b1.tensile_capacity, 1.924e-5);
  const BondStrengths s1 = bond_strengths(p, b1, 0.);
  expect_4_digits(s1.shear, 1.825e-5);
  expect_4_digits(s1.rolling, 3.832e-11);
  expect_4_digits(s1.twisting, 4.598e-11);

  const BondProperties thick = bond_properties(p, R10, R10, 0.35e-6);
  expect_4_digits(thick.compressive_capacity / (5e6 * area), 1.668);
  expect_4_digits(thick.compressive_capacity, 3.209e-4);
  expect_4_digits(bond_strengths(p, thick, 0.).shear, 1.812e-5);

  p.bond_compressive_strength = 25e6;
  const BondProperties b2     = bond_properties(p, R10, R10, 0.);
  expect_4_digits(b2.compressive_capacity, 1.662e-3);
  expect_4_digits(b2.tensile_capacity, 9.621e-5);
  const BondStrengths s2 = bond_strengths(p, b2, 0.);
  expect_4_digits(s2.shear, 9.123e-5);
  expect_4_digits(s2.rolling, 1.916e-10);
  expect_4_digits(s2.twisting, 2.299e-10);
}

TEST(BondedContactLaw, UnequalPairMatchesSpec)
{
  const ContactParameters p;
  const double            r1 = 7.5e-6, r2 = 12.5e-6;
  expect_4_digits(common_radius(r1, r2), 9.375e-6);
  const BondProperties b = bond_properties(p, r1, r2, 0.);
  expect_4_digits(b.radius, 3.281e-6);
  const BondCompliances c = bond_compliances(p, r1, b.radius, 0.);
  expect_4_digits(c.core, 9.969e-4);
  expect_4_digits(c.cap, 2.218e-4);
  expect_4_digits(b.normal_stiffness, 319.3);
  expect_4_digits(b.shear_stiffness, 159.7);
  expect_4_digits(b.compressive_capacity, 2.921e-4);
}

TEST(BondedContactLaw, EnvelopeShapePeak)
{
  const double f_peak = std::exp(-0.6);
  expect_4_digits(f_peak, 0.5488);
  expect_4_digits(bond_envelope_shape(f_peak), 0.4039);
  EXPECT_LT(bond_envelope_shape(f_peak * 1.01), bond_envelope_shape(f_peak));
  EXPECT_LT(bond_envelope_shape(f_peak * 0.99), bond_envelope_shape(f_peak));
  // The cheap lower bound used to skip the transcendental test.
  for (double f = 0.001; f < 1.; f += 0.001)
    EXPECT_LE(f * (1. - f), bond_envelope_shape(f) * (1. + 1e-12));
  // f_n at F_n^b = 0 (spec section 0).
  const ContactParameters p;
  const BondProperties    b = bond_properties(p, R10, R10, 0.);
  expect_4_digits(b.tensile_capacity /
                    (b.tensile_capacity + b.compressive_capacity),
                  0.05473);
}

TEST(BondedContactLaw, PureTensionBreaksAtTensileCapacity)
{
  const ContactParameters p;
  const PairStiffness     k    = pair_stiffness(p, R10, R10);
  const BondProperties    b    = bond_properties(p, R10, R10, 0.);
  const double            step = 1e-11; // opening per step [m]
  BondHistory             bond;
  ParticleContactHistory  particle;
  double                  overlap    = 0.;
  double                  last_force = 0.;
  bool                    broken     = false;
  for (int i = 0; i < 100000 && !broken; ++i)
    {
      overlap -= step;
      const auto r =
        FullLaw::compute(p,
                         k,
                         kinematics_along_x(overlap,
                                            step,
                                            Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::Zero(),
                                            0.),
                         particle,
                         &b,
                         bond);
      EXPECT_FALSE(r.touching);
      if (r.bond_broken)
        {
          broken = true;
          EXPECT_EQ(r.force.normal_force, 0.);
        }
      else
        last_force = r.force.normal_force;
      bond     = r.bond_history;
      particle = r.particle_history;
    }
  ASSERT_TRUE(broken);
  EXPECT_NEAR(last_force, -b.tensile_capacity, b.normal_stiffness * step);
}

TEST(BondedContactLaw, PureShearBreaksAtShearStrength)
{
  const ContactParameters p;
  const PairStiffness     k    = pair_stiffness(p, R10, R10);
  const BondProperties    b    = bond_properties(p, R10, R10, 0.);
  const double            step = 1e-12;
  BondHistory             bond;
  double                  last_shear = 0.;
  bool                    broken     = false;
  // Gap of 1 nm: the particle interaction is off, the bond alone is sheared.
  for (int i = 0; i < 1000000 && !broken; ++i)
    {
      const auto r =
        FullLaw::compute(p,
                         k,
                         kinematics_along_x(-1e-9,
                                            0.,
                                            step * Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::Zero(),
                                            0.),
                         {},
                         &b,
                         bond);
      broken = r.bond_broken;
      if (!broken)
        last_shear = r.force.shear_force.norm();
      bond = r.bond_history;
    }
  ASSERT_TRUE(broken);
  EXPECT_NEAR(last_shear,
              bond_strengths(p, b, 0.).shear,
              b.shear_stiffness * step * 1.001);
}

TEST(BondedContactLaw, ShearAndRollingFailOnEquation16Ellipse)
{
  const ContactParameters p;
  const PairStiffness     k = pair_stiffness(p, R10, R10);
  const BondProperties    b = bond_properties(p, R10, R10, 0.);
  const BondStrengths     s = bond_strengths(p, b, 0.);
  for (const double angle : {0.2, 0.5, 0.785, 1.1, 1.4})
    {
      // Proportional path: F_s/R_s = cos(angle) t, M_r/R_r = sin(angle) t.
      const int    n       = 20000;
      const double d_shear = std::cos(angle) * s.shear / b.shear_stiffness / n;
      const double d_roll =
        std::sin(angle) * s.rolling / b.rolling_stiffness / n;
      BondHistory bond;
      int         failed_at = -1;
      for (int i = 1; i <= 2 * n && failed_at < 0; ++i)
        {
          const auto r = FullLaw::compute(
            p,
            k,
            kinematics_along_x(-1e-9,
                               0.,
                               d_shear * Eigen::Vector3d::UnitZ(),
                               d_roll * Eigen::Vector3d::UnitY(),
                               0.),
            {},
            &b,
            bond);
          if (r.bond_broken)
            failed_at = i;
          bond = r.bond_history;
        }
      // The path reaches the ellipse at t = 1, i.e. after n steps (n + 1
      // when round-off leaves the sum of squares just below 1).
      EXPECT_GE(failed_at, n) << "angle " << angle;
      EXPECT_LE(failed_at, n + 1) << "angle " << angle;
    }
}

TEST(BondedContactLaw, ForceDropsToParticlePartAfterFailure)
{
  const ContactParameters p;
  const PairStiffness     k       = pair_stiffness(p, R10, R10);
  const BondProperties    b       = bond_properties(p, R10, R10, 0.);
  const double            overlap = 2e-9;
  BondHistory             bond;
  ParticleContactHistory  particle;
  const double            step   = 1e-11;
  bool                    broken = false;
  for (int i = 0; i < 100000 && !broken; ++i)
    {
      const auto r =
        FullLaw::compute(p,
                         k,
                         kinematics_along_x(overlap,
                                            0.,
                                            step * Eigen::Vector3d::UnitY(),
                                            Eigen::Vector3d::Zero(),
                                            0.),
                         particle,
                         &b,
                         bond);
      EXPECT_TRUE(r.touching);
      if (r.bond_broken)
        {
          broken = true;
          // Only the particle part remains: F_n = k_n delta - F_v and a
          // shear force at the Coulomb limit.
          EXPECT_DOUBLE_EQ(r.force.normal_force,
                           k.normal * overlap - p.van_der_waals_force);
          EXPECT_NEAR(r.force.shear_force.norm(),
                      p.friction_coefficient * k.normal * overlap,
                      1e-15);
        }
      bond     = r.bond_history;
      particle = r.particle_history;
    }
  EXPECT_TRUE(broken);
}

TEST(BondedContactLaw, AdhesiveContactCapacityAndCoulombLimit)
{
  const ContactParameters p;
  const PairStiffness     k = pair_stiffness(p, R10, R10);
  // Touching at zero overlap: tensile force F_v.
  auto r = FullLaw::compute(p,
                            k,
                            kinematics_along_x(0.,
                                               0.,
                                               Eigen::Vector3d::Zero(),
                                               Eigen::Vector3d::Zero(),
                                               0.),
                            {},
                            nullptr,
                            {});
  EXPECT_TRUE(r.touching);
  EXPECT_DOUBLE_EQ(r.force.normal_force, -p.van_der_waals_force);
  // Any separation: no force, history reset.
  ParticleContactHistory loaded;
  loaded.shear_force = Eigen::Vector3d(0., 1e-6, 0.);
  r                  = FullLaw::compute(p,
                       k,
                       kinematics_along_x(-1e-12,
                                          0.,
                                          Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d::Zero(),
                                          0.),
                       loaded,
                       nullptr,
                       {});
  EXPECT_FALSE(r.touching);
  EXPECT_EQ(r.force.normal_force, 0.);
  EXPECT_EQ(r.particle_history.shear_force.norm(), 0.);
  // Coulomb limit mu k_n delta (= mu (F_n^p + F_v)).
  const double           overlap = 1e-9;
  ParticleContactHistory h;
  for (int i = 0; i < 1000; ++i)
    {
      r = FullLaw::compute(p,
                           k,
                           kinematics_along_x(overlap,
                                              0.,
                                              1e-12 * Eigen::Vector3d::UnitZ(),
                                              Eigen::Vector3d::Zero(),
                                              0.),
                           h,
                           nullptr,
                           {});
      h = r.particle_history;
    }
  EXPECT_NEAR(r.force.shear_force.norm(),
              p.friction_coefficient * k.normal * overlap,
              1e-15);
  EXPECT_LT(r.force.shear_force.z(), 0.); // resists the motion of 2
}

TEST(BondedContactLaw, RollingAndTwistingSaturateAtLimits)
{
  const ContactParameters p;
  const PairStiffness     k       = pair_stiffness(p, R10, R10);
  const double            overlap = 1e-9;
  ParticleContactHistory  h;
  FullLaw::Result         r;
  for (int i = 0; i < 2000; ++i)
    {
      r = FullLaw::compute(p,
                           k,
                           kinematics_along_x(overlap,
                                              0.,
                                              Eigen::Vector3d::Zero(),
                                              1e-5 * Eigen::Vector3d::UnitY(),
                                              1e-5),
                           h,
                           nullptr,
                           {});
      h = r.particle_history;
    }
  const double base = k.normal * overlap;
  EXPECT_NEAR(h.rolling_moment.norm(),
              0.25 * 2.1 * 2.1e-6 * base,
              1e-12 * 0.25 * 2.1 * 2.1e-6 * base);
  EXPECT_NEAR(std::abs(h.twisting_moment),
              0.65 * 0.5 * 2.1e-6 * base,
              1e-12 * 0.65 * 0.5 * 2.1e-6 * base);
  EXPECT_LT(h.twisting_moment, 0.);
  // Elastic before the limit: one increment gives -k_r dtheta.
  const auto first =
    FullLaw::compute(p,
                     k,
                     kinematics_along_x(overlap,
                                        0.,
                                        Eigen::Vector3d::Zero(),
                                        1e-9 * Eigen::Vector3d::UnitY(),
                                        0.),
                     {},
                     nullptr,
                     {});
  EXPECT_DOUBLE_EQ(first.force.moment.y(), -k.rolling * 1e-9);
}

TEST(BondedContactLaw, NoRollingFeatureSkipsMoments)
{
  using NoRolling =
    BondedRollingTwistingLaw<ContactFeatures<false, false, false>>;
  const ContactParameters p;
  const PairStiffness     k = pair_stiffness(p, R10, R10);
  const auto              r =
    NoRolling::compute(p,
                       k,
                       kinematics_along_x(1e-9,
                                          0.,
                                          Eigen::Vector3d::Zero(),
                                          1e-5 * Eigen::Vector3d::UnitY(),
                                          1e-5),
                       {},
                       nullptr,
                       {});
  EXPECT_EQ(r.force.moment.norm(), 0.);
  EXPECT_DOUBLE_EQ(r.force.normal_force, k.normal * 1e-9); // no F_v
}

TEST(BondedContactLaw, RigidRotationIsObjective)
{
  // A loaded, bonded pair rotated rigidly keeps its forces in the body frame.
  const ContactParameters p;
  const PairStiffness     k        = pair_stiffness(p, R10, R10);
  const BondProperties    b        = bond_properties(p, R10, R10, 0.);
  const double            distance = 2 * R10 - 1e-9;
  Eigen::Vector3d         branch   = distance * Eigen::Vector3d::UnitX();
  Eigen::Vector3d         normal   = Eigen::Vector3d::UnitX();
  // Load: shear in y, rolling about z, by one-step increments.
  ParticleContactHistory particle;
  particle.shear_force    = Eigen::Vector3d(0., -3e-6, 1e-6);
  particle.rolling_moment = Eigen::Vector3d(0., 2e-12, -1e-12);
  BondHistory bond;
  bond.normal_force   = -2e-6;
  bond.shear_force    = Eigen::Vector3d(0., 4e-6, 0.);
  bond.rolling_moment = Eigen::Vector3d(0., 0., 5e-12);

  const Eigen::Vector3d omega =
    Eigen::Vector3d(0.3, 0.5, 1.).normalized() * 1e3;
  const double                 dt        = 1e-6; // 1e-3 rad per step
  const int                    n         = 1571; // ~ pi/2
  const ParticleContactHistory particle0 = particle;
  const BondHistory            bond0     = bond;
  for (int i = 0; i < n; ++i)
    {
      const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(omega.norm() * dt, omega.normalized())
          .toRotationMatrix();
      const Eigen::Vector3d new_branch = rotation * branch;
      // Velocities of the two centres in a rigid rotation about centre 1.
      const Eigen::Vector3d   relative_velocity = omega.cross(new_branch);
      const ContactKinematics kin =
        compute_contact_kinematics(new_branch,
                                   relative_velocity,
                                   omega,
                                   omega,
                                   R10,
                                   R10,
                                   normal,
                                   dt);
      const auto r = FullLaw::compute(p, k, kin, particle, &b, bond);
      ASSERT_FALSE(r.bond_broken);
      particle = r.particle_history;
      bond     = r.bond_history;
      branch   = new_branch;
      normal   = kin.normal;
    }
  const Eigen::Matrix3d total =
    Eigen::AngleAxisd(omega.norm() * dt * n, omega.normalized())
      .toRotationMatrix();
  auto expect_rotated = [&](const Eigen::Vector3d &now,
                            const Eigen::Vector3d &before) {
    EXPECT_LT((now - total * before).norm(), 1e-5 * before.norm())
      << now.transpose() << " vs " << (total * before).transpose();
  };
  expect_rotated(particle.shear_force, particle0.shear_force);
  expect_rotated(particle.rolling_moment, particle0.rolling_moment);
  expect_rotated(bond.shear_force, bond0.shear_force);
  expect_rotated(bond.rolling_moment, bond0.rolling_moment);
  EXPECT_NEAR(bond.normal_force, bond0.normal_force, 1e-12 * 2e-6);
}

TEST(BondedContactLaw, KernelLayoutsMatchTheStructs)
{
  // The kernel (bonded_rolling_twisting_kernel.h) reads and writes the
  // engine's history arrays through named field positions; the structs hold
  // Eigen vectors, so their positions are checked here rather than by
  // offsetof.
  const auto position = [](const void *base, const void *field) {
    return std::size_t(static_cast<const char *>(field) -
                       static_cast<const char *>(base)) /
           sizeof(double);
  };
  using PH = lanes::ParticleHistoryLayout;
  ParticleContactHistory p;
  EXPECT_EQ(position(&p, p.shear_force.data()), std::size_t(PH::shear_force));
  EXPECT_EQ(position(&p, p.rolling_moment.data()),
            std::size_t(PH::rolling_moment));
  EXPECT_EQ(position(&p, &p.twisting_moment), std::size_t(PH::twisting_moment));
  using BH = lanes::BondHistoryLayout;
  BondHistory b;
  EXPECT_EQ(position(&b, &b.normal_force), std::size_t(BH::normal_force));
  EXPECT_EQ(position(&b, b.shear_force.data()), std::size_t(BH::shear_force));
  EXPECT_EQ(position(&b, b.rolling_moment.data()),
            std::size_t(BH::rolling_moment));
  EXPECT_EQ(position(&b, &b.twisting_moment), std::size_t(BH::twisting_moment));
}

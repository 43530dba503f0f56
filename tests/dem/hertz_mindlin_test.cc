// Unit tests of the Hertz-Mindlin contact law (docs/model.md §1.10, HM1-HM6):
// its pair constants and single contacts against the closed forms, and the
// engine running it: every contact force of a compacted packing is the Hertz
// force of its overlap, the 2- and 4-lane kernels give the one-lane state
// bitwise, and bonds and energy tracking are refused.
#include "contact_kinematics.h"
#include "dem/assert.h"
#include "dem/contact_parameters.h"
#include "dem/laws/contact_law.h"
#include "dem/laws/hertz_mindlin.h"
#include "dem/rve.h"
#include "dem/sample_generation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace femxdem::dem;

namespace
{
  using Law = HertzMindlinLaw<ContactFeatures<false, true, true>>;

  constexpr double R1 = 10e-6, R2 = 20e-6;

  ContactParameters
  hertz_parameters()
  {
    ContactParameters c;
    c.law           = ContactLaw::hertz_mindlin;
    c.young_modulus = 70e9;
    c.poisson_ratio = 0.25;
    return c;
  }

  // Closed forms of HM1-HM3 for R1, R2 (E* = 70e9 / (2 (1 - 1/16)),
  // G* = (70e9 / 2.5) / (2 x 1.75) = 8e9).
  constexpr double r_star = R1 * R2 / (R1 + R2);
  constexpr double e_star = 70e9 / (2. * (1. - 0.0625));
  constexpr double g_star = 8e9;

  ContactKinematics
  along_x(const double           overlap,
          const Eigen::Vector3d &shear_increment,
          const Eigen::Vector3d &rolling_increment,
          const double           twisting_increment)
  {
    return femxdem::testing::kinematics_along_x(overlap,
                                                0.,
                                                shear_increment,
                                                rolling_increment,
                                                twisting_increment,
                                                Eigen::Vector3d(R1, 0., 0.),
                                                Eigen::Vector3d(-R2, 0., 0.));
  }

  void
  expect_relative(const double actual, const double expected, const double tol)
  {
    EXPECT_NEAR(actual, expected, tol * std::abs(expected))
      << "actual " << actual << " expected " << expected;
  }
} // namespace

TEST(HertzMindlin, PairConstantsAreTheClosedForms)
{
  const ContactParameters c = hertz_parameters();
  const PairStiffness     k = pair_constants(c, R1, R2);
  expect_relative(k.normal, 2. * e_star * std::sqrt(r_star), 1e-15);
  expect_relative(k.shear, 8. * g_star * std::sqrt(r_star), 1e-15);
  const double rc = c.shape_factor * 2. * r_star;
  expect_relative(k.contact_radius, rc, 1e-15);
  expect_relative(k.rolling, 0.25 * k.normal * rc * rc, 1e-15);
  expect_relative(k.twisting, 0.5 * k.shear * rc * rc, 1e-15);
  // At overlap delta the stiffnesses are the constants times sqrt(delta);
  // apart they vanish; the bonded law's constants are its stiffnesses.
  const PairStiffness at = stiffness_at(c.law, k, 4e-8);
  expect_relative(at.normal, k.normal * 2e-4, 1e-15);
  expect_relative(at.twisting, k.twisting * 2e-4, 1e-15);
  EXPECT_EQ(stiffness_at(c.law, k, -1e-9).shear, 0.);
  ContactParameters bonded;
  EXPECT_EQ(
    stiffness_at(bonded.law, pair_constants(bonded, R1, R2), 1e-7).normal,
    pair_stiffness(bonded, R1, R2).normal);
}

TEST(HertzMindlin, NormalForceIsHertz)
{
  const ContactParameters c     = hertz_parameters();
  const PairStiffness     k     = pair_constants(c, R1, R2);
  const double            delta = 1e-7;
  const double            hertz =
    4. / 3. * e_star * std::sqrt(r_star) * std::pow(delta, 1.5);
  const ParticleContactResult r = Law::compute(
    c,
    k,
    along_x(delta, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.),
    ParticleContactHistory());
  // F_n = (4/3) E* sqrt(R*) delta^{3/2} - F_v (HM1).
  expect_relative(r.force.normal_force, hertz - c.van_der_waals_force, 1e-13);
  EXPECT_EQ(r.force.shear_force.norm(), 0.);
  // Twice the overlap: 2^{3/2} the Hertz part (not twice: nonlinear).
  const ParticleContactResult r2 = Law::compute(
    c,
    k,
    along_x(2. * delta, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.),
    ParticleContactHistory());
  expect_relative(r2.force.normal_force + c.van_der_waals_force,
                  std::pow(2., 1.5) * hertz,
                  1e-13);
}

TEST(HertzMindlin, TangentialSpringIsMindlinUpToCoulomb)
{
  const ContactParameters c     = hertz_parameters();
  const PairStiffness     k     = pair_constants(c, R1, R2);
  const double            delta = 1e-7;
  const double            hertz =
    4. / 3. * e_star * std::sqrt(r_star) * std::pow(delta, 1.5);
  const double k_t = 8. * g_star * std::sqrt(r_star * delta);
  // A small increment: F_s = -k_t du, k_t = 8 G* sqrt(R* delta) (HM3).
  const Eigen::Vector3d du(0., 1e-12, 0.);
  ParticleContactResult r =
    Law::compute(c,
                 k,
                 along_x(delta, du, Eigen::Vector3d::Zero(), 0.),
                 ParticleContactHistory());
  expect_relative(r.history.shear_force[1], -k_t * 1e-12, 1e-13);
  EXPECT_LT(r.history.shear_force.norm(), c.friction_coefficient * hertz);
  // Incremental: a second equal increment doubles it.
  const ParticleContactResult r2 =
    Law::compute(c,
                 k,
                 along_x(delta, du, Eigen::Vector3d::Zero(), 0.),
                 r.history);
  expect_relative(r2.history.shear_force[1], -2. * k_t * 1e-12, 1e-13);
  // A large one slides at mu (F_n + F_v) (HM5).
  r = Law::compute(
    c,
    k,
    along_x(delta, Eigen::Vector3d(0., 0., 1e-6), Eigen::Vector3d::Zero(), 0.),
    ParticleContactHistory());
  expect_relative(r.history.shear_force.norm(),
                  c.friction_coefficient * hertz,
                  1e-13);
  EXPECT_LT(r.history.shear_force[2], 0.);
}

TEST(HertzMindlin, RollingAndTwistingLimits)
{
  const ContactParameters c     = hertz_parameters();
  const PairStiffness     k     = pair_constants(c, R1, R2);
  const double            delta = 1e-7;
  const double            hertz =
    4. / 3. * e_star * std::sqrt(r_star) * std::pow(delta, 1.5);
  const double rc = c.shape_factor * 2. * r_star;
  // Small rotations: k_r = 0.25 k_n R_c^2, k_w = 0.5 k_t R_c^2 (HM4).
  const double          k_n = 2. * e_star * std::sqrt(r_star * delta);
  const double          k_t = 8. * g_star * std::sqrt(r_star * delta);
  ParticleContactResult r   = Law::compute(c,
                                         k,
                                         along_x(delta,
                                                 Eigen::Vector3d::Zero(),
                                                 Eigen::Vector3d(0., 1e-9, 0.),
                                                 1e-9),
                                         ParticleContactHistory());
  expect_relative(r.history.rolling_moment[1],
                  -0.25 * k_n * rc * rc * 1e-9,
                  1e-13);
  expect_relative(r.history.twisting_moment,
                  -0.5 * k_t * rc * rc * 1e-9,
                  1e-13);
  // Large ones: 0.25 zeta_c R_c (F_n + F_v) and 0.65 mu R_c (F_n + F_v).
  r = Law::compute(
    c,
    k,
    along_x(delta, Eigen::Vector3d::Zero(), Eigen::Vector3d(0., 0.1, 0.), -0.1),
    ParticleContactHistory());
  expect_relative(r.history.rolling_moment.norm(),
                  0.25 * c.crushing_parameter * rc * hertz,
                  1e-13);
  expect_relative(r.history.twisting_moment,
                  0.65 * c.friction_coefficient * rc * hertz,
                  1e-13);
}

TEST(HertzMindlin, NoInteractionApart)
{
  const ContactParameters c = hertz_parameters();
  ParticleContactHistory  old;
  old.shear_force               = Eigen::Vector3d(0., 1e-3, 0.);
  const ParticleContactResult r = Law::compute(
    c,
    pair_constants(c, R1, R2),
    along_x(-1e-9, Eigen::Vector3d(0., 1e-9, 0.), Eigen::Vector3d::Zero(), 0.),
    old);
  EXPECT_EQ(r.force.normal_force, 0.);
  EXPECT_EQ(r.history.shear_force.norm(), 0.);
  EXPECT_EQ(r.force.moment.norm(), 0.);
}

TEST(HertzMindlin, NamesAndParametersAreChecked)
{
  EXPECT_EQ(parse_contact_law("hertz mindlin"), ContactLaw::hertz_mindlin);
  EXPECT_EQ(parse_contact_law(to_string(ContactLaw::bonded_rolling_twisting)),
            ContactLaw::bonded_rolling_twisting);
  EXPECT_THROW(parse_contact_law("hertz"), Error);
  ContactParameters c = hertz_parameters();
  c.poisson_ratio     = 0.5;
  EXPECT_THROW(c.validate(), Error);
  c.poisson_ratio = 0.25;
  c.young_modulus = 0.;
  EXPECT_THROW(c.validate(), Error);
}

// The engine with the Hertz-Mindlin law: a gas compacted to 50 kPa; every
// active pair's normal force is the Hertz force of its overlap (through the
// engine's kinematics, pair constants and kernel); sheared, the 2- and
// 4-lane kernels give the one-lane state bitwise, with and without rolling
// and adhesion; no bonds can be installed and energy tracking is refused.
TEST(HertzMindlin, EngineForcesAreHertzAndLanesAgreeBitwise)
{
  RveParameters parameters;
  parameters.contact = hertz_parameters();
  GasParameters gas;
  gas.n_particles = 150;
  PeriodicRve packing(parameters, generate_periodic_gas(gas, parameters));
  ASSERT_TRUE(
    compact_isotropically(packing, 50e3, 1000., 0.02, 1e-2, 300000).converged);
  EXPECT_NEAR(-packing.measurements().stress.trace() / 3., 50e3, 0.05 * 50e3);
  EXPECT_EQ(packing.state().bonds.size(), 0u);

  // The stored forces are those of the last evaluation, before the last
  // move: evaluate them at the current positions.
  packing.refresh_measurements();
  const RveState &s       = packing.state();
  std::size_t     checked = 0;
  for (std::size_t k = 0; k < s.pairs.size(); ++k)
    {
      if (!s.pair_active[k])
        continue;
      const std::uint32_t   i      = key_first(s.pairs.keys[k]);
      const std::uint32_t   j      = key_second(s.pairs.keys[k]);
      const Eigen::Vector3d branch = s.particles.position[j] -
                                     s.particles.position[i] +
                                     s.cell.h * s.pairs.image_shift[k];
      const double ri = s.particles.radius[i], rj = s.particles.radius[j];
      const double delta = ri + rj - branch.norm();
      ASSERT_GE(delta, 0.);
      const double rs = ri * rj / (ri + rj);
      const double hertz =
        4. / 3. * e_star * std::sqrt(rs) * std::pow(delta, 1.5);
      const double f_n = s.pairs.force[k].dot(branch.normalized());
      EXPECT_NEAR(f_n,
                  hertz - parameters.contact.van_der_waals_force,
                  1e-9 * hertz + 1e-12)
        << "pair " << k;
      ++checked;
    }
  EXPECT_GT(checked, 150u);

  // The critical step shrinks under load as the Hertz stiffness grows with
  // the overlap (k ~ F^{1/3}, dt ~ F^{-1/6}): ten times the pressure gives
  // about 10^{-1/6} = 0.68 times the step (HM6).
  {
    PeriodicRve harder(parameters, s);
    ASSERT_TRUE(compact_isotropically(harder, 500e3, 1000., 0.02, 1e-2, 300000)
                  .converged);
    const double ratio =
      harder.critical_time_step() / packing.critical_time_step();
    EXPECT_GT(ratio, 0.55);
    EXPECT_LT(ratio, 0.85);
  }

#ifdef FEMXDEM_NATIVE_BUILD
  GTEST_SKIP() << "FEMXDEM_NATIVE=ON: lanes and scalar agree to round-off only";
#endif
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 1)           = 2000.;
  L(2, 2)           = -500.;
  std::vector<int> widths{2};
  if (PeriodicRve(parameters, s).contact_lanes_in_use() == 4)
    widths.push_back(4);
  for (const bool rolling : {true, false})
    for (const bool adhesion : {true, false})
      {
        RveParameters p = parameters;
        if (!rolling)
          p.contact.shape_factor = 0.;
        if (!adhesion)
          p.contact.van_der_waals_force = 0.;
        for (const int width : widths)
          {
            PeriodicRve lanes(p, s), scalar(p, s);
            lanes.set_contact_lanes(width);
            scalar.set_contact_lanes(1);
            lanes.set_control(CellControl::velocity_gradient_control(L));
            scalar.set_control(CellControl::velocity_gradient_control(L));
            for (int block = 0; block < 8; ++block)
              {
                lanes.run(250);
                scalar.run(250);
                ASSERT_TRUE(lanes.state() == scalar.state())
                  << "rolling " << rolling << ", adhesion " << adhesion << ", "
                  << width << " lanes: states differ after "
                  << lanes.state().step << " steps";
              }
            EXPECT_GT(std::abs(lanes.measurements().stress(0, 1)), 0.);
          }
      }

  PeriodicRve rve(parameters, s);
  EXPECT_THROW(rve.install_bonds(), Error);
  EXPECT_THROW(rve.set_energy_tracking(true), Error);
  RveParameters with_energy = parameters;
  with_energy.track_energy  = true;
  EXPECT_THROW(with_energy.validate(), Error);
}

// A state with intact bonds cannot run under a law without bonds (its bonds
// would carry no force and never break), and switching an engine to the
// Hertz-Mindlin law with energy tracking on is refused (HM6).
TEST(HertzMindlin, BondedStatesAndEnergyTrackingAreRefused)
{
  RveParameters bonded;
  GasParameters gas;
  gas.n_particles = 100;
  PeriodicRve packing(bonded, generate_periodic_gas(gas, bonded));
  ASSERT_TRUE(
    compact_isotropically(packing, 50e3, 1000., 0.02, 1e-2, 300000).converged);
  ASSERT_GT(packing.install_bonds(), 0u);
  RveParameters hertz;
  hertz.contact = hertz_parameters();
  EXPECT_THROW(PeriodicRve(hertz, packing.state()), Error);
  EXPECT_THROW(packing.set_contact_parameters(hertz.contact), Error);

  PeriodicRve tracked(bonded, packing.state());
  tracked.set_energy_tracking(true);
  PeriodicRve unbonded(hertz, generate_periodic_gas(gas, hertz));
  unbonded.set_contact_parameters(hertz.contact); // the same law: accepted
  RveParameters bonded_tracked = bonded;
  bonded_tracked.track_energy  = true;
  PeriodicRve gas_tracked(bonded_tracked, generate_periodic_gas(gas, bonded));
  EXPECT_THROW(gas_tracked.set_contact_parameters(hertz.contact), Error);
}

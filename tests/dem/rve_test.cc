// Whole-RVE tests: energy of a collision, elastic moduli of a regular
// packing, mixed control, bond installation and persistence, exact state
// copies, input checks and blow-up detection.
#include "dem/assert.h"
#include "dem/elastic_probe.h"
#include "dem/rve.h"
#include "dem/sample_generation.h"
#include "expect_error.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <string>

using namespace femxdem::dem;

namespace
{
  constexpr double R = 10e-6;

  // Simple cubic lattice of n^3 spheres of radius R with spacing a.
  RveState
  cubic_lattice(const int n, const double a, const RveParameters &parameters)
  {
    std::vector<Eigen::Vector3d> x;
    std::vector<double>          r;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          {
            x.emplace_back((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
            r.push_back(R);
          }
    return make_rve_state(n * a * Eigen::Matrix3d::Identity(),
                          x,
                          r,
                          parameters);
  }

  RveParameters
  frictionless_elastic()
  {
    RveParameters p;
    p.contact.friction_coefficient = 0.;
    p.contact.van_der_waals_force  = 0.;
    p.contact.shape_factor         = 0.;
    p.contact.local_damping        = 0.;
    return p;
  }

  double
  kinetic_energy(const RveState &s)
  {
    double e = 0.;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      e += 0.5 * s.particles.mass[i] * s.particles.velocity[i].squaredNorm() +
           0.5 * s.particles.inertia[i] *
             s.particles.angular_velocity[i].squaredNorm();
    return e;
  }

  RveState
  two_particle_collision(const RveParameters &parameters)
  {
    const std::vector<Eigen::Vector3d> x = {{50e-6, 60e-6, 60e-6},
                                            {50e-6 + 2 * R + 0.1e-6,
                                             60.5e-6,
                                             60e-6}};
    RveState s = make_rve_state(120e-6 * Eigen::Matrix3d::Identity(),
                                x,
                                {R, R},
                                parameters);
    s.particles.velocity[0] = Eigen::Vector3d(0.5, 0., 0.);
    s.particles.velocity[1] = Eigen::Vector3d(-0.5, 0., 0.);
    return s;
  }

  /** n spheres of a seeded gas compacted isotropically to 50 kPa (to an
   *  unbalanced-force ratio of 1e-2) and bonded. */
  PeriodicRve
  bonded_packing(const RveParameters &parameters,
                 const unsigned int   n,
                 const unsigned int   seed)
  {
    GasParameters gas;
    gas.n_particles = n;
    gas.seed        = seed;
    PeriodicRve packing(parameters, generate_periodic_gas(gas, parameters));
    EXPECT_TRUE(compact_isotropically(packing, 50e3, 1000., 0.02, 1e-2, 300000)
                  .converged);
    packing.install_bonds();
    return packing;
  }
} // namespace

TEST(PeriodicRve, UndampedFrictionlessCollisionConservesEnergy)
{
  RveParameters parameters = frictionless_elastic();
  parameters.time_step     = 2e-11; // ~1/3000 of the contact duration
  PeriodicRve   rve(parameters, two_particle_collision(parameters));
  const double  before  = kinetic_energy(rve.state());
  std::uint64_t touched = 0;
  for (int k = 0; k < 200; ++k)
    {
      rve.run(100);
      touched += rve.measurements().n_touching_contacts;
    }
  EXPECT_GT(touched, 10u) << "the particles must collide";
  EXPECT_EQ(rve.measurements().n_touching_contacts, 0u) << "and separate again";
  const double after = kinetic_energy(rve.state());
  EXPECT_LT(std::abs(after - before) / before, 1e-6);
  // Momentum is conserved exactly by the pairwise forces.
  const Eigen::Vector3d momentum =
    rve.state().particles.mass[0] * rve.state().particles.velocity[0] +
    rve.state().particles.mass[1] * rve.state().particles.velocity[1];
  EXPECT_LT(momentum.norm(), 1e-12 * rve.state().particles.mass[0]);
}

TEST(PeriodicRve, LocalDampingDissipatesEnergy)
{
  RveParameters parameters         = frictionless_elastic();
  parameters.time_step             = 2e-11;
  parameters.contact.local_damping = 0.7;
  PeriodicRve  rve(parameters, two_particle_collision(parameters));
  const double before = kinetic_energy(rve.state());
  rve.run(20000);
  EXPECT_EQ(rve.measurements().n_touching_contacts, 0u);
  EXPECT_LT(kinetic_energy(rve.state()), 0.5 * before);
}

TEST(PeriodicRve, SimpleCubicModuliMatchAnalyticalValues)
{
  // Slightly pre-compressed simple cubic lattice (all 6 contacts stay
  // closed): incremental C11 = k_n / a, C12 = 0 and
  // sigma_xy = (k_s / a) eps_xy (derivation in docs/verification.md).
  RveParameters parameters                = frictionless_elastic();
  parameters.contact.friction_coefficient = 10.; // no sliding
  parameters.contact.local_damping        = 0.7;
  const double        a                   = 2. * R * (1. - 1e-4);
  PeriodicRve         rve(parameters, cubic_lattice(4, a, parameters));
  const PairStiffness k = pair_stiffness(parameters.contact, R, R);
  rve.refresh_measurements();
  const Eigen::Matrix3d sigma0    = rve.measurements().stress;
  const double          prestress = k.normal * 2e-4 * R / (a * a);
  EXPECT_NEAR(sigma0(0, 0), -prestress, 1e-9 * prestress);

  const double    strain = 1e-5;
  const int       n      = 1000;
  const double    dt = rve.state().time_step > 0 ? rve.state().time_step : 1e-9;
  Eigen::Matrix3d L  = Eigen::Matrix3d::Zero();
  L(0, 0)            = -strain / (n * dt);
  L(0, 1) = L(1, 0) = 0.5 * strain / (n * dt);
  rve.set_control(CellControl::velocity_gradient_control(L));
  rve.run(1); // first step sets the automatic time step
  const double dt_used = rve.state().time_step;
  L *= dt / dt_used;
  rve.set_control(CellControl::velocity_gradient_control(L));
  rve.run(n - 1);
  rve.set_control(
    CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
  rve.run(2000);
  const Eigen::Matrix3d eps   = rve.state().cell.strain;
  const Eigen::Matrix3d sigma = rve.measurements().stress - sigma0;
  EXPECT_NEAR(sigma(0, 0),
              k.normal / a * eps(0, 0),
              1e-3 * std::abs(k.normal / a * eps(0, 0)));
  EXPECT_NEAR(sigma(0, 1),
              k.shear / a * eps(0, 1),
              1e-3 * std::abs(k.shear / a * eps(0, 1)));
  // Lateral: zero up to the prestress times the volume change.
  EXPECT_NEAR(sigma(1, 1), 0., 1.1 * prestress * std::abs(eps(0, 0)));
  EXPECT_NEAR(sigma(2, 2), 0., 1.1 * prestress * std::abs(eps(0, 0)));
  EXPECT_NEAR(rve.measurements().coordination_number, 6., 1e-12);
}

TEST(PeriodicRve, MixedControlHoldsLateralStress)
{
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles = 250;
  gas.seed        = 3;
  PeriodicRve rve(parameters, generate_periodic_gas(gas, parameters));
  const EquilibriumResult c =
    compact_isotropically(rve, 50e3, 1000., 0.01, 1e-3, 300000);
  ASSERT_TRUE(c.converged);
  EXPECT_NEAR(-rve.measurements().stress.trace() / 3., 50e3, 500.);

  CellControl control;
  control.mode[0] = control.mode[1] = ComponentControl::stress;
  control.target[0] = control.target[1] = -50e3;
  control.target[2]                     = -50.; // axial compression rate [1/s]
  control.max_strain_rate               = 250.;
  rve.set_control(control);
  const double zz0 = rve.state().cell.strain(2, 2);
  const double t0  = rve.state().time; // after the compaction
  rve.run(30000);
  const Eigen::Matrix3d &s = rve.measurements().stress;
  // The axial strain of the stage is the imposed rate times its duration
  // (-4.4e-3 here), to the round-off of 30,000 accumulated time steps
  // (observed 1.8e-10 relative).
  const double d_zz = rve.state().cell.strain(2, 2) - zz0;
  EXPECT_LT(d_zz, -1e-3);
  EXPECT_NEAR(d_zz, -50. * (rve.state().time - t0), 1e-8 * std::abs(d_zz));
  EXPECT_NEAR(s(0, 0), -50e3, 0.03 * 50e3);
  EXPECT_NEAR(s(1, 1), -50e3, 0.03 * 50e3);
  EXPECT_LT(s(2, 2), s(0, 0)) << "axial stress exceeds the confinement";
  // Strain-rate components are exact.
  EXPECT_DOUBLE_EQ(rve.state().cell.velocity_gradient(2, 2), -50.);
  EXPECT_DOUBLE_EQ(rve.state().cell.velocity_gradient(0, 1), 0.);
}

TEST(PeriodicRve, BondsInstalledBelowGapThresholdAndKeptThroughRebuilds)
{
  RveParameters            parameters;
  const ContactParameters &c = parameters.contact;
  const double threshold = c.bond_gap_threshold * c.bond_radius_multiplier * R;
  {
    PeriodicRve rve(parameters,
                    cubic_lattice(4, 2. * R + 0.9 * threshold, parameters));
    EXPECT_EQ(rve.install_bonds(), 3u * 64u);
    const BondProperties &b = rve.state().bonds.properties[0];
    EXPECT_NEAR(b.thickness, 0.9 * threshold, 1e-12 * R);
    EXPECT_EQ(rve.measurements().n_bonded_contacts, 192u);
    EXPECT_EQ(rve.measurements().n_touching_contacts, 0u);
    EXPECT_DOUBLE_EQ(rve.measurements().bond_degradation_number, 0.);
  }
  {
    PeriodicRve rve(parameters,
                    cubic_lattice(4, 2. * R + 1.1 * threshold, parameters));
    EXPECT_EQ(rve.install_bonds(), 0u);
  }
  // A random sample sheared through many rebuilds: every intact bond stays
  // attached to its pair.
  GasParameters gas;
  gas.n_particles = 200;
  PeriodicRve rve(parameters, generate_periodic_gas(gas, parameters));
  ASSERT_TRUE(
    compact_isotropically(rve, 50e3, 1000., 0.02, 1e-2, 300000).converged);
  const std::size_t n_bonds = rve.install_bonds();
  EXPECT_GT(n_bonds, 200u);
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 1)           = 500.;
  rve.set_control(CellControl::velocity_gradient_control(L));
  // Shear until at least 3 neighbour rebuilds (20,000 steps in the default
  // build; the count depends on the trajectory, e.g. -march=native needs more).
  const std::uint64_t rebuilds = rve.state().n_rebuilds;
  for (int chunk = 0; chunk < 20 && rve.state().n_rebuilds < rebuilds + 3;
       ++chunk)
    rve.run(5000);
  EXPECT_GE(rve.state().n_rebuilds, rebuilds + 3);
  const RveState &s        = rve.state();
  std::size_t     attached = 0;
  for (std::size_t k = 0; k < s.pairs.size(); ++k)
    if (s.pairs.bond[k] != no_bond)
      {
        ++attached;
        EXPECT_EQ(s.bonds.keys[s.pairs.bond[k]], s.pairs.keys[k]);
        EXPECT_TRUE(s.bonds.intact[s.pairs.bond[k]]);
      }
  EXPECT_EQ(attached, s.bonds.n_intact);
  EXPECT_GT(s.bonds.n_broken(), 0u) << "shear to 3 % must break some bonds";
  const Measurements &m = rve.measurements();
  EXPECT_EQ(m.n_intact_bonds + m.n_broken_bonds, n_bonds);
  EXPECT_NEAR((m.stress_bonded + m.stress_unbonded - m.stress).norm(),
              0.,
              1e-9 * m.stress.norm());
  EXPECT_GT(m.bond_degradation_number, 0.);
  EXPECT_LE(m.bond_degradation_number, 1.);
}

TEST(PeriodicRve, CopiedStateContinuesIdentically)
{
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles = 150;
  PeriodicRve rve(parameters, generate_periodic_gas(gas, parameters));
  compact_isotropically(rve, 50e3, 1000., 0.05, 1e-1, 40000);
  rve.install_bonds();
  CellControl control = CellControl::isotropic_stress(-50e3, 100.);
  control.mode[2]     = ComponentControl::strain_rate;
  control.target[2]   = -100.;
  rve.set_control(control);
  rve.run(1000);

  const RveState saved = rve.state();
  PeriodicRve    copy(parameters, saved);
  copy.set_control(control);
  EXPECT_TRUE(copy.state() == rve.state());
  rve.run(3000);
  copy.run(3000);
  EXPECT_TRUE(copy.state() == rve.state());
  EXPECT_NE(rve.state().step, saved.step);

  // Restoring into an RVE that has run elsewhere reuses its buffers.
  copy.run(500);
  copy.set_state(rve.state());
  copy.run(100);
  rve.run(100);
  EXPECT_TRUE(copy.state() == rve.state());
}

TEST(PeriodicRve, BadInputIsRejectedWithTheValue)
{
  RveParameters                      parameters;
  const std::vector<Eigen::Vector3d> x = {{1e-5, 1e-5, 1e-5},
                                          {5e-5, 5e-5, 5e-5}};
  const Eigen::Matrix3d              h = 200e-6 * Eigen::Matrix3d::Identity();
  auto expect_message = [](auto &&f, const std::string &needle) {
    femxdem::testing::expect_error(f, needle);
  };
  expect_message(
    [&] {
      make_rve_state(h, x, {R, -R}, parameters);
    },
    "radius -1e-05");
  expect_message(
    [&] {
      make_rve_state(h, {{1e-5, NAN, 0.}, x[1]}, {R, R}, parameters);
    },
    "particle 0 has a non-finite position");
  expect_message(
    [&] {
      make_rve_state(-h, x, {R, R}, parameters);
    },
    "non-positive volume");
  expect_message(
    [&] {
      make_rve_state(30e-6 * Eigen::Matrix3d::Identity(),
                     x,
                     {R, R},
                     parameters);
      PeriodicRve rve(parameters,
                      make_rve_state(30e-6 * Eigen::Matrix3d::Identity(),
                                     x,
                                     {R, R},
                                     parameters));
    },
    "periodic cell too small");
  RveParameters zero_density   = parameters;
  zero_density.contact.density = 0.;
  expect_message(
    [&] {
      make_rve_state(h, x, {R, R}, zero_density);
    },
    "'density' = 0");
  RveParameters bad_friction                = parameters;
  bad_friction.contact.friction_coefficient = -0.1;
  expect_message([&] { bad_friction.validate(); },
                 "'friction coefficient' = -0.1");
}

// A given time step above the critical one of the packing is refused at the
// first step (the first neighbour-list build), naming both; the blow-up
// detector still stops a run whose particles jump (here a particle given a
// velocity of 10 radii per step), naming the step and the particle.
TEST(PeriodicRve, BlowUpStopsWithAnError)
{
  RveParameters parameters = frictionless_elastic();
  parameters.time_step                 = 2e-7; // ~40x the critical time step
  const std::vector<Eigen::Vector3d> x = {{50e-6, 60e-6, 60e-6},
                                          {50e-6 + 1.9 * R, 60e-6, 60e-6}};
  const Eigen::Matrix3d              h = 120e-6 * Eigen::Matrix3d::Identity();
  try
    {
      PeriodicRve rve(parameters, make_rve_state(h, x, {R, R}, parameters));
      rve.run(1);
      FAIL() << "a time step 40x the critical one was accepted";
    }
  catch (const Error &e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("Numerics/Time step = 2e-07 s is above the "
                          "critical time step"),
                std::string::npos)
        << what;
    }
  parameters.time_step = 0.; // automatic
  PeriodicRve rve(parameters, make_rve_state(h, x, {R, R}, parameters));
  rve.run(1); // sets the automatic time step
  RveState state = rve.state();
  ASSERT_GT(state.time_step, 0.);
  state.particles.velocity[1] =
    Eigen::Vector3d(10. * R / state.time_step, 0., 0.);
  rve.set_state(state);
  try
    {
      rve.run(10);
      FAIL() << "a particle jumping 10 radii per step did not throw";
    }
  catch (const Error &e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("unstable at step"), std::string::npos) << what;
      EXPECT_NE(what.find("particle 1"), std::string::npos) << what;
    }
}

TEST(PeriodicRve, AutomaticTimeStepFollowsCriticalValue)
{
  RveParameters parameters;
  PeriodicRve   rve(parameters, cubic_lattice(4, 2. * R, parameters));
  rve.run(1);
  // Simple cubic: 6 contacts, k_tr = 6 k_n.
  const PairStiffness k       = pair_stiffness(parameters.contact, R, R);
  const double        mass    = rve.state().particles.mass[0];
  const double        inertia = rve.state().particles.inertia[0];
  const double        dt_tr   = std::sqrt(mass / (6. * k.normal));
  const double        dt_rot =
    std::sqrt(inertia / (6. * (k.shear * R * R + k.rolling + k.twisting)));
  EXPECT_NEAR(rve.state().time_step,
              0.5 * std::min(dt_tr, dt_rot),
              1e-12 * dt_tr);
}

TEST(PeriodicRve, DensityScalingScalesMassesAndTimeStep)
{
  RveParameters parameters;
  PeriodicRve   plain(parameters, cubic_lattice(4, 2. * R, parameters));
  plain.run(1);
  parameters.density_scaling = 100.;
  PeriodicRve scaled(parameters, cubic_lattice(4, 2. * R, parameters));
  scaled.run(1);
  EXPECT_DOUBLE_EQ(scaled.state().particles.mass[0],
                   100. * plain.state().particles.mass[0]);
  EXPECT_NEAR(scaled.state().time_step,
              10. * plain.state().time_step,
              1e-12 * scaled.state().time_step);
}

// A state made under other parameters (a saved sample) takes this engine's:
// masses and inertias from its density and density scaling, the time step
// from its safety factor (or given step) at once, not at the next
// neighbour-list rebuild; the inertial number uses the inertial (scaled)
// density. Before the fix a loaded sample kept the masses and the time step
// it was saved with, so Time step safety and Density scaling did nothing.
TEST(PeriodicRve, LoadedStateFollowsTheEngineParameters)
{
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles = 60;
  gas.seed        = 4;
  PeriodicRve made(parameters, generate_periodic_gas(gas, parameters));
  ASSERT_TRUE(
    compact_isotropically(made, 50e3, 1000., 0.05, 1e-1, 100000).converged);
  const RveState saved = made.state();
  ASSERT_FALSE(saved.needs_rebuild);

  RveParameters other    = parameters;
  other.density_scaling  = 4.;
  other.time_step_safety = 0.25;
  other.contact.density  = 2000.;
  PeriodicRve  loaded(other, saved);
  const double ratio = 4. * 2000. / parameters.contact.density;
  for (std::size_t i = 0; i < saved.particles.size(); ++i)
    {
      EXPECT_NEAR(loaded.state().particles.mass[i],
                  ratio * saved.particles.mass[i],
                  1e-12 * ratio * saved.particles.mass[i]);
      EXPECT_NEAR(loaded.state().particles.inertia[i],
                  ratio * saved.particles.inertia[i],
                  1e-12 * ratio * saved.particles.inertia[i]);
    }
  EXPECT_DOUBLE_EQ(loaded.state().time_step,
                   0.25 * loaded.critical_time_step());
  EXPECT_NE(loaded.state().time_step, saved.time_step);

  // Same positions and velocity gradient: I scales with sqrt(rho s).
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(2, 2)           = -10.;
  PeriodicRve same(parameters, saved);
  same.set_control(CellControl::velocity_gradient_control(L));
  loaded.set_control(CellControl::velocity_gradient_control(L));
  same.run(1); // one step: the pressures still agree to ~1e-6
  loaded.run(1);
  ASSERT_GT(same.measurements().inertial_number, 0.);
  EXPECT_NEAR(loaded.measurements().inertial_number /
                same.measurements().inertial_number,
              std::sqrt(ratio),
              1e-3 * std::sqrt(ratio));
  // The engine made with the state's own parameters leaves it as it was.
  EXPECT_EQ(PeriodicRve(parameters, saved).state(), saved);
}

// Large strain (issue 14): a simple shear to 50 % and a compression to 30 %
// axial strain at 50 kPa lateral stress. Every 2.5 % of strain, every pair
// of spheres that overlap (brute-force O(N^2) minimum-image search) is in
// the engine's pair list as an active pair with the same periodic image,
// and every active pair of the engine overlaps: the skewed cell, the
// Verlet list and the images lose no contact.
TEST(PeriodicRve, LargeStrainLosesNoContact)
{
  RveParameters parameters;
  parameters.contact.bond_compressive_strength = 1e5; // bonds break away
  PeriodicRve packing = bonded_packing(parameters, 200, 11);

  const auto check_contacts = [](const RveState &s, const std::string &when) {
    std::vector<PairCandidate> touching;
    find_pairs_brute_force(s.particles, s.cell, 0., touching);
    std::size_t active = 0;
    for (std::size_t k = 0; k < s.pairs.size(); ++k)
      if (s.pair_active[k] && s.pairs.bond[k] == no_bond)
        {
          ++active;
          const auto   i = key_first(s.pairs.keys[k]);
          const auto   j = key_second(s.pairs.keys[k]);
          const double d = (s.particles.position[j] - s.particles.position[i] +
                            s.cell.h * s.pairs.image_shift[k])
                             .norm();
          EXPECT_LE(d,
                    (1. + 1e-4) *
                      (s.particles.radius[i] + s.particles.radius[j]))
            << when << ": active pair " << i << "-" << j << " does not touch";
        }
    // A pair's activity is that of the last force evaluation, before the
    // last position update: a pair may touch now and not yet be active (or
    // the reverse), by at most a step's relative displacement.
    std::size_t found = 0;
    for (const PairCandidate &c : touching)
      {
        const auto i = key_first(c.key), j = key_second(c.key);
        const auto it =
          std::lower_bound(s.pairs.keys.begin(), s.pairs.keys.end(), c.key);
        std::ptrdiff_t listed = -1;
        for (auto k = std::size_t(it - s.pairs.keys.begin());
             k < s.pairs.size() && s.pairs.keys[k] == c.key;
             ++k)
          if (s.pairs.image_shift[k] == c.image_shift)
            listed = std::ptrdiff_t(k);
        EXPECT_GE(listed, 0)
          << when << ": touching pair " << i << "-" << j << " (image "
          << c.image_shift.transpose() << ") is not in the pair list";
        if (listed < 0)
          continue;
        const double overlap =
          s.particles.radius[i] + s.particles.radius[j] -
          (s.particles.position[j] - s.particles.position[i] +
           s.cell.h * c.image_shift)
            .norm();
        if (s.pair_active[listed])
          ++found;
        else
          EXPECT_LT(overlap, 1e-4 * s.particles.radius[i])
            << when << ": pair " << i << "-" << j << " overlaps by " << overlap
            << " m but is not active";
      }
    EXPECT_GT(found, s.particles.size()); // a real packing, Z > 2
    return active;
  };

  {
    PeriodicRve     rve(parameters, packing.state());
    Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
    L(0, 2)           = 2000.; // gamma = 2 eps_xz: 50 % at eps_xz = 0.25
    rve.set_control(CellControl::velocity_gradient_control(L));
    const double dt = rve.state().time_step;
    for (int k = 1; k <= 20; ++k)
      {
        const double target = 0.025 * k; // shear strain gamma_xz
        while (rve.state().cell.h(0, 2) / rve.state().cell.h(2, 2) <
               target * (1. - 1e-12))
          rve.run(std::max<std::uint64_t>(
            1,
            std::uint64_t(
              (target - rve.state().cell.h(0, 2) / rve.state().cell.h(2, 2)) /
              (2000. * dt))));
        check_contacts(rve.state(), "shear " + std::to_string(target));
      }
    EXPECT_GT(rve.state().n_rebuilds, 5u);
  }
  {
    PeriodicRve rve(parameters, packing.state());
    CellControl control;
    control.mode[0] = control.mode[1] = ComponentControl::stress;
    control.target[0] = control.target[1] = -50e3;
    control.target[2]                     = -1000.; // axial strain rate [1/s]
    control.max_strain_rate               = 2000.;
    rve.set_control(control);
    const double zz0 = rve.state().cell.strain(2, 2);
    for (int k = 1; k <= 12; ++k)
      {
        const double target = -0.025 * k;
        while (rve.state().cell.strain(2, 2) - zz0 > target)
          rve.run(200);
        check_contacts(rve.state(), "compression " + std::to_string(target));
      }
  }
}

TEST(PeriodicRve, AffineFieldIsNotDamped)
{
  // A gas without contacts under a prescribed velocity gradient: particles
  // follow the cell exactly (reduced positions fixed), because damping acts
  // on the fluctuating velocity only.
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles    = 27;
  gas.solid_fraction = 0.05;
  PeriodicRve     rve(parameters, generate_periodic_gas(gas, parameters));
  const RveState  start = rve.state();
  Eigen::Matrix3d L;
  L << -500., 200., 0., 200., 300., 0., 0., 0., 100.;
  rve.set_control(CellControl::velocity_gradient_control(L));
  rve.run(2000);
  EXPECT_EQ(rve.measurements().n_active_contacts, 0u);
  for (std::size_t i = 0; i < start.particles.size(); ++i)
    EXPECT_LT((rve.state().particles.reduced_position[i] -
               start.particles.reduced_position[i])
                .norm(),
              1e-14);
  EXPECT_GT((rve.state().cell.h - start.cell.h).norm(),
            1e-3 * start.cell.h.norm());
  EXPECT_NEAR(rve.state().cell.strain(0, 1), 200. * rve.state().time, 1e-12);
}

TEST(PeriodicRve, ElasticProbeMatchesSimpleCubicModuli)
{
  // Pre-compressed simple cubic lattice (all contacts closed, no sliding):
  // K = (C11 + 2 C12)/3 = k_n/(3a); the deviatoric probe diag(1/2, 1/2, -1)
  // engages the normal springs only: G = (C11 - C12)/2 = k_n/(2a).
  RveParameters parameters                = frictionless_elastic();
  parameters.contact.friction_coefficient = 10.;
  parameters.contact.local_damping        = 0.7;
  const double a                          = 2. * R * (1. - 1e-4);
  PeriodicRve  rve(parameters, cubic_lattice(4, a, parameters));
  rve.refresh_measurements();
  const RveState      before = rve.state();
  const ElasticModuli moduli = probe_elastic_moduli(rve, 1e-6, 500, 1500);
  const double        k_n    = pair_stiffness(parameters.contact, R, R).normal;
  EXPECT_NEAR(moduli.bulk, k_n / (3. * a), 2e-3 * k_n / (3. * a));
  EXPECT_NEAR(moduli.shear, k_n / (2. * a), 2e-3 * k_n / (2. * a));
  EXPECT_TRUE(rve.state() == before) << "the probe must not touch the RVE";
}

TEST(PeriodicRve, ContactLanesMatchScalarLawBitwise)
{
  // The contact-law kernel (bonded_rolling_twisting_kernel.h) in 2 lanes,
  // and 4 with AVX2 where the processor has it, must give exactly the
  // one-lane (scalar) state: a bonded sample sheared until bonds break,
  // compared every 250 steps, for every compiled kernel: bonds, rolling (beta >
  // 0) and van der Waals attraction (F_v > 0) each on or off, and with bonds
  // weak enough that all of them break.
#ifdef FEMXDEM_NATIVE_BUILD
  GTEST_SKIP() << "FEMXDEM_NATIVE=ON: Eigen's -march=native vector paths sum "
                  "in other orders than the lanes, so the two agree to "
                  "round-off only";
#endif
  RveParameters parameters;
  parameters.contact.bond_compressive_strength = 1e6; // bonds break early
  GasParameters gas;
  gas.n_particles = 150;
  PeriodicRve packing(parameters, generate_periodic_gas(gas, parameters));
  ASSERT_TRUE(
    compact_isotropically(packing, 50e3, 1000., 0.02, 1e-2, 300000).converged);
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 1)           = 2000.;
  L(2, 2)           = -500.;
  std::vector<int> widths{2};
  if (PeriodicRve(parameters, packing.state()).contact_lanes_in_use() == 4)
    widths.push_back(4);
  // All 8 compiled feature sets (bonds x rolling x adhesion), and one where
  // every bond breaks (the bonded kernel with no intact bond left).
  struct Variant
  {
    bool   bonds, rolling, adhesion;
    double bond_strength;
  };
  std::vector<Variant> variants;
  for (const bool b : {true, false})
    for (const bool r : {true, false})
      for (const bool a : {true, false})
        variants.push_back({b, r, a, 1e6});
  variants.push_back({true, true, true, 1e4});
  for (const Variant &v : variants)
    {
      RveParameters p = parameters;
      if (!v.rolling)
        p.contact.shape_factor = 0.;
      if (!v.adhesion)
        p.contact.van_der_waals_force = 0.;
      p.contact.bond_compressive_strength = v.bond_strength;
      const std::string name = std::string(v.bonds ? "bonds" : "no bonds") +
                               (v.rolling ? ", rolling" : ", no rolling") +
                               (v.adhesion ? ", adhesion" : ", no adhesion") +
                               (v.bond_strength < 1e6 ? ", weak bonds" : "");
      PeriodicRve prepared(p, packing.state());
      if (v.bonds)
        prepared.install_bonds();
      const std::size_t bonds = prepared.state().bonds.n_intact;
      EXPECT_EQ(bonds > 0, v.bonds) << name;
      for (const int width : widths)
        {
          PeriodicRve lanes(p, prepared.state());
          PeriodicRve scalar(p, prepared.state());
          lanes.set_contact_lanes(width);
          scalar.set_contact_lanes(1);
          lanes.set_control(CellControl::velocity_gradient_control(L));
          scalar.set_control(CellControl::velocity_gradient_control(L));
          for (int block = 0; block < 20; ++block)
            {
              lanes.run(250);
              scalar.run(250);
              ASSERT_TRUE(lanes.state() == scalar.state())
                << name << ", " << width << " lanes: states differ after "
                << lanes.state().step << " steps";
            }
          if (bonds > 0 && v.bond_strength < 1e6)
            EXPECT_EQ(lanes.state().bonds.n_intact, 0u)
              << name << ": a bond survived";
          else if (bonds > 0)
            {
              EXPECT_LT(lanes.state().bonds.n_intact, bonds)
                << name << ": no bond broke";
              EXPECT_GT(lanes.state().bonds.n_intact, 0u) << name;
            }
        }
    }
  PeriodicRve rve(parameters, packing.state());
  EXPECT_THROW(rve.set_contact_lanes(3), Error);
}

// FIRE relaxation (dem::FireRelaxation, docs/quasi_static_rve.md): a bonded
// packing loaded by 1e-3 and then held at L = 0 reaches an unbalanced-force
// ratio of 1e-3 in fewer steps with FIRE than with the damped steps, at a
// stress within a few per cent of theirs (the static states differ only by
// the path); the FIRE time step grows above the engine's and stays below
// the cap; stop_fire() gives the engine's step back; bad parameters throw.
TEST(PeriodicRve, FireRelaxesFasterToTheSameState)
{
  PeriodicRve     packing = bonded_packing(RveParameters(), 200, 5);
  const double    dt      = packing.state().time_step;
  Eigen::Matrix3d D       = Eigen::Matrix3d::Zero();
  D(2, 2)                 = -1e-5 / dt;
  D(0, 0) = D(1, 1) = 0.3e-5 / dt;
  packing.set_control(CellControl::velocity_gradient_control(D));
  packing.run(100);
  packing.set_control(
    CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
  ASSERT_GT(packing.measurements().unbalanced_force_ratio, 1e-2);

  const auto relax = [](PeriodicRve &rve) {
    int steps = 0;
    while (rve.measurements().unbalanced_force_ratio > 1e-3 && steps < 20000)
      {
        rve.run(10);
        steps += 10;
      }
    return steps;
  };
  PeriodicRve    damped   = packing;
  const int      n_damped = relax(damped);
  PeriodicRve    fire     = packing;
  FireRelaxation f;
  f.max_time_step_factor = 2.;
  fire.start_fire(f);
  const double t0     = fire.state().time;
  const int    n_fire = relax(fire);
  const double t_fire = fire.state().time - t0;
  ASSERT_LT(n_damped, 20000);
  EXPECT_LT(n_fire, 0.7 * n_damped)
    << "FIRE " << n_fire << " steps, damped " << n_damped;
  EXPECT_LE(fire.measurements().unbalanced_force_ratio, 1e-3);
  const Eigen::Matrix3d &s_d = damped.measurements().stress;
  const Eigen::Matrix3d &s_f = fire.measurements().stress;
  EXPECT_LT((s_f - s_d).norm(), 0.05 * s_d.norm()) << "damped\n"
                                                   << s_d << "\nFIRE\n"
                                                   << s_f;
  // Its steps lie between the engine's and the cap, and grew.
  EXPECT_GT(t_fire, 1.2 * n_fire * dt);
  EXPECT_LE(t_fire, (1. + 1e-12) * 2. * n_fire * dt);
  fire.stop_fire();
  const double t1 = fire.state().time, engine_dt = fire.state().time_step;
  fire.run(1);
  EXPECT_NEAR(fire.state().time - t1, engine_dt, 1e-9 * engine_dt);
  // FIRE needs a fixed cell.
  fire.set_control(CellControl::velocity_gradient_control(D));
  femxdem::testing::expect_error([&] { fire.start_fire(f); },
                                 "needs a fixed cell");
  fire.set_control(
    CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));

  FireRelaxation bad;
  bad.decrease = 1.;
  femxdem::testing::expect_error([&] { fire.start_fire(bad); },
                                 "FIRE parameters out of range");
  bad                      = FireRelaxation();
  bad.max_time_step_factor = 0.5;
  femxdem::testing::expect_error([&] { fire.start_fire(bad); },
                                 "FIRE parameters out of range");
}

// The energy balance of the engine (RveParameters::track_energy,
// docs/energy_balance.md): conserved without damping and friction; balanced
// to 1 % of the boundary work in a bonded shear that breaks bonds, slides,
// rolls and twists, with and without local damping; FIRE's losses counted;
// tracking changes no trajectory; the accounts survive a save and load.
#include "dem/io/rve_state_bytes.h"
#include "dem/rve.h"
#include "dem/sample_generation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <utility>

using namespace femxdem::dem;

namespace
{
  /** n spheres of a seeded gas compacted isotropically to 50 kPa (to an
   *  unbalanced-force ratio of 1e-2), optionally bonded. */
  RveState
  packing(const RveParameters &parameters,
          const unsigned int   n,
          const bool           bonded)
  {
    GasParameters gas;
    gas.n_particles = n;
    gas.seed        = 3;
    PeriodicRve rve(parameters, generate_periodic_gas(gas, parameters));
    EXPECT_TRUE(
      compact_isotropically(rve, 50e3, 1000., 0.02, 1e-2, 300000).converged);
    if (bonded)
      rve.install_bonds();
    return rve.state();
  }

  /** Compression along z at ~1e-5 per step with the lateral stresses held
   *  at 50 kPa by the servo (a drained triaxial). */
  CellControl
  triaxial(const double dt)
  {
    CellControl c;
    c.mode.fill(ComponentControl::strain_rate);
    c.target.fill(0.);
    c.mode[0]         = ComponentControl::stress;
    c.mode[1]         = ComponentControl::stress;
    c.target[0]       = -50e3;
    c.target[1]       = -50e3;
    c.target[2]       = -1e-5 / dt;
    c.max_strain_rate = 1e-5 / dt;
    return c;
  }

  /** Every part of the particle state and contact network, not the energy
   *  accounts. */
  bool
  same_trajectory(const RveState &a, const RveState &b)
  {
    RveState c = b;
    c.energy   = a.energy;
    return a == c;
  }
} // namespace

// An undamped, frictionless, unbonded packing given random velocities at a
// fixed cell: no boundary work and no dissipation, so stored + kinetic
// energy must stay constant up to the integrator's error. Measured
// (2026-12-17, 10^5 steps): at most 1.0e-3 of it at the default time-step
// safety 0.5 and 7e-5 at 0.125 (second order in dt: contacts that appear
// or vanish within a step carry an O(dt^2) error each). The bounds are 2x.
TEST(EnergyBalance, ConservedWithoutDampingAndFriction)
{
  RveParameters  prepare;
  const RveState packed = packing(prepare, 200, false);
  for (const auto &[safety, bound] :
       {std::pair{0.5, 2e-3}, std::pair{0.125, 1.5e-4}})
    {
      RveParameters parameters                     = prepare;
      parameters.contact.friction_coefficient      = 0.;
      parameters.contact.van_der_waals_force       = 0.;
      parameters.contact.shape_factor              = 0.;
      parameters.contact.local_damping             = 0.;
      parameters.time_step_safety                  = safety;
      parameters.track_energy                      = true;
      RveState                               start = packed;
      std::mt19937                           rng(7);
      std::uniform_real_distribution<double> u(-1., 1.);
      for (auto &v : start.particles.velocity)
        v = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      PeriodicRve rve(parameters, start);
      rve.set_control(
        CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
      rve.run(1);
      const EnergyAccounts e0 = rve.state().energy;
      ASSERT_TRUE(e0.started);
      const double total = e0.elastic + e0.kinetic;
      ASSERT_GT(e0.elastic, 0.);
      ASSERT_GT(e0.kinetic, 0.1 * e0.elastic) << "the gas must move";
      double worst = 0.;
      for (int block = 0; block < 100; ++block)
        {
          rve.run(1000);
          const EnergyAccounts &e = rve.state().energy;
          EXPECT_EQ(e.boundary_work, 0.);
          EXPECT_EQ(e.dissipated(), 0.);
          worst = std::max(worst, std::abs(e.imbalance()) / total);
        }
      std::cout << "safety " << safety << ", 10^5 steps: |imbalance| / "
                << "(stored + kinetic) at most " << worst << "\n";
      EXPECT_LT(worst, bound) << "energy not conserved at safety " << safety;
    }
}

// The same gas near a fixed contact set: the packing is first brought to a
// frictionless equilibrium (unbalanced-force ratio 1e-5, with damping), then
// given velocities of 1e-3 m/s, so that it only vibrates about that
// equilibrium (its weakest contacts still open and close, about 0.25 events
// per step: the next test has a truly fixed set). The balance error is then
// leapfrog's own: bounded (no drift: the worst over 2*10^5 steps is at
// most 1.5x the worst over the first 2*10^4, and its mean over the last tenth
// is within 0.2 of that worst of its mean over the first tenth) and second
// order in dt (the worst falls >= 3x when dt halves). Measured
// (2026-12-17): 6.1e-3 / 6.4e-3 of the kinetic energy at safety 0.5, 1.5e-3
// / 1.5e-3 at 0.25 (docs/energy_balance.md).
TEST(EnergyBalance, FixedContactSetErrorIsBoundedAndSecondOrder)
{
  RveParameters parameters                = RveParameters();
  parameters.contact.friction_coefficient = 0.;
  parameters.contact.van_der_waals_force  = 0.;
  parameters.contact.shape_factor         = 0.;
  PeriodicRve frictionless(parameters, packing(RveParameters(), 200, false));
  ASSERT_TRUE(
    compact_isotropically(frictionless, 50e3, 1000., 0.02, 1e-5, 5000000)
      .converged);
  double worst_at[2] = {0., 0.};
  int    which       = 0;
  for (const double safety : {0.5, 0.25})
    {
      RveParameters p                              = parameters;
      p.contact.local_damping                      = 0.;
      p.time_step_safety                           = safety;
      p.track_energy                               = true;
      RveState                               start = frictionless.state();
      std::mt19937                           rng(7);
      std::uniform_real_distribution<double> u(-1., 1.);
      for (auto &v : start.particles.velocity)
        v = 1e-3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      for (auto &w : start.particles.angular_velocity)
        w.setZero();
      PeriodicRve rve(p, start);
      rve.set_control(
        CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
      rve.run(1);
      const double kinetic = rve.state().energy.kinetic;
      ASSERT_GT(kinetic, 0.);
      double early = 0., worst = 0., mean_first = 0., mean_last = 0.;
      for (int block = 0; block < 200; ++block)
        {
          rve.run(1000);
          const double signed_r = rve.state().energy.imbalance() / kinetic;
          const double r        = std::abs(signed_r);
          worst                 = std::max(worst, r);
          if (block < 20)
            {
              early = worst;
              mean_first += signed_r / 20.;
            }
          if (block >= 180)
            mean_last += signed_r / 20.;
        }
      std::cout << "safety " << safety << ": |imbalance| / kinetic energy at "
                << "most " << early << " over 2e4 steps, " << worst
                << " over 2e5; mean " << mean_first << " over the first tenth, "
                << mean_last << " over the last\n";
      EXPECT_LT(worst, 1.5 * early) << "the error drifts at safety " << safety;
      // The error oscillates about a constant offset: its mean over the
      // last tenth is near that of the first tenth (measured: 7.2e-4 apart
      // at safety 0.5 against a bound of 1.2e-3, 1.6e-4 against 3.0e-4 at
      // 0.25).
      EXPECT_LT(std::abs(mean_last - mean_first), 0.2 * early)
        << "the mean error drifts at safety " << safety << ": " << mean_first
        << " -> " << mean_last;
      EXPECT_LT(worst, 1.5e-2) << "at safety " << safety;
      worst_at[which++] = worst;
    }
  EXPECT_GT(worst_at[0], 3. * worst_at[1]) << "not second order in dt";
}

// Leapfrog's own invariant, conserved to round-off where the contact set is
// truly fixed: an FCC lattice of 108 equal frictionless spheres, every
// nearest-neighbour pair overlapping by 1e-8 m (12 contacts each), given
// velocities of 1e-3 m/s (amplitudes of about 1e-11 m, so no contact opens).
// For linear springs leapfrog conserves U_n + 1/2 sum m v_{n-1/2} . v_{n+1/2}
// exactly (docs/energy_balance.md); what is left is the round-off of the
// stored energy (a prestress 7e5 times the kinetic energy) and the springs'
// geometric nonlinearity. Measured (2026-12-18, femxdem-energy-conservation
// --fcc): 1.9e-7 of K_0 over 2*10^5 steps, 2.0e-7 over 10^6, about 1e-22 J
// at every speed up to 1e-3 m/s (2.7e-13 of the stored energy), while the
// instantaneous balance oscillates by up to about 2e-2 of K_0. In a
// compacted packing near its frictionless equilibrium weak contacts open
// and close (the benchmark's --equilibrate 1e-6 run: 49,706 events in
// 2*10^5 steps) and the invariant moves by up to 1.7e-3 of K_0.
TEST(EnergyBalance, LeapfrogInvariantIsConservedToRoundOffOnAFixedContactSet)
{
  RveParameters p                              = RveParameters();
  p.contact.friction_coefficient               = 0.;
  p.contact.van_der_waals_force                = 0.;
  p.contact.shape_factor                       = 0.;
  p.contact.local_damping                      = 0.;
  p.track_energy                               = true;
  RveState                               start = fcc_lattice(3, 10e-6, 1e-8, p);
  std::mt19937                           rng(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (auto &v : start.particles.velocity)
    v = 1e-3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  PeriodicRve rve(p, start);
  rve.set_control(
    CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
  const auto product = [](const ParticleArrays               &a,
                          const std::vector<Eigen::Vector3d> &before) {
    double sum = 0.;
    for (std::size_t i = 0; i < a.size(); ++i)
      sum += 0.5 * a.mass[i] * before[i].dot(a.velocity[i]);
    return sum;
  };
  std::vector<Eigen::Vector3d> before = rve.state().particles.velocity;
  rve.run(1);
  const double invariant_0 =
    rve.state().energy.elastic + product(rve.state().particles, before);
  const double k0     = rve.state().energy.kinetic;
  const double stored = rve.state().energy.elastic;
  ASSERT_EQ(rve.state().measurements.n_touching_contacts, 648u);
  double worst = 0., worst_balance = 0.;
  for (int block = 0; block < 100; ++block)
    {
      rve.run(999);
      before = rve.state().particles.velocity;
      rve.run(1);
      ASSERT_EQ(rve.state().measurements.n_touching_contacts, 648u)
        << "a contact opened: the set is not fixed";
      const double invariant =
        rve.state().energy.elastic + product(rve.state().particles, before);
      worst = std::max(worst, std::abs(invariant - invariant_0));
      worst_balance =
        std::max(worst_balance, std::abs(rve.state().energy.imbalance()));
    }
  std::cout << "10^5 steps: |invariant drift| at most " << worst
            << " J = " << worst / k0 << " of K_0 = " << worst / stored
            << " of the stored energy; |imbalance| at most "
            << worst_balance / k0 << " of K_0\n";
  // Round-off: within 1e-12 of the stored energy (measured 2.7e-13 over
  // 10^6 steps), four orders below the instantaneous balance error.
  EXPECT_LT(worst, 1e-12 * stored);
  EXPECT_LT(worst, 1e-4 * worst_balance);
}

// A bonded packing compressed along z to 1 % at constant lateral stress:
// bonds break, contacts slide, roll and twist. The boundary work equals the
// change of stored and kinetic energy plus every dissipation to 1 % (the
// measured imbalance is 3e-6 / 5e-5 of the work), with and without local
// damping; every term is active.
TEST(EnergyBalance, BondedTriaxialBalancesToOnePercent)
{
  RveParameters  parameters;
  const RveState start = packing(parameters, 200, true);
  for (const double damping : {0.7, 0.})
    {
      RveParameters p         = parameters;
      p.contact.local_damping = damping;
      p.track_energy          = true;
      PeriodicRve rve(p, start);
      rve.set_control(triaxial(rve.state().time_step));
      const std::size_t bonds = rve.state().bonds.n_intact;
      rve.run(1000); // 1000 steps of 1e-5: to 1 %
      const EnergyAccounts &e = rve.state().energy;
      ASSERT_LT(rve.state().bonds.n_intact, bonds) << "no bond broke";
      EXPECT_GT(e.boundary_work, 0.);
      EXPECT_GT(e.sliding, 0.);
      EXPECT_GT(e.rolling, 0.);
      EXPECT_GT(e.twisting, 0.);
      EXPECT_GT(e.breakage, 0.);
      if (damping > 0.)
        EXPECT_GT(e.damping, 0.01 * e.boundary_work);
      else
        EXPECT_EQ(e.damping, 0.);
      EXPECT_EQ(e.fire, 0.);
      std::cout << "damping " << damping
                << ": imbalance / work = " << e.imbalance() / e.boundary_work
                << "\n";
      EXPECT_LT(std::abs(e.imbalance()), 0.01 * e.boundary_work)
        << "damping " << damping << ": work " << e.boundary_work
        << " J, stored " << e.elastic - e.initial_elastic << " J, kinetic "
        << e.kinetic - e.initial_kinetic << " J, dissipated " << e.dissipated()
        << " J (sliding " << e.sliding << ", rolling " << e.rolling
        << ", twisting " << e.twisting << ", damping " << e.damping
        << ", breakage " << e.breakage << ")";
    }
}

// Simple shear (a velocity gradient with spin, as a FEM x DEM point may
// have): the boundary work takes the whole L, so the balance holds as in
// the triaxial.
TEST(EnergyBalance, SimpleShearWithSpinBalances)
{
  RveParameters  parameters;
  const RveState start    = packing(parameters, 200, true);
  parameters.track_energy = true;
  PeriodicRve     rve(parameters, start);
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 2)           = 2e-5 / start.time_step; // 2e-5 shear per step
  rve.set_control(CellControl::velocity_gradient_control(L));
  rve.run(1000);
  const EnergyAccounts &e = rve.state().energy;
  ASSERT_GT(e.boundary_work, 0.);
  std::cout << "simple shear: imbalance / work = "
            << e.imbalance() / e.boundary_work << "\n";
  EXPECT_LT(std::abs(e.imbalance()), 0.01 * e.boundary_work)
    << "work " << e.boundary_work << " J, dissipated " << e.dissipated();
}

// FIRE at a fixed cell after a load step: no boundary work; what the stored
// and kinetic energies lose goes to FIRE's velocity mixing and stops, and
// to the sliders, to 0.5 %.
TEST(EnergyBalance, FireLossesAreCounted)
{
  RveParameters  parameters;
  const RveState start    = packing(parameters, 200, true);
  parameters.track_energy = true;
  PeriodicRve rve(parameters, start);
  rve.set_control(triaxial(rve.state().time_step));
  rve.run(300);
  rve.set_control(
    CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
  rve.set_energy_tracking(true); // a new balance from here
  rve.start_fire(FireRelaxation());
  rve.run(2000);
  const EnergyAccounts &e = rve.state().energy;
  const double          released =
    (e.initial_elastic + e.initial_kinetic) - (e.elastic + e.kinetic);
  EXPECT_EQ(e.boundary_work, 0.);
  EXPECT_EQ(e.damping, 0.) << "FIRE runs undamped by default";
  EXPECT_GT(e.fire, 0.);
  ASSERT_GT(released, 0.);
  std::cout << "FIRE hold: imbalance / released = " << e.imbalance() / released
            << ", FIRE share " << e.fire / released << "\n";
  // Measured 1e-3: FIRE changes the step every step, and the half-step
  // bookkeeping of the kinetic energy is exact only for a constant one.
  EXPECT_LT(std::abs(e.imbalance()), 0.005 * released)
    << "released " << released << " J, FIRE " << e.fire << " J, sliders "
    << e.sliding + e.rolling + e.twisting << " J, bonds " << e.breakage;
}

// Tracking must not change the physics: the same run with and without it
// gives bitwise the same particles, contacts and bonds (the engine then
// runs every contact through the one-lane kernel, which agrees bitwise with
// the wider ones). A state saved with its accounts and loaded again
// continues exactly, accounts included; an image without accounts (version
// 01) is still read.
TEST(EnergyBalance, TrackingChangesNoTrajectoryAndIsSaved)
{
#ifdef FEMXDEM_NATIVE_BUILD
  GTEST_SKIP() << "FEMXDEM_NATIVE=ON: the one-lane kernel that tracking uses "
                  "agrees with the wide ones to round-off only";
#endif
  RveParameters  parameters;
  const RveState start   = packing(parameters, 150, true);
  RveParameters  tracked = parameters;
  tracked.track_energy   = true;
  PeriodicRve       on(tracked, start), off(parameters, start);
  const CellControl control = triaxial(start.time_step);
  on.set_control(control);
  off.set_control(control);
  for (int block = 0; block < 5; ++block)
    {
      on.run(500);
      off.run(500);
      ASSERT_TRUE(same_trajectory(on.state(), off.state()))
        << "tracking changed the run by step " << on.state().step;
    }
  EXPECT_FALSE(off.state().energy.started);
  ASSERT_TRUE(on.state().energy.started);

  std::vector<char> bytes;
  append_rve_state_bytes(on.state(), bytes);
  const RveState saved    = on.state();
  std::size_t    position = 0;
  PeriodicRve    copy(tracked, read_rve_state_bytes(bytes, position));
  copy.set_control(control);
  ASSERT_TRUE(copy.state() == on.state());
  on.run(500);
  copy.run(500);
  EXPECT_TRUE(copy.state() == on.state());

  // Version 01: the same image without the accounts and with the old magic.
  std::vector<char> old(bytes.begin(),
                        bytes.end() - energy_accounts_image_size());
  old[7]              = '1';
  position            = 0;
  const RveState read = read_rve_state_bytes(old, position);
  EXPECT_EQ(position, old.size());
  EXPECT_FALSE(read.energy.started);
  EXPECT_TRUE(same_trajectory(read, saved));
}

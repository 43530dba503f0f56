// Energy conservation without damping and friction (issue 14, section 1;
// docs/energy_balance.md): a seeded 200-sphere gas compacted to 50 kPa,
// then frictionless, unbonded, without rolling resistance, adhesion or
// local damping, given random velocities (uniform in [-0.1, 0.1] m/s per
// component, seed 7) and run at a fixed cell with the energy balance on.
// Writes one row every N/200 steps: step, stored and kinetic energy [J],
// and the imbalance relative to the first step's stored + kinetic energy.
//   femxdem-energy-conservation N_steps [time-step safety] > conservation.tsv
#include "dem/rve.h"
#include "dem/sample_generation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace femxdem::dem;

int
main(int argc, char **argv)
{
  if (argc < 2 || argc > 3)
    {
      std::fprintf(stderr,
                   "usage: femxdem-energy-conservation N_steps [safety]\n");
      return 1;
    }
  const std::uint64_t n      = std::strtoull(argv[1], nullptr, 10);
  const double        safety = argc == 3 ? std::atof(argv[2]) : 0.5;
  if (n < 200 || !(safety > 0. && safety <= 1.))
    {
      std::fprintf(stderr,
                   "femxdem-energy-conservation: N_steps >= 200 and safety "
                   "in (0, 1] needed\n");
      return 1;
    }
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles = 200;
  gas.seed        = 3;
  PeriodicRve prepare(parameters, generate_periodic_gas(gas, parameters));
  if (!compact_isotropically(prepare, 50e3, 1000., 0.02, 1e-2, 300000)
         .converged)
    {
      std::fprintf(stderr, "femxdem-energy-conservation: compaction failed\n");
      return 1;
    }
  RveState start                          = prepare.state();
  parameters.contact.friction_coefficient = 0.;
  parameters.contact.van_der_waals_force  = 0.;
  parameters.contact.shape_factor         = 0.;
  parameters.contact.local_damping        = 0.;
  parameters.time_step_safety             = safety;
  parameters.track_energy                 = true;
  std::mt19937                           rng(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (auto &v : start.particles.velocity)
    v = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  PeriodicRve rve(parameters, start);
  rve.set_control(
    CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
  rve.run(1);
  const double total = rve.state().energy.elastic + rve.state().energy.kinetic;
  std::printf("# time step %.6e s (safety %.3f), stored + kinetic %.10e J\n",
              rve.state().time_step, safety, total);
  std::printf("step\tstored[J]\tkinetic[J]\trelative_imbalance\n");
  for (std::uint64_t k = 1;; k += n / 200)
    {
      const EnergyAccounts &e = rve.state().energy;
      std::printf("%llu\t%.12e\t%.12e\t%.6e\n",
                  static_cast<unsigned long long>(k), e.elastic, e.kinetic,
                  e.imbalance() / total);
      if (k >= n)
        break;
      rve.run(n / 200);
    }
}

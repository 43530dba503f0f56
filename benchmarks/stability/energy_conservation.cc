// Energy conservation without damping and friction (issue 14, section 1;
// docs/energy_balance.md "Conservation without damping and friction"): a
// seeded 200-sphere gas compacted to 50 kPa, then frictionless, unbonded,
// without rolling resistance, adhesion or local damping, given random
// velocities (uniform in [-v, v] per component, seed 7) and run at a fixed
// cell with the energy balance on.
//
// Three starts:
// - default: the packing compacted with friction (unbalanced-force ratio
//   1e-2), so that it rearranges once friction is gone (contacts open and
//   close all the time);
// - --equilibrate r: compacted once more without friction, with damping,
//   to an unbalanced-force ratio r, so that small velocities only make it
//   vibrate about an equilibrium (its weakest contacts still open and
//   close: the last column counts the events);
// - --fcc: an FCC lattice of 108 equal spheres, all 648 nearest-neighbour
//   pairs overlapping by 1e-8 m, a contact set that stays fixed.
//
// Writes one row every N/200 steps: step, stored U_n and kinetic energy K_n
// [J] as the engine keeps them (K_n = (K_{n-1/2} + K_{n+1/2})/2), the
// imbalance relative to the first step's U + K and to its K, and the drift
// of the leapfrog invariant U_n + 1/2 sum m v_{n-1/2} . v_{n+1/2} relative to
// the first step's K, the number of touching contacts and the contact
// events so far (the sum over steps of |change of that number|; the run
// goes one step at a time). For linear springs with a fixed contact set
// leapfrog conserves that invariant exactly (the derivation is in
// docs/energy_balance.md), so its drift is round-off plus the springs'
// geometric nonlinearity; contacts that open or close break it.
//   femxdem-energy-conservation N_steps [--safety s] [--speed v]
//                               [--equilibrate r] [--fixed-step] [--fcc]
//                               > conservation.tsv
#include "dem/rve.h"
#include "dem/sample_generation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

using namespace femxdem::dem;

namespace
{
  int
  usage(const char *why)
  {
    std::fprintf(stderr,
                 "femxdem-energy-conservation: %s\n"
                 "usage: femxdem-energy-conservation N_steps [--safety s in "
                 "(0, 1], default 0.5] [--speed v > 0 m/s, default 0.1] "
                 "[--equilibrate r > 0] [--fixed-step] [--fcc]\n",
                 why);
    return 1;
  }

  /** 1/2 sum m a . v over the particles, v their velocities now [J]
   *  (translation only: without friction and rolling resistance there are no
   *  torques, and the spheres start without spin). */
  double
  velocity_product(const ParticleArrays               &p,
                   const std::vector<Eigen::Vector3d> &a)
  {
    double sum = 0.;
    for (std::size_t i = 0; i < p.size(); ++i)
      sum += 0.5 * p.mass[i] * a[i].dot(p.velocity[i]);
    return sum;
  }
} // namespace

int
main(int argc, char **argv)
{
  if (argc < 2)
    return usage("N_steps needed");
  char               *end = nullptr;
  const std::uint64_t n   = std::strtoull(argv[1], &end, 10);
  if (*end != '\0' || n < 200)
    return usage("N_steps must be an integer >= 200");
  double safety = 0.5, speed = 0.1, equilibrate = 0.;
  bool   fixed_step = false, fcc = false;
  for (int a = 2; a < argc; ++a)
    {
      const std::string option = argv[a];
      auto              value  = [&]() {
        if (a + 1 >= argc)
          return std::nan("");
        char        *e = nullptr;
        const double x = std::strtod(argv[++a], &e);
        return *e == '\0' ? x : std::nan("");
      };
      if (option == "--safety")
        safety = value();
      else if (option == "--speed")
        speed = value();
      else if (option == "--equilibrate")
        equilibrate = value();
      else if (option == "--fixed-step")
        fixed_step = true;
      else if (option == "--fcc")
        fcc = true;
      else
        return usage(("unknown option " + option).c_str());
    }
  if (!(safety > 0. && safety <= 1.) || !(speed > 0.) || !(equilibrate >= 0.))
    return usage("bad option value");

  RveParameters parameters;
  RveState      start;
  if (fcc)
    {
      // 3 x 3 x 3 FCC cells of equal spheres (108, R = 10 um), every
      // nearest-neighbour pair overlapping by 1e-8 m: 12 contacts per
      // sphere, none near opening at the speeds used here (amplitudes of
      // about 1e-11 m), and a lattice that is stable under central forces.
      parameters.contact.friction_coefficient = 0.;
      parameters.contact.van_der_waals_force  = 0.;
      parameters.contact.shape_factor         = 0.;
      start = fcc_lattice(3, 10e-6, 1e-8, parameters);
    }
  else
    {
      GasParameters gas;
      gas.n_particles = 200;
      gas.seed        = 3;
      PeriodicRve prepare(parameters, generate_periodic_gas(gas, parameters));
      if (!compact_isotropically(prepare, 50e3, 1000., 0.02, 1e-2, 300000)
             .converged)
        {
          std::fprintf(stderr,
                       "femxdem-energy-conservation: compaction failed\n");
          return 1;
        }
      parameters.contact.friction_coefficient = 0.;
      parameters.contact.van_der_waals_force  = 0.;
      parameters.contact.shape_factor         = 0.;
      if (equilibrate > 0.)
        {
          PeriodicRve frictionless(parameters, prepare.state());
          if (!compact_isotropically(frictionless,
                                     50e3,
                                     1000.,
                                     0.02,
                                     equilibrate,
                                     5000000)
                 .converged)
            {
              std::fprintf(stderr,
                           "femxdem-energy-conservation: the frictionless "
                           "equilibrium was not reached\n");
              return 1;
            }
          prepare.set_state(frictionless.state());
        }
      start = prepare.state();
    }
  parameters.contact.local_damping = 0.;
  parameters.time_step_safety      = safety;
  parameters.track_energy          = true;
  std::mt19937                           rng(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (auto &v : start.particles.velocity)
    v = speed * Eigen::Vector3d(u(rng), u(rng), u(rng));
  for (auto &w : start.particles.angular_velocity)
    w.setZero();
  if (fixed_step)
    {
      PeriodicRve probe(parameters, start);
      probe.run(1);
      parameters.time_step = probe.state().time_step;
    }
  PeriodicRve rve(parameters, start);
  rve.set_control(
    CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
  std::vector<Eigen::Vector3d> before = rve.state().particles.velocity;
  rve.run(1);
  const double invariant_0 = rve.state().energy.elastic +
                             velocity_product(rve.state().particles, before);
  const double total = rve.state().energy.elastic + rve.state().energy.kinetic;
  const double k0    = rve.state().energy.kinetic;
  std::printf("# time step %.6e s (safety %.3f%s), speed %.3g m/s, %s%.3g, "
              "stored + kinetic %.10e J, kinetic %.10e J\n",
              rve.state().time_step,
              safety,
              fixed_step ? ", fixed" : "",
              speed,
              fcc ? "FCC lattice (--equilibrate ignored) " : "equilibrated to ",
              equilibrate,
              total,
              k0);
  // The header row of docs/outputs.md: "name (unit)".
  std::printf("step (-)\tstored (J)\tkinetic (J)\trelative_imbalance (-)\t"
              "imbalance_over_K0 (-)\tinvariant_drift_over_K0 (-)\t"
              "touching_contacts (-)\tcontact_events (-)\n");
  // Contact events: the sum over steps of |change of the number of touching
  // contacts| (a lower bound of the contacts that opened or closed).
  std::uint64_t       events   = 0;
  std::uint64_t       touching = rve.state().measurements.n_touching_contacts;
  const std::uint64_t every    = n / 200;
  for (std::uint64_t k = 1;;)
    {
      if ((k - 1) % every == 0 || k >= n)
        {
          const EnergyAccounts &e = rve.state().energy;
          const double          invariant =
            e.elastic + velocity_product(rve.state().particles, before);
          std::printf("%llu\t%.12e\t%.12e\t%.6e\t%.6e\t%.6e\t%llu\t%llu\n",
                      static_cast<unsigned long long>(k),
                      e.elastic,
                      e.kinetic,
                      e.imbalance() / total,
                      e.imbalance() / k0,
                      (invariant - invariant_0) / k0,
                      static_cast<unsigned long long>(touching),
                      static_cast<unsigned long long>(events));
        }
      if (k >= n)
        break;
      // One step at a time: keep v_{n-1/2}, then the step (its force
      // evaluation is at x_n, its velocities v_{n+1/2}).
      before = rve.state().particles.velocity;
      rve.run(1);
      ++k;
      const std::uint64_t now = rve.state().measurements.n_touching_contacts;
      events += now > touching ? now - touching : touching - now;
      touching = now;
    }
}

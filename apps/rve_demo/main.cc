// femxdem-rve-demo: a short bonded periodic RVE run from the command line (no
// parameter file); the RVE mode proper is femxdem-rve. It generates a periodic gas
// with the paper's grain-size distribution, compacts it isotropically with the
// preparation friction, installs bonds (spec 1.8), shears it at constant
// mean-stress confinement and writes a tab-separated time series.
#include "dem/conventions.h"
#include "dem/io/write_atomically.h"
#include "dem/sample_generation.h"
#include "fem/tsv_series.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
  void
  print_help()
  {
    std::cout
      << "usage: femxdem-rve-demo [options]\n"
         "  --particles N       number of spheres (default 400)\n"
         "  --seed S            random seed (default 1)\n"
         "  --pressure P        confining pressure [Pa] (default 50000)\n"
         "  --strain E          axial compression strain to reach (default "
         "0.02)\n"
         "  --rate R            axial strain rate [1/s] (default 50)\n"
         "  --output FILE       time series (default rve_demo.tsv)\n"
         "  --quiet             no progress lines\n"
         "  --help              this text\n";
  }

  double
  parse_number(const std::string &key, const char *value)
  {
    char        *end = nullptr;
    const double x   = std::strtod(value, &end);
    if (end == value || *end != '\0' || !std::isfinite(x))
      throw std::runtime_error("option " + key + ": '" + value +
                               "' is not a number");
    return x;
  }
} // namespace

int
main(int argc, char **argv)
{
  using namespace femxdem::dem;
  try
    {
      GasParameters gas;
      gas.n_particles      = 400;
      double      pressure = 50e3, target_strain = 0.02, rate = 50.;
      std::string output = "rve_demo.tsv";
      bool        quiet  = false;
      for (int a = 1; a < argc; ++a)
        {
          const std::string key = argv[a];
          if (key == "--help" || key == "-h")
            {
              print_help();
              return 0;
            }
          if (key == "--quiet")
            {
              quiet = true;
              continue;
            }
          if (a + 1 >= argc)
            throw std::runtime_error("option " + key + " needs a value");
          const char *value = argv[++a];
          if (key == "--particles")
            {
              const double n = parse_number(key, value);
              if (n < 10 || n != std::floor(n))
                throw std::runtime_error("option --particles: '" +
                                         std::string(value) +
                                         "' must be an integer >= 10");
              gas.n_particles = static_cast<std::uint64_t>(n);
            }
          else if (key == "--seed")
            gas.seed = static_cast<std::uint64_t>(parse_number(key, value));
          else if (key == "--pressure")
            pressure = parse_number(key, value);
          else if (key == "--strain")
            target_strain = parse_number(key, value);
          else if (key == "--rate")
            rate = parse_number(key, value);
          else if (key == "--output")
            output = value;
          else
            throw std::runtime_error("unknown option '" + key +
                                     "' (see --help)");
        }
      if (pressure <= 0. || target_strain <= 0. || rate <= 0.)
        throw std::runtime_error(
          "--pressure, --strain and --rate must be positive");

      const auto    start = std::chrono::steady_clock::now();
      RveParameters parameters;
      RveState      gas_state = generate_periodic_gas(gas, parameters);
      PeriodicRve   rve(parameters, gas_state);

      // Preparation: compaction without bonds (spec 4.3).
      EquilibriumResult c =
        compact_isotropically(rve, pressure, 1000., 0.01, 1e-3, 400000);
      const std::size_t   n_bonds = rve.install_bonds();
      const Measurements &m0      = rve.measurements();
      if (!quiet)
        std::cout << "prepared " << gas.n_particles << " particles in "
                  << c.steps << " steps ("
                  << (c.converged ? "converged" : "NOT converged")
                  << "): e = " << m0.void_ratio
                  << ", Z = " << m0.coordination_number
                  << ", bonds = " << n_bonds
                  << ", dt = " << rve.state().time_step << " s\n";

      // Drained triaxial-like shear: axial zz compression at a constant rate,
      // lateral stresses held at the confining pressure by the servo.
      CellControl control;
      control.mode[0] = control.mode[1] = ComponentControl::stress;
      control.target[0] = control.target[1] = -pressure;
      control.target[2]                     = -rate;
      control.max_strain_rate               = 5. * rate;
      rve.set_control(control);

      AtomicOutputFile file(output);
      std::ostream    &out = file.stream();
      const std::vector<femxdem::fem::SeriesColumn> columns = {
        {"axial_strain", "-"},
        {"volumetric_strain", "-"},
        {"p", "Pa"},
        {"q", "Pa"},
        {"void_ratio", "-"},
        {"B_N", "-"},
        {"B_0", "-"},
        {"coordination_number", "-"},
        {"intact_bonds", "-"},
        {"unbalanced_force_ratio", "-"},
        {"inertial_number", "-"}};
      out << femxdem::fem::series_header(columns) << '\n';
      const double dt = rve.state().time_step;
      const auto   chunk =
        static_cast<std::uint64_t>(std::max(1.0, 1e-4 / (rate * dt)));
      const Eigen::Matrix3d strain_at_start = rve.state().cell.strain;
      const double          strain0         = strain_at_start(2, 2);
      std::uint64_t         lines           = 0;
      while (-(rve.state().cell.strain(2, 2) - strain0) < target_strain)
        {
          rve.run(chunk);
          const Measurements   &m   = rve.measurements();
          const SoilStress      s   = to_soil_stress(m.stress);
          const Eigen::Matrix3d eps = rve.state().cell.strain - strain_at_start;
          const SoilStrain      strain = to_soil_strain(eps);
          femxdem::fem::SeriesRow row(columns, 6); // the stream default
          row << -eps(2, 2) << strain.volumetric << s.p << s.q << m.void_ratio
              << m.bond_degradation_number << m.bond_degradation_stress
              << m.coordination_number << m.n_intact_bonds
              << m.unbalanced_force_ratio << m.inertial_number;
          out << row.str() << '\n';
          if (!quiet && ++lines % 50 == 0)
            std::cout << "step " << rve.state().step << ": axial strain "
                      << -eps(2, 2) << ", p = " << s.p << " Pa, q = " << s.q
                      << " Pa, B_N = " << m.bond_degradation_number << "\n";
        }
      file.commit();
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
      const Measurements &m = rve.measurements();
      std::cout << "done: " << rve.state().step << " steps in " << seconds
                << " s; final q = " << to_soil_stress(m.stress).q
                << " Pa, B_N = " << m.bond_degradation_number
                << ", B_0 = " << m.bond_degradation_stress << "; wrote "
                << output << "\n";
    }
  catch (std::exception &exc)
    {
      std::cerr << "\n----------------------------------------------------\n"
                << "femxdem-rve-demo: error: " << exc.what()
                << "\n----------------------------------------------------\n";
      return 1;
    }
  return 0;
}

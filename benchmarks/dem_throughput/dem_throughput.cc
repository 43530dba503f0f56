// DEM throughput benchmark (issue: performance of the DEM engine).
//
// For dense periodic packings (frictionless compaction to 1 MPa, Z ~ 6) of
// the given sizes, runs a slow volume-preserving pure shear (L_xx = -rate,
// L_yy = +rate) on one thread for each feature case and prints one line
//   case=<name> particles=<N> contacts=<C> particle_steps_per_s=<x>
//   ns_per_contact_step=<y>
// Cases: full (bonds + rolling/twisting + van der Waals), no_bonds,
// no_rolling (beta = 0), no_vdw (F_v = 0), plain (none of the three), and
// hertz_mindlin (the Hertz-Mindlin law, docs/model.md §1.10, with rolling and
// van der Waals; grain E = 70 GPa, whose stiffness at the packing's overlaps
// is of the order of the bonded law's).
// Packings are cached as text files so that repeated runs skip compaction;
// Each case reports the best of --repeat runs. --write-lammps also writes the
// packing as a LAMMPS data file for the reference run in run_benchmark.sh.
#include "dem/io/packing_text.h"
#include "dem/sample_generation.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace femxdem::dem;

namespace
{
  Packing
  dense_packing(const std::uint64_t n, const std::string &cache_dir)
  {
    const std::string file = cache_dir + "/dense_" + std::to_string(n) + ".txt";
    if (std::ifstream(file).good())
      return read_packing_text(file);
    if (n % 8 == 0 && n >= 16000)
      {
        // Large packings: 2 x 2 x 2 copies of the n/8 packing (a valid dense
        // periodic packing, compacted once at the small size).
        Packing tiled = tile_packing(dense_packing(n / 8, cache_dir), 2);
        sort_packing_spatially(tiled, 50e-6);
        std::cerr << "# " << n << " particles: 2x2x2 tiling of the " << n / 8
                  << "-particle packing\n";
        write_packing_text(file, tiled);
        return tiled;
      }
    RveParameters parameters;
    parameters.contact.friction_coefficient = 0.;
    parameters.contact.shape_factor         = 0.;
    parameters.contact.van_der_waals_force  = 0.;
    GasParameters gas;
    gas.n_particles    = n;
    gas.solid_fraction = 0.3;
    gas.seed           = 2024;
    PeriodicRve rve(parameters, generate_periodic_gas(gas, parameters));
    const auto  start = std::chrono::steady_clock::now();
    const EquilibriumResult c =
      compact_isotropically(rve, 1e6, 2000., 0.02, 1e-2, 2000000, 500);
    std::cerr << "# compacted " << n << " particles in " << c.steps
              << " steps, "
              << std::chrono::duration<double>(
                   std::chrono::steady_clock::now() - start)
                   .count()
              << " s, Z = " << rve.measurements().coordination_number
              << ", e = " << rve.measurements().void_ratio
              << (c.converged ? "" : " (NOT converged)") << "\n";
    Packing packing = packing_of(rve.state());
    sort_packing_spatially(packing, 50e-6);
    write_packing_text(file, packing);
    return packing;
  }

  void
  write_lammps_data(const Packing     &packing,
                    const double       density,
                    const std::string &file)
  {
    std::ofstream out(file);
    out << std::setprecision(17) << "femxdem dense packing\n\n"
        << packing.radii.size() << " atoms\n1 atom types\n\n"
        << "0 " << packing.h(0, 0) << " xlo xhi\n0 " << packing.h(1, 1)
        << " ylo yhi\n0 " << packing.h(2, 2)
        << " zlo zhi\n\nAtoms # sphere\n\n";
    for (std::size_t i = 0; i < packing.radii.size(); ++i)
      {
        Eigen::Vector3d x = packing.positions[i];
        for (int d = 0; d < 3; ++d)
          x[d] -= std::floor(x[d] / packing.h(d, d)) * packing.h(d, d);
        out << i + 1 << " 1 " << 2. * packing.radii[i] << ' ' << density << ' '
            << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
      }
  }

  struct Case
  {
    std::string name;
    bool        bonds, rolling, vdw;
    ContactLaw  law = ContactLaw::bonded_rolling_twisting;
  };
} // namespace

int
main(int argc, char **argv)
{
  try
    {
      std::vector<std::uint64_t> sizes          = {1000,
                                                   4000,
                                                   32000}; // 32000 = 8 x 4000 tiled
      double                     particle_steps = 2e7, rate = 1.;
      std::string                cache_dir     = ".", only_case;
      bool                       lammps        = false;
      int                        contact_lanes = 0; // 0: the default
      int                        repeat        = 3;
      for (int a = 1; a < argc; ++a)
        {
          const std::string key   = argv[a];
          auto              value = [&]() -> std::string {
            if (a + 1 >= argc)
              throw std::runtime_error("option " + key + " needs a value");
            return argv[++a];
          };
          if (key == "--sizes")
            {
              sizes.clear();
              std::stringstream list(value());
              std::string       item;
              while (std::getline(list, item, ','))
                sizes.push_back(std::stoull(item));
            }
          else if (key == "--particle-steps")
            particle_steps = std::stod(value());
          else if (key == "--rate")
            rate = std::stod(value());
          else if (key == "--cache")
            cache_dir = value();
          else if (key == "--case")
            only_case = value();
          else if (key == "--repeat")
            repeat = std::max(1, std::stoi(value()));
          else if (key == "--write-lammps")
            lammps = true;
          else if (key == "--lanes")
            contact_lanes = std::stoi(value());
          else if (key == "--help")
            {
              std::cout
                << "usage: femxdem-dem-throughput [--sizes 1000,4000,32000] "
                   "[--particle-steps 2e7] [--rate 1] [--cache DIR] [--case NAME] "
                   "[--repeat 3] [--write-lammps] [--lanes 1|2|4]\n"
                   "  --lanes: contacts per SIMD group (1 = the scalar law; "
                   "default 4 with AVX2, else 2)\n";
              return 0;
            }
          else
            throw std::runtime_error("unknown option '" + key + "'");
        }
      mkdir(cache_dir.c_str(), 0755);
      const std::vector<Case> cases = {
        {"full", true, true, true},
        {"no_bonds", false, true, true},
        {"no_rolling", true, false, true},
        {"no_vdw", true, true, false},
        {"plain", false, false, false},
        {"hertz_mindlin", false, true, true, ContactLaw::hertz_mindlin}};
      for (const std::uint64_t n : sizes)
        {
          const Packing packing = dense_packing(n, cache_dir);
          if (lammps)
            write_lammps_data(packing,
                              ContactParameters().density,
                              cache_dir + "/dense_" + std::to_string(n) +
                                ".data");
          for (const Case &c : cases)
            {
              if (!only_case.empty() && c.name != only_case)
                continue;
              RveParameters parameters;
              parameters.contact.law = c.law;
              if (!c.rolling)
                parameters.contact.shape_factor = 0.;
              if (!c.vdw)
                parameters.contact.van_der_waals_force = 0.;
              PeriodicRve rve(parameters,
                              make_rve_state(packing.h,
                                             packing.positions,
                                             packing.radii,
                                             parameters));
              if (contact_lanes > 0)
                rve.set_contact_lanes(contact_lanes);
              if (c.bonds)
                rve.install_bonds();
              Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
              L(0, 0)           = -rate;
              L(1, 1)           = rate;
              rve.set_control(CellControl::velocity_gradient_control(L));
              rve.run(200); // warm-up, first rebuild
              const auto steps =
                static_cast<std::uint64_t>(std::max(200., particle_steps / n));
              // Best of `repeat` runs of the same steps from the same state:
              // the machines are shared and single runs are noisy.
              const RveState warm    = rve.state();
              double         seconds = HUGE_VAL;
              for (int r = 0; r < repeat; ++r)
                {
                  rve.set_state(warm);
                  const auto start = std::chrono::steady_clock::now();
                  rve.run(steps);
                  seconds = std::min(seconds,
                                     std::chrono::duration<double>(
                                       std::chrono::steady_clock::now() - start)
                                       .count());
                }
              const std::uint64_t contacts =
                rve.measurements().n_active_contacts;
              std::cout << "case=" << c.name << " particles=" << n
                        << " contacts=" << contacts
                        << " particle_steps_per_s=" << std::setprecision(4)
                        << n * steps / seconds << " ns_per_contact_step="
                        << 1e9 * seconds / (double(steps) * contacts)
                        << " steps=" << steps
                        << " time_step=" << rve.state().time_step
                        << " intact_bonds=" << rve.state().bonds.n_intact
                        << " rebuilds=" << rve.state().n_rebuilds
                        << " verlet_pairs=" << rve.state().pairs.size()
                        << " lanes=" << rve.contact_lanes_in_use() << std::endl;
            }
        }
    }
  catch (std::exception &exc)
    {
      std::cerr << "femxdem-dem-throughput: error: " << exc.what() << "\n";
      return 1;
    }
  return 0;
}

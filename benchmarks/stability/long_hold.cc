// Long-run drift (issue 14, section 1; docs/stability.md "Long runs"): a
// prepared sample held for N steps, (a) at a fixed cell (L = 0) or (b) at
// its own mean stress by the isotropic stress servo, with the engine's
// damping. Writes one row every N/200 steps: step, sigma_xx, sigma_yy,
// sigma_zz [Pa] (tension positive), kinetic energy [J], unbalanced-force
// ratio, volume strain of the cell since the start, intact bonds.
//   femxdem-long-hold sample.h5 fixed|servo N > hold.tsv
#include "benchmarks/sample_rve.h"
#include "dem/rve.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace femxdem::dem;

int
main(int argc, char **argv)
{
  if (argc != 4 || (std::string(argv[2]) != "fixed" &&
                    std::string(argv[2]) != "servo"))
    {
      std::fprintf(stderr,
                   "usage: femxdem-long-hold sample.h5 fixed|servo N_steps\n");
      return 1;
    }
  const std::uint64_t n = std::strtoull(argv[3], nullptr, 10);
  if (n < 200)
    {
      std::fprintf(stderr, "femxdem-long-hold: N_steps must be >= 200\n");
      return 1;
    }
  const auto   sample = femxdem::benchmarks::load_sample_rve(argv[1]);
  PeriodicRve &rve    = *sample;
  const double p0 = -rve.measurements().stress.trace() / 3.;
  rve.set_control(
    std::string(argv[2]) == "fixed" ?
      CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()) :
      CellControl::isotropic_stress(-p0, 1.));
  const double v0 = rve.state().cell.volume();
  // The header row of docs/outputs.md: "name (unit)".
  std::printf("step (-)\tsigma_xx (Pa)\tsigma_yy (Pa)\tsigma_zz (Pa)\t"
              "kinetic (J)\tunbalanced (-)\tvolume_strain (-)\t"
              "intact_bonds (-)\n");
  for (std::uint64_t k = 0;; k += n / 200)
    {
      const Measurements &m = rve.measurements();
      std::printf("%llu\t%.10e\t%.10e\t%.10e\t%.6e\t%.6e\t%.10e\t%zu\n",
                  static_cast<unsigned long long>(k), m.stress(0, 0),
                  m.stress(1, 1), m.stress(2, 2), m.kinetic_energy,
                  m.unbalanced_force_ratio,
                  rve.state().cell.volume() / v0 - 1.,
                  std::size_t(m.n_intact_bonds));
      if (k >= n)
        break;
      rve.run(n / 200);
    }
}

// How many steps at L = 0 a loaded RVE needs to reach a quasi-static state,
// by relaxation method (docs/quasi_static_rve.md, "FIRE relaxation"): 25
// strain increments of 1e-3 (axial -1, lateral +lateral x 1 per increment),
// each loaded at `rate` per DEM step and then held at L = 0 until the
// unbalanced-force ratio is <= tol (at most cap steps). One line per
// increment: intact bonds before it, bonds broken while loading, relaxation
// steps, bonds broken while relaxing, sigma_zz [Pa] after loading, after
// 200 and 1000 relaxation steps and at the end.
//   femxdem-relaxation-study sample.h5 [alpha=0.7] [lateral=0.3] [tol=1e-3]
//       [cap=5000] [damped|fire|fire_ld] [FIRE step factor=2] [rate=1e-5]
// (alpha: local damping of the damped steps; fire_ld keeps it on in FIRE).
#include "benchmarks/sample_rve.h"
#include "dem/rve.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace femxdem::dem;

int
main(int argc, char **argv)
{
  if (argc < 2 || std::string(argv[1]) == "--help")
    {
      std::printf("usage: femxdem-relaxation-study sample.h5 [alpha] "
                  "[lateral] [tol] [cap] [damped|fire|fire_ld] [factor] "
                  "[rate] (see the source's header)\n");
      return argc < 2 ? 1 : 0;
    }
  const std::string file    = argv[1];
  const double      alpha   = argc > 2 ? std::atof(argv[2]) : 0.7;
  const double      lateral = argc > 3 ? std::atof(argv[3]) : 0.3;
  const double      tol     = argc > 4 ? std::atof(argv[4]) : 1e-3;
  const int         cap     = argc > 5 ? std::atoi(argv[5]) : 5000;
  const std::string method  = argc > 6 ? argv[6] : "damped";
  FireRelaxation    fire;
  fire.max_time_step_factor     = argc > 7 ? std::atof(argv[7]) : 2.;
  fire.local_damping            = method == "fire_ld";
  const double         rate     = argc > 8 ? std::atof(argv[8]) : 1e-5;
  const auto           sample   = femxdem::benchmarks::load_sample_rve(file);
  PeriodicRve         &rve      = *sample;
  const double dt = rve.state().time_step;
  auto         c  = rve.parameters().contact;
  c.local_damping = alpha;
  rve.set_contact_parameters(c);
  std::printf("# inc bonds_before load_broken steps_to_tol relax_broken "
              "szz_load szz_200 szz_1000 szz_tol\n");
  for (int inc = 0; inc < 25; ++inc)
    {
      Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
      D(2, 2)           = -rate / dt;
      D(0, 0) = D(1, 1) = lateral * rate / dt;
      const auto b0     = rve.measurements().n_intact_bonds;
      rve.set_control(CellControl::velocity_gradient_control(D));
      rve.run(std::lround(1e-3 / rate));
      const auto   b1     = rve.measurements().n_intact_bonds;
      const double s_load = rve.measurements().stress(2, 2);
      rve.set_control(
        CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
      if (method != "damped")
        rve.start_fire(fire);
      int    k    = 0;
      double s200 = NAN, s1000 = NAN;
      while (rve.measurements().unbalanced_force_ratio > tol && k < cap)
        {
          rve.run(10);
          k += 10;
          if (k == 200)
            s200 = rve.measurements().stress(2, 2);
          if (k == 1000)
            s1000 = rve.measurements().stress(2, 2);
        }
      rve.stop_fire();
      std::printf("%d %zu %zu %d %zu %.5e %.5e %.5e %.5e\n",
                  inc,
                  std::size_t(b0),
                  std::size_t(b0 - b1),
                  k,
                  std::size_t(b1 - rve.measurements().n_intact_bonds),
                  s_load,
                  s200,
                  s1000,
                  rve.measurements().stress(2, 2));
    }
}

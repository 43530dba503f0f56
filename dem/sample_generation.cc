#include "dem/sample_generation.h"

#include "dem/assert.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace femxdem::dem
{
  double
  mass_uniform_diameter(const double u, const double d_min, const double d_max)
  {
    // Inverse CDF of the number density ~ d^-3 on [d_min, d_max].
    const double a = 1. / (d_min * d_min), b = 1. / (d_max * d_max);
    return 1. / std::sqrt(a - u * (a - b));
  }

  RveState
  generate_periodic_gas(const GasParameters &gas,
                        const RveParameters &parameters)
  {
    DEM_REQUIRE(gas.n_particles >= 1, "number of particles must be >= 1");
    DEM_REQUIRE(gas.min_diameter > 0. && gas.max_diameter >= gas.min_diameter,
                "diameter range [" << gas.min_diameter << ", "
                                   << gas.max_diameter << "] m is invalid");
    DEM_REQUIRE(gas.solid_fraction > 0. && gas.solid_fraction < 0.5,
                "gas solid fraction " << gas.solid_fraction
                                      << " is outside (0, 0.5)");
    RandomStream        random(gas.seed);
    const std::size_t   n = gas.n_particles;
    std::vector<double> radii(n);
    double              solid = 0.;
    for (double &r : radii)
      {
        r = 0.5 * mass_uniform_diameter(random.uniform(),
                                        gas.min_diameter,
                                        gas.max_diameter);
        solid += 4. / 3. * M_PI * r * r * r;
      }
    const auto per_side =
      static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(n))));
    const double r_max = *std::max_element(radii.begin(), radii.end());
    // The lattice must hold the largest sphere with some play; when N is not
    // a cube the requested solid fraction is lowered to allow for that.
    const double side =
      std::max(std::cbrt(solid / gas.solid_fraction), per_side * 2.2 * r_max);
    const double spacing = side / per_side;
    const double play    = 0.5 * spacing - r_max;
    DEM_REQUIRE(play > 0.,
                "gas solid fraction "
                  << gas.solid_fraction << " too high for a lattice start: "
                  << "spacing " << spacing << " m < largest diameter "
                  << 2. * r_max << " m");
    // Random choice of n lattice sites out of per_side^3 (Fisher-Yates).
    std::vector<std::size_t> sites(per_side * per_side * per_side);
    std::iota(sites.begin(), sites.end(), 0);
    for (std::size_t k = sites.size() - 1; k > 0; --k)
      std::swap(sites[k],
                sites[static_cast<std::size_t>(random.uniform() * (k + 1))]);
    // Particles numbered in lattice order: neighbours in space are close in
    // memory, which keeps the contact loop cache friendly.
    std::sort(sites.begin(), sites.begin() + n);
    std::vector<Eigen::Vector3d> positions(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        const std::size_t     s = sites[i];
        const Eigen::Vector3d lattice((s % per_side + 0.5) * spacing,
                                      ((s / per_side) % per_side + 0.5) *
                                        spacing,
                                      (s / (per_side * per_side) + 0.5) *
                                        spacing);
        Eigen::Vector3d       jitter;
        for (int d = 0; d < 3; ++d)
          jitter[d] = (2. * random.uniform() - 1.) * 0.99 * play;
        positions[i] = lattice + jitter;
      }
    return make_rve_state(side * Eigen::Matrix3d::Identity(),
                          positions,
                          radii,
                          parameters);
  }

  EquilibriumResult
  compact_isotropically(PeriodicRve        &rve,
                        const double        pressure,
                        const double        max_strain_rate,
                        const double        tolerance,
                        const double        unbalanced_tolerance,
                        const std::uint64_t max_steps,
                        const std::uint64_t check_interval)
  {
    DEM_REQUIRE(pressure > 0.,
                "compaction pressure " << pressure << " Pa must be > 0");
    rve.set_control(CellControl::isotropic_stress(-pressure, max_strain_rate));
    EquilibriumResult result;
    while (result.steps < max_steps)
      {
        const std::uint64_t n =
          std::min(check_interval, max_steps - result.steps);
        rve.run(n);
        result.steps += n;
        const Measurements &m = rve.measurements();
        const double        p = -m.stress.trace() / 3.;
        // The servo must be at rest too: a loose gas passing through the
        // target pressure during a collision is not an equilibrium.
        const double rate =
          rve.state().cell.velocity_gradient.cwiseAbs().maxCoeff();
        if (std::abs(p - pressure) <= tolerance * pressure &&
            m.unbalanced_force_ratio <= unbalanced_tolerance &&
            rate <= 0.01 * max_strain_rate)
          {
            result.converged = true;
            break;
          }
      }
    return result;
  }
} // namespace femxdem::dem

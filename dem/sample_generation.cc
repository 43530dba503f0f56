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
  fcc_lattice(const int            cells,
              const double         radius,
              const double         overlap,
              const RveParameters &parameters)
  {
    DEM_REQUIRE(cells >= 1, "FCC cells " << cells << " must be >= 1");
    DEM_REQUIRE(radius > 0. && overlap >= 0. && overlap < radius,
                "FCC radius " << radius << " m and overlap " << overlap
                              << " m: need radius > 0, 0 <= overlap < radius");
    // Nearest neighbours are c / sqrt(2) apart.
    const double                 c = std::sqrt(2.) * (2. * radius - overlap);
    const double                 basis[4][3] = {{0., 0., 0.},
                                                {0.5, 0.5, 0.},
                                                {0.5, 0., 0.5},
                                                {0., 0.5, 0.5}};
    std::vector<Eigen::Vector3d> x;
    for (int k = 0; k < cells; ++k)
      for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i)
          for (const auto &b : basis)
            x.emplace_back((i + b[0] + 0.25) * c,
                           (j + b[1] + 0.25) * c,
                           (k + b[2] + 0.25) * c);
    return make_rve_state(cells * c * Eigen::Matrix3d::Identity(),
                          x,
                          std::vector<double>(x.size(), radius),
                          parameters);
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
  compact_isotropically(PeriodicRve               &rve,
                        const double               pressure,
                        const double               max_strain_rate,
                        const double               tolerance,
                        const double               unbalanced_tolerance,
                        const std::uint64_t        max_steps,
                        const std::uint64_t        check_interval,
                        const PreparationProgress &progress,
                        const std::string         &stage)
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
        if (progress)
          progress(stage, result.steps, m);
        const double p = -m.stress.trace() / 3.;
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

#include "dem/element_tests.h"

namespace femxdem::dem
{
  void
  require_enough_particles(const RveState &gas, const RveParameters &parameters)
  {
    const std::vector<double> &radius = gas.particles.radius;
    DEM_REQUIRE(!radius.empty(), "the sample has no particles");
    double solid = 0., r_min = radius[0], r_max = radius[0];
    for (const double r : radius)
      {
        solid += 4. / 3. * M_PI * r * r * r;
        r_min = std::min(r_min, r);
        r_max = std::max(r_max, r);
      }
    // As PeriodicRve: interaction range = largest diameter + skin.
    const double range = 2. * r_max + parameters.skin_factor * r_min;
    // A loose packing (solid fraction 0.5, e = 1): compaction makes a sample
    // denser than this, and so its cell narrower, so a cell too narrow even
    // here cannot work (a denser fraction would refuse samples that can).
    const double loose   = 0.5;
    const double side    = std::cbrt(solid / loose);
    const double needed  = 2. * range;
    const auto   minimum = static_cast<std::size_t>(
      std::ceil(radius.size() * std::pow(needed / side, 3.)));
    DEM_REQUIRE(side > needed,
                radius.size()
                  << " particles are too few for a periodic RVE: even in "
                     "a loose packing (solid fraction 0.5, denser after "
                     "compaction) their cell would be only "
                  << side << " m wide, and the engine needs more than "
                  << needed
                  << " m (twice the largest diameter + skin); use more than "
                  << minimum
                  << " particles of these sizes (a few hundred for a "
                     "representative sample)");
  }

  PreparationResult
  prepare_sample(const RveState            &gas,
                 const RveParameters       &parameters,
                 const PreparationSettings &settings,
                 const double               preparation_friction)
  {
    require_enough_particles(gas, parameters);
    DEM_REQUIRE(preparation_friction >= 0.,
                "preparation friction " << preparation_friction
                                        << " must be >= 0");
    RveParameters preparation                = parameters;
    preparation.contact.friction_coefficient = preparation_friction;
    PeriodicRve             rve(preparation, gas);
    const EquilibriumResult c1 =
      compact_isotropically(rve,
                            settings.preparation_pressure,
                            settings.max_strain_rate,
                            0.01,
                            settings.unbalanced_tolerance,
                            settings.max_steps,
                            compaction_check_interval,
                            settings.progress,
                            "compaction with the preparation friction " +
                              std::to_string(preparation_friction));
    rve.set_contact_parameters(parameters.contact);
    const EquilibriumResult c2 =
      compact_isotropically(rve,
                            settings.preparation_pressure,
                            settings.max_strain_rate,
                            0.01,
                            settings.unbalanced_tolerance,
                            settings.max_steps,
                            compaction_check_interval,
                            settings.progress,
                            "re-equilibration with the friction reset");
    PreparationResult result;
    result.preparation_friction = preparation_friction;
    result.steps                = c1.steps + c2.steps;
    result.converged            = c1.converged && c2.converged;
    if (settings.k0_vertical_stress > 0.)
      {
        const StageResult r =
          run_stage(rve,
                    k0_consolidation_stage(settings.k0_vertical_stress,
                                           settings.unbalanced_tolerance));
        result.steps += r.steps;
        result.converged = result.converged && r.converged;
        result.k0 =
          rve.measurements().stress(0, 0) / rve.measurements().stress(2, 2);
      }
    result.void_ratio = rve.measurements().void_ratio;
    result.state      = rve.state();
    return result;
  }

  SearchResult
  bracketed_search(const std::function<double(double)> &f,
                   const double                         low,
                   const double                         high,
                   const double                         target,
                   const double                         tolerance,
                   const int                            max_evaluations)
  {
    DEM_REQUIRE(high > low && tolerance > 0. && max_evaluations >= 2,
                "bracketed search needs low < high, tolerance > 0 and at "
                "least 2 evaluations");
    double       lo = low, hi = high;
    double       f_lo = f(lo), f_hi = f(hi);
    SearchResult best{lo, f_lo, 2, false};
    if (std::abs(f_hi - target) < std::abs(f_lo - target))
      best = {hi, f_hi, 2, false};
    if (std::abs(best.value - target) <= tolerance)
      {
        best.converged = true;
        return best;
      }
    // Unbracketed: refuse, with the secant's guess for a new range (both
    // preparations of a 42,180-sphere search cost ~1 h of CPU).
    const double guess = f_hi != f_lo && std::isfinite(f_hi - f_lo) ?
                           lo + (target - f_lo) / (f_hi - f_lo) * (hi - lo) :
                           HUGE_VAL;
    DEM_REQUIRE(f_lo < target && target < f_hi,
                "target " << target << " is not bracketed: f(" << lo
                          << ") = " << f_lo << ", f(" << hi << ") = " << f_hi
                          << "; the secant through them reaches the target at "
                          << guess << ", so try a range around it");
    int evaluations = 2;
    while (evaluations < max_evaluations)
      {
        double x = lo + (target - f_lo) / (f_hi - f_lo) * (hi - lo);
        x        = std::clamp(x, lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
        const double v = f(x);
        ++evaluations;
        if (std::abs(v - target) < std::abs(best.value - target))
          best = {x, v, evaluations, false};
        if (std::abs(v - target) <= tolerance)
          {
            best.evaluations = evaluations;
            best.converged   = true;
            return best;
          }
        if (v < target)
          {
            lo   = x;
            f_lo = v;
          }
        else
          {
            hi   = x;
            f_hi = v;
          }
      }
    best.evaluations = evaluations;
    return best;
  }

  PreparationResult
  prepare_sample_to_void_ratio(const RveState            &gas,
                               const RveParameters       &parameters,
                               const PreparationSettings &settings,
                               const double               target_void_ratio,
                               const double               tolerance,
                               const double               friction_low,
                               const double               friction_high,
                               const int                  max_iterations)
  {
    DEM_REQUIRE(target_void_ratio > 0. && tolerance > 0.,
                "target void ratio " << target_void_ratio << " +- " << tolerance
                                     << " is invalid");
    require_enough_particles(gas, parameters);
    DEM_REQUIRE(friction_low >= 0. && friction_high > friction_low,
                "preparation friction range ["
                  << friction_low << ", " << friction_high << "] is invalid");
    // Every preparation is kept so that the best one is returned without
    // being recomputed.
    std::vector<PreparationResult> tried;
    const auto                     void_ratio = [&](const double friction) {
      tried.push_back(prepare_sample(gas, parameters, settings, friction));
      const double e =
        tried.back().converged ? tried.back().void_ratio : HUGE_VAL;
      if (settings.preparation_done)
        settings.preparation_done(friction, e, tried.back().steps);
      return e;
    };
    const SearchResult search = bracketed_search(void_ratio,
                                                 friction_low,
                                                 friction_high,
                                                 target_void_ratio,
                                                 tolerance,
                                                 max_iterations);
    for (PreparationResult &r : tried)
      if (r.preparation_friction == search.x)
        {
          PreparationResult result = std::move(r);
          result.iterations        = search.evaluations;
          result.converged         = search.converged && result.converged;
          return result;
        }
    DEM_REQUIRE(false, "internal error: best preparation not found");
  }
} // namespace femxdem::dem

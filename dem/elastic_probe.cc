#include "dem/elastic_probe.h"
#include <cmath>

#include "dem/assert.h"
#include "dem/conventions.h"

namespace femxdem::dem
{
  namespace
  {
    struct ProbePoint
    {
      double p, q, volumetric, shear;
    };

    ProbePoint
    measure(const PeriodicRve &rve, const Eigen::Matrix3d &strain0)
    {
      const SoilStress s = to_soil_stress(rve.measurements().stress);
      const SoilStrain e = to_soil_strain(rve.state().cell.strain - strain0);
      return {s.p, s.q, e.volumetric, e.shear};
    }

    /** Load along @p direction (a strain per unit amplitude), then unload. */
    std::pair<ProbePoint, ProbePoint>
    unload_reload(const PeriodicRve     &rve,
                  const Eigen::Matrix3d &direction,
                  const double           strain,
                  const std::uint64_t    loading_steps,
                  const std::uint64_t    relaxation_steps)
    {
      PeriodicRve probe(rve.parameters(), rve.state());
      probe.run(1); // sets the time step of a freshly built state
      const double          dt      = probe.state().time_step;
      const Eigen::Matrix3d strain0 = probe.state().cell.strain;
      const Eigen::Matrix3d L = direction * (strain / (loading_steps * dt));
      const CellControl     rest =
        CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero());
      probe.set_control(CellControl::velocity_gradient_control(L));
      probe.run(loading_steps);
      probe.set_control(rest);
      probe.run(relaxation_steps);
      const ProbePoint loaded = measure(probe, strain0);
      probe.set_control(CellControl::velocity_gradient_control(-L));
      probe.run(loading_steps);
      probe.set_control(rest);
      probe.run(relaxation_steps);
      return {loaded, measure(probe, strain0)};
    }
  } // namespace

  ElasticModuli
  probe_elastic_moduli(const PeriodicRve  &rve,
                       const double        strain,
                       const std::uint64_t loading_steps,
                       const std::uint64_t relaxation_steps)
  {
    DEM_REQUIRE(strain > 0. && strain < 1e-2,
                "probe strain " << strain << " is outside (0, 1e-2)");
    DEM_REQUIRE(loading_steps >= 1, "probe needs at least one loading step");
    ElasticModuli moduli;
    {
      const auto [a, b] = unload_reload(rve,
                                        -Eigen::Matrix3d::Identity() / 3.,
                                        strain,
                                        loading_steps,
                                        relaxation_steps);
      DEM_REQUIRE(a.volumetric != b.volumetric,
                  "volumetric probe did not move");
      moduli.bulk = (a.p - b.p) / (a.volumetric - b.volumetric);
    }
    {
      const Eigen::Vector3d d(0.5, 0.5, -1.);
      const auto [a, b] = unload_reload(rve,
                                        Eigen::Matrix3d(d.asDiagonal()),
                                        strain,
                                        loading_steps,
                                        relaxation_steps);
      DEM_REQUIRE(a.shear != b.shear, "deviatoric probe did not move");
      moduli.shear = (a.q - b.q) / (3. * (a.shear - b.shear));
    }
    DEM_REQUIRE(moduli.bulk > 0. && moduli.shear > 0.,
                "elastic probe gave non-positive moduli K = "
                  << moduli.bulk << " Pa, G = " << moduli.shear
                  << " Pa at p = " << -rve.measurements().stress.trace() / 3.
                  << " Pa: the packing is not elastic under the probe (not in "
                     "contact, or it rearranges: bonds crushed, overlaps "
                     "large)");
    return moduli;
  }

  PlasticStrains
  plastic_strains(const Eigen::Matrix3d &strain_since_start,
                  const Eigen::Matrix3d &stress,
                  const SoilStress      &stress0,
                  const ElasticModuli   &moduli)
  {
    const SoilStress s      = to_soil_stress(stress);
    const SoilStrain strain = to_soil_strain(strain_since_start);
    PlasticStrains   e;
    e.volumetric = strain.volumetric - (s.p - stress0.p) / moduli.bulk;
    e.shear      = strain.shear - (s.q - stress0.q) / (3. * moduli.shear);
    e.equivalent = std::sqrt(e.volumetric * e.volumetric + e.shear * e.shear);
    return e;
  }
} // namespace femxdem::dem

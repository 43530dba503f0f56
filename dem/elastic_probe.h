#ifndef femxdem_dem_elastic_probe_h
#define femxdem_dem_elastic_probe_h

/**
 * @file
 * Elastic moduli of an RVE by small unload-reload strain probes (spec
 * AMBIG-8), run on a COPY of the state so that the test itself is not
 * disturbed (the state is a value). A probe loads by a small strain, relaxes,
 * unloads by the same strain and relaxes again; the modulus is the secant of
 * the unloading branch:
 *   bulk  K = -(p_loaded - p_unloaded) / (eps_v,loaded - eps_v,unloaded),
 *   shear G = (q_loaded - q_unloaded) / (3 (eps_s,loaded - eps_s,unloaded)),
 * with the volumetric probe L = -rate I/3 and the deviatoric probe
 * L = rate diag(-1, 1/2, 1/2) (axial along z). Elastic strains along a path
 * are then eps_v^e = (p - p0)/K and eps_s^e = (q - q0)/(3G), and the plastic
 * parts eps^p = eps - eps^e (the "initial tangent moduli" reading of AMBIG-8).
 * Units SI; p, q, eps_v, eps_s compression positive.
 */

#include "dem/conventions.h"
#include "dem/rve.h"

namespace femxdem::dem
{
  struct ElasticModuli
  {
    double bulk  = 0.; ///< K [Pa]
    double shear = 0.; ///< G [Pa]
  };

  /**
   * Probe @p rve (unchanged) with strain amplitude @p strain, applied over
   * @p loading_steps steps, each branch followed by @p relaxation_steps steps
   * at rest.
   */
  ElasticModuli
  probe_elastic_moduli(const PeriodicRve  &rve,
                       const double        strain           = 1e-5,
                       const std::uint64_t loading_steps    = 1000,
                       const std::uint64_t relaxation_steps = 2000);

  /** Plastic strains along a path, compression positive [-] (AMBIG-8). */
  struct PlasticStrains
  {
    double volumetric = 0.; ///< eps_v^p = eps_v - (p - p0)/K
    double shear      = 0.; ///< eps_s^p = eps_s - (q - q0)/(3G)
    double equivalent = 0.; ///< eps_d^p = sqrt(eps_v^p^2 + eps_s^p^2)
  };

  /** Plastic strains for the cell strain @p strain_since_start (extension
   *  positive) at the tension-positive stress @p stress, from the state
   *  with soil stress @p stress0 and the moduli @p moduli. */
  PlasticStrains
  plastic_strains(const Eigen::Matrix3d &strain_since_start,
                  const Eigen::Matrix3d &stress,
                  const SoilStress      &stress0,
                  const ElasticModuli   &moduli);
} // namespace femxdem::dem

#endif

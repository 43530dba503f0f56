#ifndef femxdem_dem_element_tests_h
#define femxdem_dem_element_tests_h

/**
 * @file
 * The paper's element tests (He, Li & Rui 2024, section 2.2.2; spec 2.7) as
 * loading programs for the periodic cell, sigma_1 along z:
 *  - isotropic compression: sigma_x = sigma_y = sigma_z = s_k;
 *  - constant stress ratio (CSR): sigma_z = s_k, sigma_x = sigma_y = CSR s_k;
 *  - oedometric (1D): sigma_z = s_k, lateral strains zero;
 *    (the three above in stress increments s_k, each solved to equilibrium,
 *    spec AMBIG-12);
 *  - conventional triaxial (CTT): isotropic to sigma_3, then axial strain at
 *    a constant rate with sigma_x = sigma_y = sigma_3;
 *  - true triaxial (TTT): isotropic to p, then axial strain at constant p
 *    and b (eqs 21-22) with sigma_2 along x and sigma_3 along y.
 * The shear components are stress-controlled at zero throughout (the
 * paper's rigid walls are frictionless).
 * Inputs are soil-mechanics values (compression positive); the stages are
 * tension positive (dem/conventions.h).
 */

#include "dem/loading.h"

#include <string>
#include <vector>

namespace femxdem::dem
{
  enum class ElementTest
  {
    isotropic,
    constant_stress_ratio,
    oedometric,
    conventional_triaxial,
    true_triaxial
  };

  struct ElementTestSettings
  {
    ElementTest test = ElementTest::conventional_triaxial;
    /** Stress levels s_k of the incremental tests, compression [Pa]. */
    std::vector<double> stress_levels = {25e3, 50e3, 100e3, 200e3};
    /** sigma_3 / sigma_1 of the CSR test [-]. */
    double stress_ratio = 0.4;
    /**
     * CSR test: 0 = each level reached by the stress servo (capped at
     * max_strain_rate); > 0 = each level approached at this axial strain
     * rate [1/s] with the lateral stresses held at stress_ratio times the
     * axial one (StressPath::constant_ratio), then equilibrated at the level.
     */
    double csr_axial_strain_rate = 0.;
    /** sigma_3 of the CTT [Pa]. */
    double confining_pressure = 50e3;
    /** p of the TTT [Pa]. */
    double mean_stress = 50e3;
    /** b of the TTT [-]. */
    double intermediate_coefficient = 0.5;
    /** Axial strain rate of the shearing stages [1/s] (> 0: compression). */
    double axial_strain_rate = 20.;
    /** Axial strain at the end of shearing [-]. */
    double final_axial_strain = 0.1;
    /** Cap of servo strain rates [1/s]. */
    double max_strain_rate = 200.;
    /** Equilibrium: stress error (relative) and unbalanced-force ratio. */
    double stress_tolerance     = 0.01;
    double unbalanced_tolerance = 1e-4;
    /**
     * Incremental tests: after each stress level, unload to this fraction of
     * the level's stress targets and reload (both to equilibrium), so that
     * the elastic part of the strain can be read off the series; 0 = none.
     */
    double unload_fraction = 0.;
    /**
     * CTT/TTT: axial strains of the shearing (from its start, increasing,
     * below the final strain) at which the deviator is unloaded to
     * @p unload_fraction (0.5 if that is 0) of its value and reloaded.
     */
    std::vector<double> unload_reload_strains;
    /** Step budget of one stage. */
    std::uint64_t max_steps_per_stage = 5000000;
    /** Steps between output rows. */
    std::uint64_t output_interval = 2000;

    void
    validate() const;
  };

  /**
   * K0 preconsolidation (paper 2.2.1, spec 4.1 step 3): sigma_zz
   * servo-controlled to @p vertical_stress (compression) [Pa], zero lateral
   * strain, zero shear stress, to equilibrium (stress within 1 %,
   * unbalanced-force ratio <= @p unbalanced_tolerance).
   */
  LoadingStage
  k0_consolidation_stage(const double vertical_stress,
                         const double unbalanced_tolerance = 1e-4,
                         const double max_strain_rate      = 200.);

  /** The stages of the test described by @p settings. */
  std::vector<LoadingStage>
  make_element_test(const ElementTestSettings &settings);
} // namespace femxdem::dem

#endif

#include "dem/element_tests.h"

#include "dem/assert.h"

#include <cmath>
#include <sstream>

namespace femxdem::dem
{
  void
  ElementTestSettings::validate() const
  {
    const bool incremental = test == ElementTest::isotropic ||
                             test == ElementTest::constant_stress_ratio ||
                             test == ElementTest::oedometric;
    if (incremental)
      {
        DEM_REQUIRE(!stress_levels.empty(), "element test needs stress levels");
        for (const double s : stress_levels)
          DEM_REQUIRE(std::isfinite(s) && s > 0.,
                      "stress level " << s << " Pa must be positive");
      }
    DEM_REQUIRE(stress_ratio > 0. && stress_ratio <= 1.,
                "stress ratio " << stress_ratio << " is outside (0, 1]");
    DEM_REQUIRE(confining_pressure > 0. && mean_stress > 0.,
                "confining pressure and mean stress must be positive");
    DEM_REQUIRE(intermediate_coefficient >= 0. &&
                  intermediate_coefficient <= 1.,
                "b = " << intermediate_coefficient << " is outside [0, 1]");
    DEM_REQUIRE(axial_strain_rate > 0. && final_axial_strain > 0.,
                "axial strain rate and final axial strain must be positive");
    DEM_REQUIRE(max_strain_rate > 0., "maximum strain rate must be positive");
    DEM_REQUIRE(std::isfinite(csr_axial_strain_rate) &&
                  csr_axial_strain_rate >= 0.,
                "CSR strain rate " << csr_axial_strain_rate
                                   << " 1/s must be >= 0 (0: servo levels)");
    double previous = 0.;
    for (const double e : unload_reload_strains)
      {
        DEM_REQUIRE(e > previous && e < final_axial_strain,
                    "unload-reload strain " << e
                                            << " must increase and lie in (0, "
                                            << final_axial_strain << ")");
        previous = e;
      }
    DEM_REQUIRE(unload_fraction >= 0. && unload_fraction < 1.,
                "unload fraction " << unload_fraction << " is outside [0, 1)");
  }

  namespace
  {
    // The paper's walls are frictionless: no shear traction, so the shear
    // components of the cell are stress-controlled at zero in every stage.
    void
    free_shear(LoadingStage &stage)
    {
      for (int c = 3; c < 6; ++c)
        {
          stage.control.mode[c]   = ComponentControl::stress;
          stage.control.target[c] = 0.;
        }
    }

    LoadingStage
    equilibrium_stage(const ElementTestSettings &s, const std::string &name)
    {
      LoadingStage stage;
      free_shear(stage);
      stage.name                    = name;
      stage.control.max_strain_rate = s.max_strain_rate;
      stage.stop_at_equilibrium     = true;
      stage.stress_tolerance        = s.stress_tolerance;
      stage.unbalanced_tolerance    = s.unbalanced_tolerance;
      stage.max_steps               = s.max_steps_per_stage;
      stage.output_interval         = s.output_interval;
      return stage;
    }

    LoadingStage
    isotropic_stage(const ElementTestSettings &s, const double pressure)
    {
      std::ostringstream name;
      name << "isotropic " << pressure << " Pa";
      LoadingStage stage = equilibrium_stage(s, name.str());
      for (int c = 0; c < 3; ++c)
        {
          stage.control.mode[c]   = ComponentControl::stress;
          stage.control.target[c] = -pressure;
        }
      return stage;
    }

    LoadingStage
    shearing_stage(const ElementTestSettings &s, const std::string &name)
    {
      LoadingStage stage;
      free_shear(stage);
      stage.name                    = name;
      stage.control.max_strain_rate = s.max_strain_rate;
      stage.control.target[2]       = -s.axial_strain_rate;
      stage.stop_strain_component   = 2;
      stage.stop_strain_increment   = -s.final_axial_strain;
      stage.max_steps               = s.max_steps_per_stage;
      stage.output_interval         = s.output_interval;
      return stage;
    }
  } // namespace

  LoadingStage
  k0_consolidation_stage(const double vertical_stress,
                         const double unbalanced_tolerance,
                         const double max_strain_rate)
  {
    DEM_REQUIRE(vertical_stress > 0.,
                "K0 vertical stress " << vertical_stress << " Pa must be > 0");
    ElementTestSettings s;
    s.unbalanced_tolerance  = unbalanced_tolerance;
    s.max_strain_rate       = max_strain_rate;
    LoadingStage stage      = equilibrium_stage(s, "K0 preconsolidation");
    stage.control.mode[2]   = ComponentControl::stress;
    stage.control.target[2] = -vertical_stress;
    stage.output_interval   = 0;
    return stage;
  }

  namespace
  {
    /** Insert an unload and a reload stage after every stage of @p stages. */
    std::vector<LoadingStage>
    with_unload_reload(const std::vector<LoadingStage> &stages,
                       const double                     fraction)
    {
      std::vector<LoadingStage> cycled;
      for (const LoadingStage &stage : stages)
        {
          cycled.push_back(stage);
          if (!stage.stop_at_equilibrium)
            continue; // a CSR ramp: its level's equilibrium stage cycles
          LoadingStage unload = stage;
          unload.name += " unload";
          for (int c = 0; c < 3; ++c)
            if (unload.control.mode[c] == ComponentControl::stress)
              unload.control.target[c] *= fraction;
          cycled.push_back(unload);
          LoadingStage reload = stage;
          reload.name += " reload";
          cycled.push_back(reload);
        }
      return cycled;
    }

    /**
     * The shearing stage @p shear split at the unload-reload strains of
     * @p s: shear to each mark (strain from the start of shearing), unload
     * the deviator (axial strain rate reversed), then continue.
     */
    std::vector<LoadingStage>
    with_shear_cycles(const ElementTestSettings &s, const LoadingStage &shear)
    {
      const double fraction = s.unload_fraction > 0. ? s.unload_fraction : 0.5;
      std::vector<LoadingStage> stages;
      std::vector<double>       marks = s.unload_reload_strains;
      marks.push_back(s.final_axial_strain);
      for (std::size_t k = 0; k < marks.size(); ++k)
        {
          LoadingStage stage            = shear;
          stage.sets_strain_origin      = k == 0;
          stage.stop_strain_from_origin = true;
          stage.stop_strain_increment   = -marks[k];
          if (k > 0)
            stage.name += " (reload)";
          stages.push_back(stage);
          if (k + 1 < marks.size())
            {
              LoadingStage unload = shear;
              unload.name += " unload";
              unload.control.target[2]      = s.axial_strain_rate;
              unload.stop_strain_component  = -1;
              unload.stop_deviator_fraction = fraction;
              stages.push_back(unload);
            }
        }
      return stages;
    }
  } // namespace

  std::vector<LoadingStage>
  make_element_test(const ElementTestSettings &s)
  {
    s.validate();
    std::vector<LoadingStage> stages;
    const bool                incremental = s.test == ElementTest::isotropic ||
                             s.test == ElementTest::constant_stress_ratio ||
                             s.test == ElementTest::oedometric;
    switch (s.test)
      {
        case ElementTest::isotropic:
          for (const double level : s.stress_levels)
            stages.push_back(isotropic_stage(s, level));
          break;
        case ElementTest::constant_stress_ratio:
          for (const double level : s.stress_levels)
            {
              if (s.csr_axial_strain_rate > 0.)
                {
                  // At the set rate up to the level, sigma_3 following
                  // stress_ratio sigma_1; then equilibrated there (below).
                  LoadingStage ramp = equilibrium_stage(
                    s,
                    "csr ramp " + std::to_string(static_cast<long>(level)) +
                      " Pa");
                  ramp.stop_at_equilibrium   = false;
                  ramp.path                  = StressPath::constant_ratio;
                  ramp.stress_ratio          = s.stress_ratio;
                  ramp.control.mode[0]       = ComponentControl::stress;
                  ramp.control.mode[1]       = ComponentControl::stress;
                  ramp.control.target[2]     = -s.csr_axial_strain_rate;
                  ramp.stop_stress_component = 2;
                  ramp.stop_stress           = -level;
                  stages.push_back(ramp);
                }
              LoadingStage stage = equilibrium_stage(
                s,
                "csr " + std::to_string(static_cast<long>(level)) + " Pa");
              for (int c = 0; c < 3; ++c)
                stage.control.mode[c] = ComponentControl::stress;
              stage.control.target[0] = stage.control.target[1] =
                -s.stress_ratio * level;
              stage.control.target[2] = -level;
              stages.push_back(stage);
            }
          break;
        case ElementTest::oedometric:
          for (const double level : s.stress_levels)
            {
              LoadingStage stage = equilibrium_stage(
                s,
                "1d " + std::to_string(static_cast<long>(level)) + " Pa");
              stage.control.mode[2]   = ComponentControl::stress;
              stage.control.target[2] = -level;
              stages.push_back(stage);
            }
          break;
          case ElementTest::conventional_triaxial: {
            stages.push_back(isotropic_stage(s, s.confining_pressure));
            LoadingStage stage    = shearing_stage(s, "ctt shearing");
            stage.control.mode[0] = stage.control.mode[1] =
              ComponentControl::stress;
            stage.control.target[0] = stage.control.target[1] =
              -s.confining_pressure;
            for (const LoadingStage &part : with_shear_cycles(s, stage))
              stages.push_back(part);
            break;
          }
          case ElementTest::true_triaxial: {
            stages.push_back(isotropic_stage(s, s.mean_stress));
            LoadingStage stage    = shearing_stage(s, "ttt shearing");
            stage.control.mode[0] = stage.control.mode[1] =
              ComponentControl::stress;
            stage.path                     = StressPath::true_triaxial;
            stage.mean_stress              = s.mean_stress;
            stage.intermediate_coefficient = s.intermediate_coefficient;
            for (const LoadingStage &part : with_shear_cycles(s, stage))
              stages.push_back(part);
            break;
          }
      }
    if (incremental && s.unload_fraction > 0.)
      return with_unload_reload(stages, s.unload_fraction);
    return stages;
  }
} // namespace femxdem::dem

#include "dem/loading.h"

#include "dem/assert.h"
#include "dem/conventions.h"

#include <algorithm>
#include <cmath>

namespace femxdem::dem
{
  void
  LoadingStage::validate() const
  {
    control.validate();
    auto check_component = [&](const int c, const char *what) {
      DEM_REQUIRE(c >= -1 && c < 6,
                  "stage '" << name << "': " << what << " " << c
                            << " is not a Voigt index 0..5");
    };
    check_component(stop_strain_component, "stop strain component");
    check_component(stop_stress_component, "stop stress component");
    DEM_REQUIRE(std::isfinite(stop_strain_increment) &&
                  std::isfinite(stop_stress),
                "stage '" << name << "': stop values must be finite");
    DEM_REQUIRE(stress_tolerance > 0. && unbalanced_tolerance > 0.,
                "stage '" << name << "': tolerances must be positive");
    DEM_REQUIRE(check_interval >= 1 && max_steps >= 1,
                "stage '" << name
                          << "': check interval and step budget must be >= 1");
    if (path == StressPath::true_triaxial)
      {
        DEM_REQUIRE(mean_stress > 0.,
                    "stage '" << name << "': true triaxial mean stress "
                              << mean_stress << " Pa must be > 0");
        DEM_REQUIRE(intermediate_coefficient >= 0. &&
                      intermediate_coefficient <= 1.,
                    "stage '" << name << "': b = " << intermediate_coefficient
                              << " is outside [0, 1]");
        for (const int c :
             {axial_component, intermediate_component, minor_component})
          DEM_REQUIRE(c >= 0 && c < 3,
                      "stage '" << name
                                << "': true triaxial components must be "
                                << "normal components 0..2, got " << c);
        DEM_REQUIRE(control.mode[intermediate_component] ==
                        ComponentControl::stress &&
                      control.mode[minor_component] == ComponentControl::stress,
                    "stage '" << name << "': true triaxial lateral components "
                              << "must be stress-controlled");
      }
    if (path == StressPath::constant_ratio)
      {
        DEM_REQUIRE(stress_ratio > 0. && stress_ratio <= 1.,
                    "stage '" << name << "': stress ratio " << stress_ratio
                              << " is outside (0, 1]");
        for (const int c : {intermediate_component, minor_component})
          DEM_REQUIRE(c >= 0 && c < 3 &&
                        control.mode[c] == ComponentControl::stress,
                      "stage '" << name << "': constant-ratio lateral "
                                << "components must be stress-controlled "
                                << "normal components");
        DEM_REQUIRE(axial_component >= 0 && axial_component < 3 &&
                      control.mode[axial_component] ==
                        ComponentControl::strain_rate,
                    "stage '" << name << "': the constant-ratio axial "
                              << "component must be strain-rate controlled");
      }
  }

  std::vector<StageResult>
  run_stages(
    PeriodicRve                                                 &rve,
    const std::vector<LoadingStage>                             &stages,
    const std::function<void(std::size_t, const PeriodicRve &)> &observer)
  {
    Eigen::Matrix3d          origin = rve.state().cell.strain;
    std::vector<StageResult> results;
    for (std::size_t k = 0; k < stages.size(); ++k)
      results.push_back(run_stage(rve,
                                  stages[k],
                                  observer ?
                                    StageObserver([&, k](const PeriodicRve &r) {
                                      observer(k, r);
                                    }) :
                                    StageObserver(),
                                  &origin));
    return results;
  }

  std::string
  to_string(const StageEnd end)
  {
    switch (end)
      {
        case StageEnd::strain_reached:
          return "strain reached";
        case StageEnd::stress_reached:
          return "stress reached";
        case StageEnd::equilibrium:
          return "equilibrium";
        case StageEnd::step_budget:
          return "step budget";
      }
    return "?";
  }

  namespace
  {
    double
    component(const Eigen::Matrix3d &m, const int voigt)
    {
      return m(voigt_pairs[voigt][0], voigt_pairs[voigt][1]);
    }

    /** Update the lateral targets of a true triaxial stage (eqs 21-22). */
    void
    apply_true_triaxial(const LoadingStage    &stage,
                        const Eigen::Matrix3d &stress,
                        CellControl           &control)
    {
      const double p      = stage.mean_stress;
      const double b      = stage.intermediate_coefficient;
      const double sigma1 = -component(stress, stage.axial_component);
      const double sigma2 =
        ((3. - 3. * b) * p - (1. - 2. * b) * sigma1) / (2. - b);
      const double sigma3 = (3. * p - (1. + b) * sigma1) / (2. - b);
      control.target[stage.intermediate_component] = -sigma2;
      control.target[stage.minor_component]        = -sigma3;
    }

    /** Update the lateral targets of a constant-ratio stage. */
    void
    apply_constant_ratio(const LoadingStage    &stage,
                         const Eigen::Matrix3d &stress,
                         CellControl           &control)
    {
      const double axial = component(stress, stage.axial_component);
      control.target[stage.intermediate_component] = stage.stress_ratio * axial;
      control.target[stage.minor_component]        = stage.stress_ratio * axial;
    }

    /** Update the targets that follow the measured stress (stage.path). */
    void
    apply_path(const LoadingStage    &stage,
               const Eigen::Matrix3d &stress,
               CellControl           &control)
    {
      if (stage.path == StressPath::true_triaxial)
        apply_true_triaxial(stage, stress, control);
      else if (stage.path == StressPath::constant_ratio)
        apply_constant_ratio(stage, stress, control);
    }
  } // namespace

  StageResult
  run_stage(PeriodicRve         &rve,
            const LoadingStage  &stage,
            const StageObserver &observer,
            Eigen::Matrix3d     *strain_origin,
            StageCheckpoints    *checkpoints)
  {
    stage.validate();
    DEM_REQUIRE(strain_origin != nullptr ||
                  !(stage.sets_strain_origin || stage.stop_strain_from_origin),
                "stage '" << stage.name << "' uses a strain origin but none "
                          << "was given");
    const bool resumed =
      checkpoints != nullptr && checkpoints->progress.started;
    if (stage.sets_strain_origin && !resumed)
      *strain_origin = rve.state().cell.strain;
    StageProgress start;
    if (resumed)
      start = checkpoints->progress;
    else
      {
        start.started = true;
        start.strain0 = stage.stop_strain_from_origin ? *strain_origin :
                                                        rve.state().cell.strain;
        start.q0      = to_soil_stress(rve.measurements().stress).q;
        start.stress0 =
          stage.stop_stress_component >= 0 ?
            component(rve.measurements().stress, stage.stop_stress_component) :
            0.;
      }
    const Eigen::Matrix3d strain0 = start.strain0;
    const double          q0      = start.q0;
    const double          stress0 = start.stress0;
    // A resumed stage was checkpointed right after a check, when the control
    // had just been set from the measurements that the RVE state still holds:
    // the same control results.
    CellControl control = stage.control;
    apply_path(stage, rve.measurements().stress, control);
    if (stage.path == StressPath::constant_ratio &&
        stage.stop_stress_component == stage.axial_component)
      {
        // Towards the level: compression (the rate's magnitude, negative)
        // if the level is more compressive than the start, else extension
        // (the start may already be beyond the level, e.g. a sample
        // consolidated above the first level of a CSR).
        const double rate =
          std::abs(stage.control.target[stage.axial_component]);
        control.target[stage.axial_component] =
          stage.stop_stress < stress0 ? -rate : rate;
      }
    rve.set_control(control);
    StageResult           result;
    result.steps                     = start.steps;
    std::uint64_t       since_output = start.since_output;
    const std::uint64_t every        = checkpoints ? checkpoints->interval : 0;
    std::uint64_t       since_saved  = 0;
    while (result.steps < stage.max_steps)
      {
        const std::uint64_t n =
          std::min(stage.check_interval, stage.max_steps - result.steps);
        rve.run(n);
        result.steps += n;
        since_output += n;
        const Measurements &m = rve.measurements();
        if (stage.path != StressPath::fixed)
          {
            apply_path(stage, m.stress, control);
            rve.set_control(control);
          }
        if (observer && stage.output_interval > 0 &&
            since_output >= stage.output_interval)
          {
            observer(rve);
            since_output = 0;
          }
        if (stage.stop_strain_component >= 0 &&
            stage.stop_strain_increment != 0.)
          {
            const double change = component(rve.state().cell.strain - strain0,
                                            stage.stop_strain_component);
            if (change / stage.stop_strain_increment >= 1.)
              {
                result.end = StageEnd::strain_reached;
                break;
              }
          }
        if (stage.stop_deviator_fraction > 0. &&
            to_soil_stress(m.stress).q <= stage.stop_deviator_fraction * q0)
          {
            result.end = StageEnd::stress_reached;
            break;
          }
        if (stage.stop_stress_component >= 0)
          {
            const double s = component(m.stress, stage.stop_stress_component);
            if ((s - stage.stop_stress) * (stress0 - stage.stop_stress) <= 0.)
              {
                result.end = StageEnd::stress_reached;
                break;
              }
          }
        if (stage.stop_at_equilibrium)
          {
            const double scale = std::max(std::abs(m.stress.trace()) / 3., 1.);
            bool         balanced =
              m.unbalanced_force_ratio <= stage.unbalanced_tolerance;
            // ... and the servo at rest (a transient pass is no equilibrium).
            for (int c = 0; c < 6 && balanced; ++c)
              if (control.mode[c] == ComponentControl::stress)
                balanced =
                  std::abs(component(rve.state().cell.velocity_gradient, c)) <=
                  0.01 * control.max_strain_rate;
            for (int c = 0; c < 6 && balanced; ++c)
              if (control.mode[c] == ComponentControl::stress)
                balanced =
                  std::abs(component(m.stress, c) - control.target[c]) <=
                  stage.stress_tolerance *
                    std::max(std::abs(control.target[c]), scale);
            if (balanced)
              {
                result.end = StageEnd::equilibrium;
                break;
              }
          }
        since_saved += n;
        if (every > 0 && since_saved >= every && checkpoints->save)
          {
            StageProgress &p = checkpoints->progress;
            p                = start;
            p.steps          = result.steps;
            p.since_output   = since_output;
            checkpoints->save(p);
            since_saved = 0;
          }
      }
    const bool has_stop =
      (stage.stop_strain_component >= 0 && stage.stop_strain_increment != 0.) ||
      stage.stop_stress_component >= 0 || stage.stop_at_equilibrium ||
      stage.stop_deviator_fraction > 0.;
    result.converged = !has_stop || result.end != StageEnd::step_budget;
    if (observer && stage.output_interval > 0 && since_output > 0)
      observer(rve);
    return result;
  }
} // namespace femxdem::dem

#ifndef femxdem_dem_loading_h
#define femxdem_dem_loading_h

/**
 * @file
 * Loading programs of the periodic RVE (DESIGN "one engine, two drivers"):
 * a stage prescribes, per Voigt component, a strain rate or a stress target
 * (dem::CellControl), optionally a stress path that moves the targets with
 * the measured stress (true triaxial at constant p and b, paper eqs 21-22,
 * spec T1-T2), and stops when a strain or stress is reached, when the
 * stress-controlled components are in equilibrium, or at a step budget.
 * Element tests (CSR, 1D, CTT, TTT; spec 2.7) are sequences of stages; FEM
 * coupling is the stage "prescribed velocity gradient for n steps".
 *
 * Stresses and strains are tension/extension positive (dem/conventions.h);
 * the soil-mechanics form of a path (sigma_1 >= sigma_2 >= sigma_3 as
 * compressions) is converted at the driver's edge.
 */

#include "dem/rve.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace femxdem::dem
{
  /** Stress path applied on top of the stage's control. */
  enum class StressPath
  {
    /** Targets as given in the control. */
    fixed,
    /**
     * True triaxial at constant mean stress p and intermediate-stress
     * coefficient b (eqs 21-22): with sigma_1 = -sigma(axial) measured
     * (compression positive), the servo targets of the two lateral
     * components are sigma_2 = [(3 - 3b) p - (1 - 2b) sigma_1]/(2 - b) and
     * sigma_3 = [3p - (1 + b) sigma_1]/(2 - b) (as compressions).
     */
    true_triaxial,
    /**
     * Constant stress ratio under a prescribed axial strain rate (a CSR
     * test loaded at a set rate, paper 2.2.2 with the rate of issue 14):
     * the servo targets of the two lateral components follow the measured
     * axial stress, sigma_lateral = stress_ratio sigma_axial. With a stop
     * stress on the axial component, the axial rate's magnitude is applied
     * towards it (compression or extension, from the stress at the start).
     */
    constant_ratio
  };

  /** Why a stage ended. */
  enum class StageEnd
  {
    strain_reached,
    stress_reached,
    equilibrium,
    step_budget
  };

  /** One stage of a loading program. */
  struct LoadingStage
  {
    std::string name = "stage";
    CellControl control;

    StressPath path = StressPath::fixed;
    /** true_triaxial: mean stress p > 0 (compression) [Pa] and b in [0, 1]. */
    double mean_stress = 0., intermediate_coefficient = 0.;
    /** constant_ratio: sigma_lateral / sigma_axial in (0, 1] [-]. */
    double stress_ratio = 0.;
    /** true_triaxial: Voigt index of the axial (sigma_1) component, and of
     *  the components that carry sigma_2 and sigma_3. */
    int axial_component = 2, intermediate_component = 0, minor_component = 1;

    /** Stop when the strain of @p stop_strain_component has changed by
     *  @p stop_strain_increment during the stage (sign matters). 0 = off. */
    int    stop_strain_component = -1;
    double stop_strain_increment = 0.;
    /** Stop when sigma of @p stop_stress_component passes @p stop_stress
     *  (from its value at the start of the stage). -1 = off. */
    int    stop_stress_component = -1;
    double stop_stress           = 0.;
    /** Stop when every stress-controlled component is within
     *  @p stress_tolerance (relative, of max(|target|, p)) and the
     *  unbalanced-force ratio is <= @p unbalanced_tolerance. */
    bool stop_at_equilibrium = false;
    /** Stop when the deviator q has dropped to this fraction of its value
     *  at the start of the stage (unloading of a shearing test); 0 = off. */
    double stop_deviator_fraction = 0.;
    /** This stage records the cell strain at its start as the strain
     *  origin (see run_stage). */
    bool sets_strain_origin = false;
    /** The strain stop counts from the strain origin instead of from the
     *  start of the stage (so that reloading passes the unloaded strain). */
    bool   stop_strain_from_origin = false;
    double stress_tolerance        = 0.01;
    double unbalanced_tolerance    = 1e-4;

    /** Maximum number of steps of the stage. */
    std::uint64_t max_steps = 1000000;
    /** Steps between checks of the stop conditions and path updates. */
    std::uint64_t check_interval = 10;
    /** Steps between calls of the output callback (0 = never). */
    std::uint64_t output_interval = 0;

    /** Throw dem::Error naming the first inconsistent entry. */
    void
    validate() const;
  };

  /** Outcome of a stage. */
  struct StageResult
  {
    StageEnd      end   = StageEnd::step_budget;
    std::uint64_t steps = 0;
    /** True unless the step budget ended a stage that has other stop
     * conditions. */
    bool converged = false;
  };

  /** Called every output_interval steps (and at the end) during a stage. */
  using StageObserver = std::function<void(const PeriodicRve &)>;

  /**
   * What run_stage keeps besides the RVE state while a stage runs: with the
   * RVE state and the strain origin it continues the stage exactly where it
   * was (a checkpoint of a long element test, femxdem-rve --resume).
   */
  struct StageProgress
  {
    /** False: the stage has not started (run_stage starts it). */
    bool started = false;
    /** Strain the strain stop counts from [-]. */
    Eigen::Matrix3d strain0 = Eigen::Matrix3d::Zero();
    /** q and the stop stress component at the start of the stage [Pa]. */
    double        q0           = 0.;
    double        stress0      = 0.;
    std::uint64_t steps        = 0;
    std::uint64_t since_output = 0;
  };

  /**
   * Checkpoints of a stage: every @p interval steps (at a check of the stop
   * conditions that did not end the stage) run_stage fills @p progress and
   * calls @p save. A @p progress that has started is continued instead of
   * starting the stage.
   */
  struct StageCheckpoints
  {
    std::uint64_t                              interval = 0;
    StageProgress                              progress;
    std::function<void(const StageProgress &)> save;
  };

  /**
   * Run @p stage on @p rve. @p strain_origin (needed when the stage sets or
   * uses the origin) carries the strain origin between stages.
   * @p checkpoints: save the stage's progress every so many steps, or
   * continue a stage from a saved progress (see StageCheckpoints).
   */
  StageResult
  run_stage(PeriodicRve         &rve,
            const LoadingStage  &stage,
            const StageObserver &observer      = {},
            Eigen::Matrix3d     *strain_origin = nullptr,
            StageCheckpoints    *checkpoints   = nullptr);

  /** Run @p stages in order, sharing one strain origin. */
  std::vector<StageResult>
  run_stages(
    PeriodicRve                                                 &rve,
    const std::vector<LoadingStage>                             &stages,
    const std::function<void(std::size_t, const PeriodicRve &)> &observer = {});

  /** Human-readable name of a StageEnd. */
  std::string
  to_string(const StageEnd end);
} // namespace femxdem::dem

#endif

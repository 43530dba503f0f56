// Loading programs: each element-test path holds its prescribed components.
#include "dem/assert.h"
#include "dem/conventions.h"
#include "dem/element_tests.h"
#include "dem/loading.h"
#include "dem/sample_generation.h"

#include "expect_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

using namespace femxdem::dem;
using femxdem::testing::expect_error;

namespace
{
  class LoadingStageTest : public ::testing::Test
  {
  protected:
    static void
    SetUpTestSuite()
    {
      GasParameters gas;
      gas.n_particles = 200;
      gas.seed        = 4;
      PeriodicRve rve(parameters(), generate_periodic_gas(gas, parameters()));
      compact_isotropically(rve, 50e3, 1000., 0.01, 1e-3, 300000);
      rve.install_bonds();
      sample = new RveState(rve.state());
    }
    static void
    TearDownTestSuite()
    {
      delete sample;
    }
    static RveParameters
    parameters()
    {
      return RveParameters();
    }
    static RveState *sample;
  };
  RveState *LoadingStageTest::sample = nullptr;
} // namespace

TEST_F(LoadingStageTest, TrueTriaxialKeepsMeanStressAndB)
{
  PeriodicRve  rve(parameters(), *sample);
  LoadingStage stage;
  stage.name                     = "ttt";
  stage.control.mode[0]          = ComponentControl::stress;
  stage.control.mode[1]          = ComponentControl::stress;
  stage.control.target[2]        = -100.; // axial compression rate [1/s]
  stage.control.max_strain_rate  = 500.;
  stage.path                     = StressPath::true_triaxial;
  stage.mean_stress              = 50e3;
  stage.intermediate_coefficient = 0.5;
  stage.stop_strain_component    = 2;
  stage.stop_strain_increment    = -0.01;
  const StageResult r            = run_stage(rve, stage);
  EXPECT_EQ(r.end, StageEnd::strain_reached);
  const SoilStress s = to_soil_stress(rve.measurements().stress);
  EXPECT_NEAR(s.p, 50e3, 0.03 * 50e3);
  const double b =
    (s.principal[1] - s.principal[2]) / (s.principal[0] - s.principal[2]);
  EXPECT_GT(s.q, 10e3) << "the path must have sheared the sample";
  EXPECT_NEAR(b, 0.5, 0.08);
}

TEST_F(LoadingStageTest, ConstantStressRatioIncrementReachesEquilibrium)
{
  PeriodicRve  rve(parameters(), *sample);
  LoadingStage stage;
  stage.name = "csr";
  for (int c = 0; c < 3; ++c)
    stage.control.mode[c] = ComponentControl::stress;
  stage.control.target = {-0.5 * 100e3, -0.5 * 100e3, -100e3, 0., 0., 0.};
  stage.control.max_strain_rate = 200.;
  stage.stop_at_equilibrium     = true;
  stage.stress_tolerance        = 0.01;
  stage.unbalanced_tolerance    = 1e-3;
  stage.max_steps               = 400000;
  const StageResult r           = run_stage(rve, stage);
  EXPECT_EQ(r.end, StageEnd::equilibrium);
  EXPECT_TRUE(r.converged);
  const Eigen::Matrix3d &s = rve.measurements().stress;
  EXPECT_NEAR(s(2, 2), -100e3, 1e3);
  EXPECT_NEAR(s(0, 0) / s(2, 2), 0.5, 0.02);
  EXPECT_NEAR(s(1, 1) / s(2, 2), 0.5, 0.02);
  EXPECT_LE(rve.measurements().unbalanced_force_ratio, 1e-3);
}

// A CSR loaded at a set axial strain rate (StressPath::constant_ratio): the
// lateral stresses follow 0.5 of the axial one all the way (checked at every
// output row once the servo has caught up), and the stage stops where the
// axial stress passes its level. Bad stages are refused by name.
TEST_F(LoadingStageTest, ConstantRatioAtSetRateFollowsTheAxialStress)
{
  PeriodicRve  rve(parameters(), *sample);
  LoadingStage stage;
  stage.name            = "csr ramp";
  stage.control.mode[0] = stage.control.mode[1] = ComponentControl::stress;
  for (int c = 3; c < 6; ++c)
    stage.control.mode[c] = ComponentControl::stress;
  stage.control.target[2]       = -20.; // axial compression rate [1/s]
  stage.control.max_strain_rate = 200.;
  stage.path                    = StressPath::constant_ratio;
  stage.stress_ratio            = 0.5;
  stage.stop_stress_component   = 2;
  stage.stop_stress             = -100e3;
  stage.output_interval         = 500;
  double            worst       = 0.;
  int               rows        = 0;
  const StageResult r = run_stage(rve, stage, [&](const PeriodicRve &v) {
    const Eigen::Matrix3d &s = v.measurements().stress;
    if (++rows > 2 && s(2, 2) < -60e3) // past the first lateral unloading
      worst = std::max({worst,
                        std::abs(s(0, 0) / s(2, 2) - 0.5),
                        std::abs(s(1, 1) / s(2, 2) - 0.5)});
  });
  EXPECT_EQ(r.end, StageEnd::stress_reached);
  const Eigen::Matrix3d &s = rve.measurements().stress;
  EXPECT_LE(s(2, 2), -100e3);
  EXPECT_GT(s(2, 2), -110e3) << "overshoot of the level";
  EXPECT_GT(rows, 3);
  std::cout << "constant ratio: largest |sigma_lat / sigma_ax - 0.5| = "
            << worst << " over " << rows << " rows\n";
  EXPECT_LT(worst, 0.03);

  LoadingStage bad = stage;
  bad.stress_ratio = 1.5;
  expect_error([&] { run_stage(rve, bad); }, "stress ratio 1.5 is outside");
  bad                 = stage;
  bad.control.mode[2] = ComponentControl::stress; // no axial rate
  EXPECT_THROW(run_stage(rve, bad), Error);
}

TEST_F(LoadingStageTest, OedometricIncrementKeepsLateralStrainZero)
{
  PeriodicRve           rve(parameters(), *sample);
  const Eigen::Matrix3d strain0 = rve.state().cell.strain;
  LoadingStage          stage;
  stage.name                    = "1d";
  stage.control.mode[2]         = ComponentControl::stress;
  stage.control.target[2]       = -100e3;
  stage.control.max_strain_rate = 200.;
  stage.stop_at_equilibrium     = true;
  stage.unbalanced_tolerance    = 1e-3;
  stage.max_steps               = 400000;
  const StageResult r           = run_stage(rve, stage);
  EXPECT_EQ(r.end, StageEnd::equilibrium);
  const Eigen::Matrix3d d = rve.state().cell.strain - strain0;
  EXPECT_EQ(d(0, 0), 0.);
  EXPECT_EQ(d(1, 1), 0.);
  EXPECT_LT(d(2, 2), 0.);
  const double k0 =
    rve.measurements().stress(0, 0) / rve.measurements().stress(2, 2);
  EXPECT_GT(k0, 0.);
  EXPECT_LT(k0, 1.);
}

TEST_F(LoadingStageTest, StrainStopAndObserver)
{
  PeriodicRve  rve(parameters(), *sample);
  LoadingStage stage;
  stage.control.target[2]     = -50.;
  stage.stop_strain_component = 2;
  stage.stop_strain_increment = -1e-3;
  stage.output_interval       = 100;
  int               calls     = 0;
  const StageResult r =
    run_stage(rve, stage, [&](const PeriodicRve &) { ++calls; });
  EXPECT_EQ(r.end, StageEnd::strain_reached);
  const double expected_steps = 1e-3 / (50. * rve.state().time_step);
  EXPECT_NEAR(double(r.steps),
              expected_steps,
              stage.check_interval + 0.02 * expected_steps);
  EXPECT_GE(calls, int(r.steps / 100));
}

TEST_F(LoadingStageTest, InvalidStagesAreRejected)
{
  PeriodicRve  rve(parameters(), *sample);
  LoadingStage stage;
  stage.name                     = "bad";
  stage.path                     = StressPath::true_triaxial;
  stage.mean_stress              = 50e3;
  stage.intermediate_coefficient = 1.5;
  stage.control.mode[0] = stage.control.mode[1] = ComponentControl::stress;
  expect_error([&] { run_stage(rve, stage); }, "b = 1.5 is outside [0, 1]");
  stage.intermediate_coefficient = 0.5;
  stage.control.mode[1]          = ComponentControl::strain_rate;
  EXPECT_THROW(run_stage(rve, stage), Error);
}

TEST(SamplePreparation, BracketedSearchFindsTarget)
{
  int        calls = 0;
  const auto f     = [&](const double x) {
    ++calls;
    return 0.5 + 0.6 * x + 0.1 * x * x; // increasing, like e(mu_prep)
  };
  const SearchResult r = bracketed_search(f, 0., 1., 0.945, 0.005, 12);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.value, 0.945, 0.005);
  EXPECT_NEAR(f(r.x), r.value, 1e-15);
  EXPECT_LE(r.evaluations, 6);
  // Unbracketed targets are refused with both end values.
  try
    {
      bracketed_search(f, 0., 1., 2.0, 0.005, 12);
      FAIL() << "unbracketed target accepted";
    }
  catch (const Error &e)
    {
      EXPECT_NE(std::string(e.what()).find("is not bracketed"),
                std::string::npos);
      // f(0) = 0.5, f(1) = 1.2: the secant reaches 2.0 at x = 1.5/0.7.
      EXPECT_NE(std::string(e.what()).find("reaches the target at 2.14286"),
                std::string::npos)
        << e.what();
    }
  // A step function (a small RVE whose structure jumps): no convergence,
  // the best point is returned.
  const auto         step = [](const double x) { return x < 0.3 ? 0.7 : 1.2; };
  const SearchResult s    = bracketed_search(step, 0., 1., 0.945, 0.005, 8);
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(s.evaluations, 8);
}

TEST_F(LoadingStageTest, UnloadReloadCyclesOfIncrementalTests)
{
  ElementTestSettings settings;
  settings.test                          = ElementTest::oedometric;
  settings.stress_levels                 = {80e3};
  settings.unload_fraction               = 0.5;
  settings.unbalanced_tolerance          = 1e-3;
  const std::vector<LoadingStage> stages = make_element_test(settings);
  ASSERT_EQ(stages.size(), 3u);
  EXPECT_DOUBLE_EQ(stages[1].control.target[2], -40e3);
  EXPECT_DOUBLE_EQ(stages[2].control.target[2], -80e3);
  PeriodicRve rve(parameters(), *sample);
  double      e[3];
  for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(run_stage(rve, stages[k]).end, StageEnd::equilibrium);
      e[k] = rve.measurements().void_ratio;
    }
  // Unloading swells a little, reloading comes back close to the loaded state.
  EXPECT_GT(e[1], e[0]);
  EXPECT_LT(e[2], e[1]);
  EXPECT_LT(std::abs(e[2] - e[0]), 0.5 * (e[1] - e[0]) + 1e-4);
  settings.unload_fraction = 1.2;
  EXPECT_THROW(make_element_test(settings), Error);
}

TEST_F(LoadingStageTest, TriaxialUnloadReloadCycle)
{
  ElementTestSettings settings;
  settings.test                          = ElementTest::conventional_triaxial;
  settings.confining_pressure            = 50e3;
  settings.axial_strain_rate             = 100.;
  settings.final_axial_strain            = 0.006;
  settings.unload_reload_strains         = {0.003};
  settings.unload_fraction               = 0.4;
  settings.unbalanced_tolerance          = 1e-3;
  const std::vector<LoadingStage> stages = make_element_test(settings);
  ASSERT_EQ(stages.size(), 4u); // isotropic, shear, unload, shear (reload)
  PeriodicRve              rve(parameters(), *sample);
  std::vector<double>      q_end, axial_end;
  std::vector<StageResult> results =
    run_stages(rve, stages, [](std::size_t, const PeriodicRve &) {});
  ASSERT_EQ(results.size(), 4u);
  for (const StageResult &r : results)
    EXPECT_TRUE(r.converged);
  EXPECT_EQ(results[2].end, StageEnd::stress_reached);
  EXPECT_EQ(results[3].end, StageEnd::strain_reached);
  // Re-run stage by stage to look at q after each stage.
  PeriodicRve     again(parameters(), *sample);
  Eigen::Matrix3d origin = again.state().cell.strain;
  for (const LoadingStage &stage : stages)
    {
      run_stage(again, stage, {}, &origin);
      q_end.push_back(to_soil_stress(again.measurements().stress).q);
      axial_end.push_back(-(again.state().cell.strain - origin)(2, 2));
    }
  EXPECT_LE(q_end[2], 0.4 * q_end[1] * 1.05); // unloaded
  EXPECT_LT(axial_end[2], axial_end[1]);      // axial strain recovered
  EXPECT_NEAR(axial_end[3], 0.006, 0.0005);   // final strain from origin
  EXPECT_TRUE(again.state() == rve.state()) << "run_stages == run_stage loop";
  // Cycles need an origin.
  PeriodicRve no_origin(parameters(), *sample);
  EXPECT_THROW(run_stage(no_origin, stages[1]), Error);
}

// The progress callback of a compaction sees every check (200 steps), with
// the stage name and increasing step counts, and does not change the run.
TEST(Preparation, ProgressCallbackSeesEveryCheckAndChangesNothing)
{
  GasParameters gas;
  gas.n_particles               = 60;
  gas.seed                      = 2;
  const RveState          start = generate_periodic_gas(gas, RveParameters());
  PeriodicRve             silent(RveParameters(), start);
  const EquilibriumResult a =
    compact_isotropically(silent, 50e3, 1000., 0.05, 1e-1, 20000);
  std::vector<std::uint64_t> steps;
  std::string                stage;
  PeriodicRve                watched(RveParameters(), start);
  const EquilibriumResult    b = compact_isotropically(
    watched,
    50e3,
    1000.,
    0.05,
    1e-1,
    20000,
    200,
    [&](const std::string &s, std::uint64_t n, const Measurements &m) {
      stage = s;
      steps.push_back(n);
      EXPECT_TRUE(std::isfinite(m.void_ratio));
    },
    "test stage");
  EXPECT_EQ(stage, "test stage");
  ASSERT_EQ(steps.size(), b.steps / 200);
  for (std::size_t k = 0; k < steps.size(); ++k)
    EXPECT_EQ(steps[k], 200 * (k + 1));
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_TRUE(silent.state() == watched.state());
}

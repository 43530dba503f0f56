// FEM x DEM against RVE mode: a single cube element whose nodes all follow
// an affine displacement (so every Gauss point sees the prescribed strain)
// must give, step by step, the stress of the same sample driven directly by
// the RVE mode's loading stage with the same velocity gradients; and all
// Gauss points of a uniformly strained element carry the same stress.
// The sample file comes from FEMXDEM_SAMPLE (made by a ctest fixture).
#include "coupling/rve_material_point.h"
#include "coupling/rve_tangent.h"
#include "coupling/tensor_conversion.h"
#include "dem/degradation_fits.h"
#include "dem/loading.h"
#include "fem/models/linear_elastic.h"
#include "fem/quasi_static_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <tuple>

using namespace femxdem;
using namespace dealii;

namespace
{
  std::string
  sample_file()
  {
    const char *s = std::getenv("FEMXDEM_SAMPLE");
    return s ? s : "sample_150.h5";
  }

  // Displacement u = t (a z, 0, -c z): compression along z plus simple shear
  // xz.
  const double shear_rate = 0.004, axial_rate = 0.01;

  struct CouplingRun
  {
    std::vector<std::shared_ptr<const fem::ConstitutiveModel>> models;
    fem::ProblemParameters                                     parameters;
  };

  CouplingRun
  make_run(const unsigned int quadrature_order, const std::string &extra = "")
  {
    fem::ModelRegistry registry;
    fem::register_builtin_models(registry);
    coupling::register_dem_models(registry);
    ParameterHandler prm;
    fem::ProblemParameters::declare_parameters(prm);
    registry.declare_parameters(prm);
    const std::string u = std::to_string(shear_rate) + "*t*z, 0, -" +
                          std::to_string(axial_rate) + "*t*z";
    std::string bc;
    for (int id = 0; id < 6; ++id)
      bc += std::to_string(id) + ": xyz: " + u + (id < 5 ? "; " : "");
    prm.parse_input_from_string(
      "subsection Discretisation\n set Quadrature order = " +
      std::to_string(quadrature_order) +
      "\nend\nsubsection Material 0\n set Model = dem rve\n"
      " subsection dem rve\n  set Sample files = " +
      sample_file() +
      "\n  set Bulk modulus = 6e7\n  set Shear modulus = 3e7\n" + extra +
      " end\nend\nsubsection Boundary conditions\n set Dirichlet "
      "boundaries = " +
      bc + "\nend\n");
    CouplingRun run;
    run.parameters.parse_parameters(prm);
    run.parameters.output.vtu       = false;
    run.parameters.output.verbosity = 0;
    for (unsigned int id = 0; id < fem::ModelRegistry::n_material_ids; ++id)
      run.models.push_back(registry.create(prm, id, fem::ModelContext()));
    return run;
  }
} // namespace

TEST(OneElement, EqualsRveModeOnAStrainControlledPath)
{
  CouplingRun            run = make_run(1);
  fem::QuasiStaticSolver solver(MPI_COMM_WORLD, run.parameters, run.models);
  solver.setup();
  const auto &model  = dynamic_cast<const coupling::RveModel &>(*run.models[0]);
  const auto &sample = *model.samples().at(0);

  // RVE mode: the same sample, one loading stage per load step.
  dem::PeriodicRve rve(sample.parameters, sample.state);
  const double     dt_fem = 0.05, dt_dem = sample.parameters.time_step;
  double           worst = 0, worst_state = 0;
  std::uint64_t    dem_steps = 0;
  // The homogenised state variables of every point against the RVE-mode
  // engine's own measurements (by name, not position).
  const std::vector<std::string> names = model.state_variable_names();
  const auto                     at    = [&](const std::string &name) {
    const auto i = std::find(names.begin(), names.end(), name);
    EXPECT_NE(i, names.end()) << name;
    return std::size_t(i - names.begin());
  };
  for (int step = 0; step < 8; ++step)
    {
      const auto stats = solver.advance(dt_fem);
      ASSERT_TRUE(stats.converged) << stats.failure;
      Eigen::Matrix3d D   = Eigen::Matrix3d::Zero();
      D(0, 2)             = shear_rate * dt_fem;
      D(2, 2)             = -axial_rate * dt_fem;
      const auto        n = std::max<std::uint64_t>(2,
                                             std::ceil(D.cwiseAbs().maxCoeff() /
                                                       1e-5 * (1 - 1e-9)));
      dem::LoadingStage stage;
      stage.control =
        dem::CellControl::velocity_gradient_control(D / (double(n) * dt_dem));
      stage.max_steps   = n;
      const auto result = dem::run_stage(rve, stage);
      ASSERT_EQ(result.steps, n);
      const Eigen::Matrix3d &expected = rve.measurements().stress;
      dem_steps += n;
      const dem::Measurements &m = rve.measurements();
      unsigned int             n_points = 0;
      solver.for_each_point([&](const fem::QuadraturePointData &p) {
        ++n_points;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            {
              const double diff =
                std::abs(p.response.stress[i][j] - expected(i, j)) /
                expected.norm();
              // A NaN or Inf difference fails (std::max would drop a NaN).
              worst = std::isfinite(diff) ?
                        std::max(worst, diff) :
                        std::numeric_limits<double>::infinity();
            }
        std::vector<double> v;
        p.material->get_state_variables(v);
        ASSERT_EQ(v.size(), names.size());
        const double intact =
          double(rve.state().bonds.n_intact) / double(sample.n_bonds0);
        for (const double d :
             {std::abs(v[at("B_N")] - m.bond_degradation_number),
              std::abs(v[at("B_0")] - m.bond_degradation_stress),
              std::abs(v[at("void_ratio")] - m.void_ratio) / m.void_ratio,
              std::abs(v[at("coordination_number")] - m.coordination_number) /
                m.coordination_number,
              std::abs(v[at("intact_bond_fraction")] - intact),
              std::abs(v[at("dem_steps")] - double(dem_steps)),
              std::abs(v[at("B_sigma_law")] -
                       dem::exponential_degradation(v[at("eps_d_p")],
                                                    model.parameters().law_a,
                                                    model.parameters().law_b)),
              std::abs(v[at("B_sigma_error")] -
                       (v[at("B_sigma_law")] - v[at("B_sigma")]))})
          worst_state = std::max(worst_state, std::isfinite(d) ? d : 1e300);
      });
      ASSERT_EQ(n_points, 1u) << "quadrature order 1: one Gauss point";
    }
  std::cout << "largest state-variable difference FEM x DEM vs RVE mode: "
            << worst_state << " (B_N "
            << rve.measurements().bond_degradation_number << ", e "
            << rve.measurements().void_ratio << ")" << std::endl;
  EXPECT_LT(worst_state, 1e-9);
  std::cout << "largest relative stress difference FEM x DEM vs RVE mode: "
            << worst << std::endl;
  // Observed 8.3e-13 (docs/verification.md); asserted with a margin of 12x.
  EXPECT_LT(worst, 1e-11);
  // The RVE really deformed: the stress changed from the sample's.
  EXPECT_GT(
    (rve.measurements().stress - sample.state.measurements.stress).norm(),
    0.5 * sample.state.measurements.stress.norm());
}

TEST(OneElement, UniformStrainGivesTheSameStressAtEveryGaussPoint)
{
  CouplingRun            run = make_run(2);
  fem::QuasiStaticSolver solver(MPI_COMM_WORLD, run.parameters, run.models);
  solver.setup();
  std::vector<SymmetricTensor<2, 3>> stresses;
  for (int step = 0; step < 3; ++step)
    ASSERT_TRUE(solver.advance(0.05).converged);
  solver.for_each_point([&](const fem::QuadraturePointData &p) {
    stresses.push_back(p.response.stress);
  });
  ASSERT_EQ(stresses.size(), 8u);
  for (const auto &s : stresses)
    EXPECT_LT((s - stresses[0]).norm(), 1e-9 * stresses[0].norm());
}

TEST(RveModel, RefusesMissingAndCorruptSampleFiles)
{
  for (const std::string bad : {"no_such_sample.h5", "corrupt_sample.h5"})
    {
      if (bad == "corrupt_sample.h5")
        {
          std::ofstream out(bad);
          out << "this is not an HDF5 file\n";
        }
      coupling::RveModelParameters p;
      p.sample_files = {bad};
      try
        {
          coupling::RveModel model(p);
          FAIL() << bad << " accepted";
        }
      catch (const std::exception &e)
        {
          EXPECT_NE(std::string(e.what()).find(bad), std::string::npos)
            << e.what();
        }
    }
}

// A library of samples: each Gauss point gets one by a hash of (cell key,
// q), the same on every call (partition-free), and every sample is used.
TEST(RveModel, SampleLibraryAssignmentIsDeterministic)
{
  coupling::RveModelParameters p;
  p.sample_files  = {sample_file(), sample_file(), sample_file()};
  p.bulk_modulus  = 6e7;
  p.shear_modulus = 3e7;
  coupling::RveModel model(p);
  ASSERT_EQ(model.samples().size(), 3u);
  std::vector<unsigned int> used(3, 0);
  for (std::uint64_t cell = 0; cell < 40; ++cell)
    for (unsigned int q = 0; q < 8; ++q)
      {
        fem::PointInfo info;
        info.cell_key       = 0x9e3779b97f4a7c15ull * (cell + 1);
        info.q_point        = q;
        const std::size_t k = model.sample_index(info);
        ASSERT_LT(k, 3u);
        EXPECT_EQ(k, model.sample_index(info));
        ++used[k];
      }
  for (const unsigned int n : used)
    EXPECT_GT(n, 60u); // 320 points over 3 samples: none starved
}

namespace
{
  /** One DEM point of the test sample with @p configure applied. */
  std::unique_ptr<fem::MaterialPoint>
  make_point(
    const std::function<void(coupling::RveModelParameters &)> &configure,
    std::shared_ptr<coupling::RveModel>                       &model)
  {
    coupling::RveModelParameters p;
    p.sample_files        = {sample_file()};
    p.bulk_modulus        = 6e7;
    p.shear_modulus       = 3e7;
    p.tangent = coupling::RveModelParameters::Tangent::sample_moduli;
    p.max_strain_per_step = 1e-5;
    configure(p);
    model = std::make_shared<coupling::RveModel>(p);
    return model->create_material_point(fem::PointInfo());
  }

  Tensor<2, 3>
  axial(const double e, const double shear = 0)
  {
    Tensor<2, 3> g;
    g[2][2] = -e;
    g[0][2] = shear;
    return g;
  }

  /** The sample driven as a point's first increment axial(5e-4): 50 steps
   *  at the PC4 rate, then left at L = 0 (the relaxation's control). */
  dem::PeriodicRve
  loaded_by_hand(const coupling::RveSample &s)
  {
    dem::PeriodicRve rve(s.parameters, s.state);
    Eigen::Matrix3d  D = Eigen::Matrix3d::Zero();
    D(2, 2)            = -5e-4;
    rve.set_control(dem::CellControl::velocity_gradient_control(
      D / (50. * s.parameters.time_step)));
    rve.run(50);
    rve.set_control(
      dem::CellControl::velocity_gradient_control(Eigen::Matrix3d::Zero()));
    return rve;
  }
} // namespace

// Continue trials below: a small correction of the last trial runs only its
// own DEM steps from that trial's state (counted as continued); a large one,
// and any trial after the committed gradient was asked for (a failed step),
// re-runs the whole increment from the committed state. With the option off
// every trial re-runs the increment.
TEST(RvePoint, ContinuedTrialsRunOnlyTheCorrection)
{
  std::shared_ptr<coupling::RveModel> m0, m1;
  auto                                restart = make_point([](auto &) {}, m0);
  auto  cont = make_point([](auto &p) { p.continue_below = 0.2; }, m1);
  auto &c    = coupling::rve_counters();
  const Tensor<2, 3> a = axial(5e-4), b = axial(5.1e-4, 2e-6),
                     far = axial(8e-4);

  auto steps = [&](fem::MaterialPoint &point, const Tensor<2, 3> &g) {
    const auto before = coupling::dem_particle_steps_total();
    const auto full0 = c.full.load(), cont0 = c.continued.load();
    const auto r = point.evaluate(g, 1.0);
    EXPECT_TRUE(r.converged) << r.message;
    return std::make_tuple(coupling::dem_particle_steps_total() - before,
                           c.full.load() - full0,
                           c.continued.load() - cont0);
  };
  const std::uint64_t n_p = m0->samples()[0]->state.particles.size();
  // 5e-4 in steps of 1e-5: 50 DEM steps; the correction 1e-5: 1 -> 2 (min).
  EXPECT_EQ(steps(*restart, a), std::make_tuple(50 * n_p, 1ul, 0ul));
  EXPECT_EQ(steps(*restart, b), std::make_tuple(51 * n_p, 1ul, 0ul));
  EXPECT_EQ(steps(*cont, a), std::make_tuple(50 * n_p, 1ul, 0ul));
  EXPECT_EQ(steps(*cont, b), std::make_tuple(2 * n_p, 0ul, 1ul));
  // Path dependence is small on this elastic-ish path: the stresses agree
  // to a few percent of the stress norm.
  const auto rs = restart->evaluate(b, 1.0).stress,
             cs = cont->evaluate(b, 1.0).stress;
  EXPECT_NE(rs, cs);
  EXPECT_LT((rs - cs).norm(), 0.05 * rs.norm());
  // Far from the last trial: the whole increment again.
  EXPECT_EQ(steps(*cont, far), std::make_tuple(80 * n_p, 1ul, 0ul));
  // The committed gradient (a failed step) drops the trial states.
  cont->evaluate(Tensor<2, 3>(), 1.0);
  EXPECT_EQ(steps(*cont, b), std::make_tuple(51 * n_p, 1ul, 0ul));
}

// DEM steps per trial = fixed per load step: the step's first trial sets n
// for its later trials (51 -> 50 here), until a trial needs more than 1.25 n;
// a commit starts the next step afresh.
TEST(RvePoint, FixedStepsPerLoadStep)
{
  std::shared_ptr<coupling::RveModel> m;
  auto point = make_point([](auto &p) { p.steps_per_step = true; }, m);
  const std::uint64_t n_p   = m->samples()[0]->state.particles.size();
  auto                steps = [&](const Tensor<2, 3> &g) {
    const auto before = coupling::dem_particle_steps_total();
    EXPECT_TRUE(point->evaluate(g, 1.0).converged);
    return (coupling::dem_particle_steps_total() - before) / n_p;
  };
  EXPECT_EQ(steps(axial(5e-4)), 50u);
  EXPECT_EQ(steps(axial(5.1e-4)), 50u);
  EXPECT_EQ(steps(axial(6.2e-4)), 50u);
  EXPECT_EQ(steps(axial(6.3e-4)), 63u); // > 1.25 x 50
  point->commit();
  EXPECT_EQ(steps(axial(6.3e-4 + 1e-4)), 10u);
}

// Relaxation tolerance: after the loading steps the point runs steps at L = 0
// in chunks of Relaxation check until the unbalanced-force ratio is at most
// the tolerance. The same sample driven by hand (50 loading steps, then that
// many steps at L = 0) is below the tolerance only at the last chunk, and
// gives bitwise the point's stress; the cap stops it.
TEST(RvePoint, RelaxationStopsAtTheUnbalancedTolerance)
{
  const double                        tol = 2e-3;
  std::shared_ptr<coupling::RveModel> m, m_cap;
  auto point  = make_point([&](auto &p) { p.relaxation_tolerance = tol; }, m);
  auto capped = make_point(
    [&](auto &p) {
      p.relaxation_tolerance = 1e-12;
      p.max_relaxation_steps = 25;
      p.relaxation_check     = 10;
    },
    m_cap);
  auto      &c       = coupling::rve_counters();
  const auto before  = c.relaxation_steps.load();
  const auto capped0 = c.relaxation_capped.load();
  const auto r       = point->evaluate(axial(5e-4), 1.0);
  const auto added   = c.relaxation_steps.load() - before;
  EXPECT_EQ(c.relaxation_capped.load(), capped0); // reached the tolerance
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_GT(added, 0u);
  EXPECT_EQ(added % 10, 0u);

  dem::PeriodicRve rve = loaded_by_hand(*m->samples()[0]);
  // Above the tolerance at every check before the last (the first chunk
  // below it ends the relaxation), below it at the last.
  for (std::uint64_t done = 0; done < added; done += 10)
    {
      EXPECT_GT(rve.measurements().unbalanced_force_ratio, tol)
        << "after " << done << " relaxation steps";
      rve.run(10);
    }
  EXPECT_LE(rve.measurements().unbalanced_force_ratio, tol);
  EXPECT_EQ(coupling::to_symmetric_tensor(rve.measurements().stress), r.stress);

  const auto before_cap = c.relaxation_steps.load();
  EXPECT_TRUE(capped->evaluate(axial(5e-4), 1.0).converged);
  EXPECT_EQ(c.relaxation_steps.load() - before_cap, 25u); // 10 + 10 + 5
  EXPECT_EQ(c.relaxation_capped.load(), capped0 + 1);     // counted
}

// Relaxation stress tolerance: the steps at L = 0 stop at the first chunk of
// Relaxation check steps over which the stress moved by at most the
// tolerance times |sigma|; the same sample driven by hand moves by more at
// every chunk before it and gives bitwise the point's stress. With both
// criteria the first one met stops (here the stress test, long before the
// unbalanced force reaches 1e-12).
TEST(RvePoint, RelaxationStopsWhenTheStressIsSteady)
{
  const double                        tol = 1e-3;
  std::shared_ptr<coupling::RveModel> m, m_both;
  auto                                point = make_point(
    [&](auto &p) {
      p.relaxation_stress_tolerance = tol;
      p.max_relaxation_steps        = 5000;
    },
    m);
  auto both = make_point(
    [&](auto &p) {
      p.relaxation_stress_tolerance = tol;
      p.relaxation_tolerance        = 1e-12;
      p.max_relaxation_steps        = 5000;
    },
    m_both);
  auto      &c       = coupling::rve_counters();
  const auto before  = c.relaxation_steps.load();
  const auto capped0 = c.relaxation_capped.load();
  const auto r       = point->evaluate(axial(5e-4), 1.0);
  const auto added   = c.relaxation_steps.load() - before;
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(c.relaxation_capped.load(), capped0);
  ASSERT_GT(added, 10u); // not steady after the first chunk
  EXPECT_LT(added, 5000u);
  EXPECT_EQ(added % 10, 0u);

  dem::PeriodicRve rve = loaded_by_hand(*m->samples()[0]);
  for (std::uint64_t done = 0; done < added; done += 10)
    {
      const Eigen::Matrix3d last = rve.measurements().stress;
      rve.run(10);
      const Eigen::Matrix3d &now    = rve.measurements().stress;
      const double           change = (now - last).norm() / now.norm();
      if (done + 10 < added)
        EXPECT_GT(change, tol) << "after " << done + 10 << " steps";
      else
        EXPECT_LE(change, tol);
    }
  EXPECT_EQ(coupling::to_symmetric_tensor(rve.measurements().stress), r.stress);

  const auto before_both = c.relaxation_steps.load();
  EXPECT_EQ(both->evaluate(axial(5e-4), 1.0).stress, r.stress);
  EXPECT_EQ(c.relaxation_steps.load() - before_both, added);
}

// Maximum inertial number: the steps of an increment are at least those that
// keep I = |sym D| d_mean sqrt(rho / p) / (n dt) at the limit (p of the
// committed state); a limit loose enough leaves the strain criterion's n.
TEST(RvePoint, InertialNumberSetsTheStepsOfAnIncrement)
{
  std::shared_ptr<coupling::RveModel> m0;
  make_point([](auto &) {}, m0);
  const auto      &s = *m0->samples()[0];
  dem::PeriodicRve rve(s.parameters, s.state);
  const double     p = -rve.measurements().stress.trace() / 3.;
  ASSERT_GT(p, 0.);
  double d = 0;
  for (const double r : s.state.particles.radius)
    d += 2 * r;
  d /= s.state.particles.size();
  // With a shear part, |sym D| (Frobenius, the inertial number's norm) =
  // sqrt(e^2 + g^2 / 2) differs from max |D_ij| = e: a wrong norm changes n.
  const double e = 5e-4, g = 4e-4;
  const double i100 =
    std::sqrt(e * e + g * g / 2) * d *
    std::sqrt(s.parameters.contact.density * s.parameters.density_scaling / p) /
    (100. * s.parameters.time_step);
  auto steps = [&](const double limit) {
    std::shared_ptr<coupling::RveModel> m;
    auto point = make_point([&](auto &q) { q.max_inertial_number = limit; }, m);
    const std::uint64_t n_p    = s.state.particles.size();
    const auto          before = coupling::dem_particle_steps_total();
    EXPECT_TRUE(point->evaluate(axial(e, g), 1.0).converged);
    return (coupling::dem_particle_steps_total() - before) / n_p;
  };
  EXPECT_EQ(steps(i100), 100u);
  EXPECT_EQ(steps(i100 / 3), 300u);
  EXPECT_EQ(steps(i100 * 10), 50u); // the strain criterion: 5e-4 / 1e-5
}

// Elastic prediction, on the quasi-static (relaxed) path where it is meant
// to be used. Two DEM increments of the same axial strain make the secant;
// if the second matched the tangent prediction of the first within the
// tolerance, the next steps are predicted without DEM as sigma_2 + (sigma_2
// - sigma_1); after Elastic prediction every of them the point runs DEM
// with the whole pending strain, bitwise as a point that never predicted
// and jumped to that strain in one increment; a reversed step, a zero
// tolerance and a zero stress-ratio limit each run DEM; a checkpoint
// record taken while strain is pending restores the same continuation.
TEST(RvePoint, ElasticPredictionSkipsDemAndCarriesThePendingStrain)
{
  const auto configure = [](coupling::RveModelParameters &p) {
    p.relaxation_tolerance     = 1e-3;
    p.max_relaxation_steps     = 3000;
    p.elastic_prediction       = true;
    p.elastic_prediction_every = 3;
    // q/p moves by about 0.05 per 1e-4 of axial strain here.
    p.elastic_prediction_stress_ratio = 0.2;
  };
  std::shared_ptr<coupling::RveModel> m, m_ref, m_strict, m_ratio, m_copy;
  auto                                point = make_point(configure, m);
  auto                                ref   = make_point(
    [](auto &p) {
      p.relaxation_tolerance = 1e-3;
      p.max_relaxation_steps = 3000;
    },
    m_ref);
  auto strict = make_point(
    [&](auto &p) {
      configure(p);
      p.elastic_prediction_tolerance = 0;
    },
    m_strict);
  auto ratio = make_point(
    [&](auto &p) {
      configure(p);
      p.elastic_prediction_stress_ratio = 0;
    },
    m_ratio);
  auto      &c     = coupling::rve_counters();
  const auto count = [&](fem::MaterialPoint &pt, const double e) {
    const auto steps0 = coupling::dem_particle_steps_total();
    const auto pred0  = c.predicted.load();
    const auto r      = pt.evaluate(axial(e), 1.0);
    EXPECT_TRUE(r.converged) << r.message;
    pt.commit();
    const bool predicted = c.predicted.load() > pred0;
    EXPECT_EQ(predicted, r.predicted);
    EXPECT_EQ(predicted, coupling::dem_particle_steps_total() == steps0);
    return std::make_pair(predicted, r.stress);
  };
  const auto s1 = count(*point, 1e-4), s2 = count(*point, 2e-4);
  EXPECT_FALSE(s1.first); // no secant yet
  EXPECT_FALSE(s2.first); // the first secant is tested by this increment
  const auto s3 = count(*point, 3e-4);
  ASSERT_TRUE(s3.first) << "the second relaxed increment of the bonded "
                           "sample was not elastic within 5 %";
  const SymmetricTensor<2, 3> extrapolated =
    s2.second + (s2.second - s1.second);
  EXPECT_LT((s3.second - extrapolated).norm(), 1e-12 * s3.second.norm());
  EXPECT_TRUE(count(*point, 4e-4).first);
  EXPECT_TRUE(count(*point, 5e-4).first);
  // A checkpoint record with 3e-4 of strain pending.
  std::vector<char> record;
  point->save(record);
  auto copy = make_point(configure, m_copy);
  copy->load(record);

  const auto s6 = count(*point, 6e-4); // Elastic prediction every = 3
  EXPECT_FALSE(s6.first);
  EXPECT_EQ(count(*copy, 6e-4), s6);
  count(*ref, 1e-4);
  count(*ref, 2e-4);
  EXPECT_EQ(count(*ref, 6e-4).second, s6.second); // 2e-4 -> 6e-4 in one run

  const auto reversed = count(*point, 5e-4);
  EXPECT_FALSE(reversed.first);
  EXPECT_EQ(count(*copy, 5e-4), reversed);

  for (const double e : {1e-4, 2e-4, 3e-4, 4e-4})
    {
      EXPECT_FALSE(count(*strict, e).first) << e;
      EXPECT_FALSE(count(*ratio, e).first) << e;
    }
}

// An engine error inside an evaluation (a blow-up, an inverted cell: every
// DEM check throws dem::Error) is a failed evaluation, not a crash:
// evaluate() returns converged = false with the engine's message and the
// sample named, and the point still answers the committed state (what the
// solver asks for when it cuts the step; that a failed evaluation cuts the
// step is StepCutting.RefusedEvaluationCutsTheStepAndTheRunCompletes). A
// real blow-up is hard to provoke here: below the critical step the
// explicit scheme stays stable however large the strain per DEM step, and
// FIRE halves its own step when the power turns negative (seen: 50 %
// strain in 5 steps, and FIRE allowed 20x the engine's step, both ran).
// So the increment is 150 % compression in one DEM step, which inverts the
// cell (before PeriodicCell::advance checked the volume this ran on with a
// negative volume and a stress of the wrong sign).
TEST(RvePoint, EngineErrorIsAFailedEvaluation)
{
  std::shared_ptr<coupling::RveModel> m;
  auto                                point = make_point(
    [](auto &p) {
      p.max_strain_per_step = 10.;
      p.min_steps           = 1;
    },
    m);
  const auto failed = point->evaluate(axial(1.5), 1.0);
  EXPECT_FALSE(failed.converged);
  EXPECT_NE(failed.message.find("DEM RVE (" + sample_file() + "): "),
            std::string::npos)
    << failed.message;
  EXPECT_NE(failed.message.find("inverts or collapses it in one step"),
            std::string::npos)
    << failed.message;
  const auto committed = point->evaluate(Tensor<2, 3>(), 1.0);
  EXPECT_TRUE(committed.converged) << committed.message;
  EXPECT_TRUE(std::isfinite(committed.stress.norm()));
  EXPECT_GT(committed.stress.norm(), 0.);
  const auto small = point->evaluate(axial(1e-5), 1.0);
  EXPECT_TRUE(small.converged) << small.message;
}

// 'Relaxation method = FIRE' without any relaxation would relax nothing:
// refused at parse time with the entries named; with Relaxation steps the
// point runs them (counted) and answers a finite stress.
TEST(RvePoint, FireWithoutRelaxationIsRefused)
{
  try
    {
      make_run(1, "  set Relaxation method = FIRE\n");
      FAIL() << "FIRE without relaxation accepted";
    }
  catch (const std::exception &e)
    {
      EXPECT_NE(std::string(e.what()).find(
                  "'Relaxation method = FIRE' relaxes nothing without"),
                std::string::npos)
        << e.what();
    }
  std::shared_ptr<coupling::RveModel> m;
  auto                                point = make_point(
    [](auto &p) {
      p.relaxation_fire  = true;
      p.relaxation_steps = 100;
    },
    m);
  const auto before = coupling::dem_particle_steps_total();
  const auto r      = point->evaluate(axial(5e-4), 1.0);
  ASSERT_TRUE(r.converged) << r.message;
  const std::uint64_t n_p = m->samples()[0]->state.particles.size();
  EXPECT_EQ(coupling::dem_particle_steps_total() - before, (50 + 100) * n_p);
  EXPECT_TRUE(std::isfinite(r.stress.norm()));
}

// coupling::secant_tangent as a pure function: a softening increment
// (negative work) is clamped to the minimum factor, C_s : n = a_min C : n;
// a stiffer-than-elastic one to C itself; an increment whose elastic stress
// is below 1e-3 |sigma_n| (or none) keeps the committed tangent.
TEST(RveTangent, SecantIsClampedAndKeepsTheCommittedTangentBelowTheNoise)
{
  const SymmetricTensor<4, 3> C = fem::isotropic_stiffness(3e8, 1.5e8);
  SymmetricTensor<2, 3>       de, sigma_n;
  de[2][2]      = -1e-3;
  de[0][0]      = 3e-4;
  sigma_n[0][0] = sigma_n[1][1] = sigma_n[2][2] = -1e5;
  const SymmetricTensor<4, 3> committed         = 0.5 * C;
  const SymmetricTensor<2, 3> m                 = C * de;
  const double                work              = de * m;
  // Softening: d_sigma against the elastic stress.
  const auto soft =
    coupling::secant_tangent(C, de, -0.1 * m, sigma_n, committed, 0.05);
  EXPECT_LT((soft * de - 0.05 * m).norm(), 1e-12 * m.norm());
  EXPECT_NEAR(de * (soft * de), 0.05 * work, 1e-12 * work);
  // Stiffer than elastic: clamped to 1, C itself.
  const auto stiff =
    coupling::secant_tangent(C, de, 2. * m, sigma_n, committed, 0.05);
  EXPECT_LT((stiff - C).norm(), 1e-12 * C.norm());
  // A secant inside the clamp: a = 0.4.
  const auto mid =
    coupling::secant_tangent(C, de, 0.4 * m, sigma_n, committed, 0.05);
  EXPECT_LT((mid * de - 0.4 * m).norm(), 1e-12 * m.norm());
  // Below the noise: |C : de| = 1e-4 |sigma_n| keeps the committed tangent.
  const SymmetricTensor<2, 3> tiny = (1e-4 * sigma_n.norm() / m.norm()) * de;
  EXPECT_EQ(
    coupling::secant_tangent(C, tiny, C * tiny, sigma_n, committed, 0.05),
    committed);
  // No increment: the committed tangent (through the noise test; work <= 0
  // cannot occur for a nonzero increment with C positive definite).
  EXPECT_EQ(coupling::secant_tangent(C,
                                     SymmetricTensor<2, 3>(),
                                     m,
                                     sigma_n,
                                     committed,
                                     0.05),
            committed);
}

// Tangent = sample secant: the sample's C softened along the increment from
// the committed state to the increment's work secant (deps : C_s : deps =
// dsigma : deps), elastic across it (C-orthogonal strains keep C), symmetric
// positive definite; an increment below the noise keeps the committed
// tangent, and the commit keeps the trial's (the last step's secant).
TEST(RvePoint, SecantTangentIsTheWorkSecantAlongTheIncrement)
{
  const double                        K = 3e8, G = 1.5e8;
  std::shared_ptr<coupling::RveModel> m;
  auto                                point = make_point(
    [&](auto &p) {
      p.tangent = coupling::RveModelParameters::Tangent::sample_secant;
      p.bulk_modulus  = K;
      p.shear_modulus = G;
    },
    m);
  const SymmetricTensor<4, 3> C  = fem::isotropic_stiffness(K, G);
  const auto                  r0 = point->evaluate(Tensor<2, 3>(), 1.0);
  EXPECT_EQ(r0.tangent, C); // nothing learnt yet
  const Tensor<2, 3>          g  = axial(2e-3, 5e-4);
  const auto                  r  = point->evaluate(g, 1.0);
  const SymmetricTensor<2, 3> de = symmetrize(g), ds = r.stress - r0.stress;
  const double                work = de * (C * de);
  const double                a    = (ds * de) / work;
  std::cout << "secant factor a = " << a << std::endl;
  ASSERT_GT(a, 0.05); // inside the clamp, so the secant itself is tested
  ASSERT_LT(a, 1.);
  EXPECT_NEAR(de * (r.tangent * de), ds * de, 1e-12 * work);
  EXPECT_LT((r.tangent * de - a * (C * de)).norm(), 1e-12 * (C * de).norm());
  // Across the increment (C-orthogonal): the elastic stiffness.
  SymmetricTensor<2, 3> d;
  d[0][1] = 1e-3;
  d[1][1] = 2e-4;
  d -= ((d * (C * de)) / work) * de;
  EXPECT_LT((r.tangent * d - C * d).norm(), 1e-12 * (C * d).norm());
  // Major symmetry and positive definiteness on the Voigt basis.
  std::array<SymmetricTensor<2, 3>, 6> e;
  for (unsigned int k = 0; k < 6; ++k)
    e[k][SymmetricTensor<2, 3>::unrolled_to_component_indices(k)] = 1;
  for (unsigned int i = 0; i < 6; ++i)
    for (unsigned int j = 0; j < 6; ++j)
      EXPECT_NEAR(e[i] * (r.tangent * e[j]),
                  e[j] * (r.tangent * e[i]),
                  1e-12 * C.norm());
  for (const auto &x : {de, d, de + d, de - 3 * d})
    EXPECT_GT(x * (r.tangent * x), 0.);
  // Below the noise (|C : deps| < 1e-3 |sigma_n|) the committed tangent
  // stays; the commit makes the trial's secant the committed tangent.
  point->commit();
  const auto r1 = point->evaluate(g + axial(1e-12), 1.0);
  EXPECT_EQ(r1.tangent, r.tangent);
  // A softening or noisy increment is clamped to Secant minimum: a >= 0.05.
  const auto                  r2 = point->evaluate(g + axial(2e-3, 5e-4), 1.0);
  const SymmetricTensor<2, 3> d2 = symmetrize(axial(2e-3, 5e-4));
  const double                w2 = d2 * (C * d2);
  const double                t2 = d2 * (r2.tangent * d2);
  EXPECT_GE(t2, 0.05 * w2 * (1 - 1e-12));
  EXPECT_LE(t2, w2 * (1 + 1e-12));
}

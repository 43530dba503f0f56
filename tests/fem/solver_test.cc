// The quasi-static solver: patch test, manufactured-solution convergence
// rates (Q1, Q2), analytical uniaxial and confined compression, quadratic
// Newton convergence with the von Mises consistent tangent, step cutting on
// a refused material evaluation. Runs on 1 and on 2 MPI ranks (ctest).
#include "fem_test_tools.h"

#include <deal.II/base/function.h>

#include <gtest/gtest.h>

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

using namespace femxdem::fem;
using namespace femxdem::fem::testing;

namespace
{
  const double E = 1e8, nu = 0.25;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)),
               mu     = E / (2 * (1 + nu));

  const std::string elastic_material = "subsection Material 0\n"
                                       " set Model = linear elastic\n"
                                       " subsection linear elastic\n"
                                       "  set Young's modulus = 1e8\n"
                                       "  set Poisson's ratio = 0.25\n"
                                       " end\n"
                                       "end\n";

  // u = 1e-3 A x with a full (non-symmetric) A.
  const double A[3][3] = {{1.0, 0.5, 0.2}, {0.3, -1.0, 0.1}, {0.2, 0.4, 2.0}};

  std::string
  patch_prm(const unsigned int degree)
  {
    return elastic_material +
           "subsection Mesh\n set Subdivisions = 3, 3, 3\n set Distortion = 0.25\n end\n"
           "subsection Discretisation\n set Polynomial degree = " +
           std::to_string(degree) +
           "\n set Quadrature order = " + std::to_string(degree + 1) +
           "\nend\n"
           "subsection Time stepping\n set Initial step = 1\nend\n"
           "subsection Linear solver\n set Tolerance = 1e-13\nend\n"
           "subsection Boundary conditions\n set Dirichlet boundaries = "
           "0: xyz: U; 1: xyz: U; 2: xyz: U; 3: xyz: U; 4: xyz: U; 5: xyz: U\nend\n";
  }

  std::string
  affine_expressions()
  {
    std::string s;
    for (unsigned int i = 0; i < 3; ++i)
      {
        s += (i ? ", " : "") + std::string("1e-3*t*(") +
             std::to_string(A[i][0]) + "*x + " + std::to_string(A[i][1]) +
             "*y + " + std::to_string(A[i][2]) + "*z)";
      }
    return s;
  }

  class AffineField : public Function<3>
  {
  public:
    AffineField()
      : Function<3>(3)
    {}
    double
    value(const Point<3> &p, const unsigned int c) const override
    {
      return 1e-3 * (A[c][0] * p[0] + A[c][1] * p[1] + A[c][2] * p[2]);
    }
  };
} // namespace

class PatchTest : public ::testing::TestWithParam<unsigned int>
{};

// Affine boundary displacement on a randomly distorted mesh: the FE solution
// is the affine field and every Gauss point has the exact stress, to round-off.
TEST_P(PatchTest, AffineFieldExactOnDistortedMesh)
{
  std::string prm = patch_prm(GetParam());
  prm.replace(prm.find("U; 1"), 1, affine_expressions());
  for (std::size_t pos; (pos = prm.find(": U")) != std::string::npos;)
    prm.replace(pos + 2, 1, affine_expressions());
  auto problem = make_problem(prm);
  auto solver  = solve(problem);
  EXPECT_LT(solver->error_norm(AffineField(), VectorTools::L2_norm), 1e-13);
  Tensor<2, 3> grad;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      grad[i][j] = 1e-3 * A[i][j];
  const SymmetricTensor<2, 3> eps = symmetrize(grad);
  const SymmetricTensor<2, 3> exact =
    lambda * trace(eps) * unit_symmetric_tensor<3>() + 2 * mu * eps;
  double worst = 0;
  solver->for_each_point([&](const QuadraturePointData &p) {
    worst = std::max(worst, (p.response.stress - exact).norm() / exact.norm());
  });
  EXPECT_LT(worst, 1e-10);
}
INSTANTIATE_TEST_SUITE_P(Degrees, PatchTest, ::testing::Values(1u, 2u));

namespace
{
  // u_i = sin(pi x) sin(pi y) sin(pi z) * 1e-3 for every i, zero on the unit
  // cube's boundary; b = -div sigma = -(lambda + mu) grad div u - mu lap u.
  class Manufactured : public Function<3>
  {
  public:
    Manufactured()
      : Function<3>(3)
    {}
    double
    value(const Point<3> &p, const unsigned int) const override
    {
      return 1e-3 * std::sin(pi * p[0]) * std::sin(pi * p[1]) *
             std::sin(pi * p[2]);
    }
    Tensor<1, 3>
    gradient(const Point<3> &p, const unsigned int) const override
    {
      Tensor<1, 3> g;
      for (unsigned int d = 0; d < 3; ++d)
        {
          double v = 1e-3 * pi;
          for (unsigned int k = 0; k < 3; ++k)
            v *= (k == d) ? std::cos(pi * p[k]) : std::sin(pi * p[k]);
          g[d] = v;
        }
      return g;
    }
    static constexpr double pi = numbers::PI;
  };

  class ManufacturedForce : public Function<3>
  {
  public:
    ManufacturedForce()
      : Function<3>(3)
    {}
    double
    value(const Point<3> &p, const unsigned int j) const override
    {
      const double pi          = numbers::PI;
      const double s[3]        = {std::sin(pi * p[0]),
                                  std::sin(pi * p[1]),
                                  std::sin(pi * p[2])};
      const double c[3]        = {std::cos(pi * p[0]),
                                  std::cos(pi * p[1]),
                                  std::cos(pi * p[2])};
      const double phi         = s[0] * s[1] * s[2];
      double       sum_hessian = 0; // sum_k d_j d_k phi
      for (unsigned int k = 0; k < 3; ++k)
        if (k == j)
          sum_hessian += -pi * pi * phi;
        else
          sum_hessian += pi * pi * c[j] * c[k] * s[3 - j - k];
      return 1e-3 * (-(lambda + mu) * sum_hessian + 3 * mu * pi * pi * phi);
    }
  };

  std::pair<double, double>
  manufactured_errors(const unsigned int degree, const unsigned int cells)
  {
    const std::string n       = std::to_string(cells);
    auto              problem = make_problem(
      elastic_material + "subsection Mesh\n set Subdivisions = " + n + ", " +
      n + ", " + n +
      "\nend\nsubsection Discretisation\n set Polynomial degree = " +
      std::to_string(degree) +
      "\n set Quadrature order = " + std::to_string(degree + 1) +
      "\nend\nsubsection Time stepping\n set Initial step = 1\nend\n"
                   "subsection Linear solver\n set Tolerance = 1e-12\nend\n"
                   "subsection Boundary conditions\n set Dirichlet boundaries = 0: xyz; 1: xyz; "
                   "2: xyz; 3: xyz; 4: xyz; 5: xyz\nend\n");
    problem.parameters.boundary.body_force =
      std::make_shared<ManufacturedForce>();
    auto solver = solve(problem);
    return {solver->error_norm(Manufactured(), VectorTools::L2_norm),
            solver->error_norm(Manufactured(), VectorTools::H1_seminorm)};
  }
} // namespace

// L2 and H1 rates: p+1 and p for Q_p.
TEST(ManufacturedSolution, ConvergenceRatesQ1Q2)
{
  for (const unsigned int degree : {1u, 2u})
    {
      const unsigned int coarse  = degree == 1 ? 6 : 3;
      const auto         e1      = manufactured_errors(degree, coarse);
      const auto         e2      = manufactured_errors(degree, 2 * coarse);
      const double       rate_l2 = std::log2(e1.first / e2.first);
      const double       rate_h1 = std::log2(e1.second / e2.second);
      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "Q" << degree << ": L2 " << e1.first << " -> " << e2.first
                  << " rate " << rate_l2 << "; H1 " << e1.second << " -> "
                  << e2.second << " rate " << rate_h1 << std::endl;
      EXPECT_NEAR(rate_l2, degree + 1.0, 0.2);
      EXPECT_NEAR(rate_h1, degree, 0.2);
    }
}

// Unit cube on rollers, top face displaced by -1e-3: uniaxial stress
// sigma_zz = E eps, lateral strain -nu eps; confined: sigma_zz = (lambda + 2
// mu) eps, sigma_xx = lambda eps.
TEST(ElasticCompression, UniaxialAndConfinedMatchAnalyticalSolution)
{
  const std::string common =
    elastic_material +
    "subsection Mesh\n set Subdivisions = 2, 2, 3\n set Upper corner = 1, 2, 3\nend\n"
    "subsection Time stepping\n set Initial step = 0.5\nend\n";
  {
    auto problem = make_problem(
      common + "subsection Boundary conditions\n set Dirichlet "
               "boundaries = 0: x; 2: y; 4: z; 5: z: -3e-3*t\nend\n");
    auto         solver = solve(problem);
    const double eps    = -1e-3;
    const auto   top    = record_of(*solver, 5);
    EXPECT_NEAR(top.force[2], E * eps * 2.0, 1e-9 * E);
    EXPECT_NEAR(top.mean_displacement[2], -3e-3, 1e-15);
    EXPECT_NEAR(record_of(*solver, 0).force[2], 0, 1e-9 * E);
    // x+ face is free: its displacement is -nu eps * 1 (mean over the face).
    const auto bottom = record_of(*solver, 4);
    EXPECT_NEAR(bottom.force[2], -E * eps * 2.0, 1e-9 * E);
    double         lateral = 0;
    const Point<3> corner(1, 2, 3);
    (void)corner;
    solver->for_each_point([&](const QuadraturePointData &p) {
      lateral = std::max(lateral, std::abs(p.grad_u[0][0] + nu * eps));
      EXPECT_NEAR(p.response.stress[2][2], E * eps, 1e-9 * E);
      EXPECT_NEAR(p.response.stress[0][0], 0, 1e-9 * E);
    });
    EXPECT_LT(lateral, 1e-12);
  }
  {
    auto problem =
      make_problem(common + "subsection Boundary conditions\n set Dirichlet "
                            "boundaries = 0: x; 1: x; 2: y; 3: y; 4: z; 5: z: "
                            "-3e-3*t\nend\n");
    auto         solver = solve(problem);
    const double eps    = -1e-3;
    EXPECT_NEAR(record_of(*solver, 5).force[2],
                (lambda + 2 * mu) * eps * 2.0,
                1e-9 * E);
    EXPECT_NEAR(record_of(*solver, 1).force[0], lambda * eps * 6.0, 1e-9 * E);
    EXPECT_NEAR(record_of(*solver, 3).force[1], lambda * eps * 3.0, 1e-9 * E);
  }
}

namespace
{
  // Two materials (a weaker column of cells) so that the plastic state is not
  // uniform.
  const std::string plastic_problem =
    "subsection Material 0\n set Model = von Mises\n subsection von Mises\n"
    "  set Young's modulus = 1e8\n  set Poisson's ratio = 0.25\n  set Yield stress = 1e5\n"
    "  set Hardening modulus = 1e7\n end\nend\n"
    "subsection Material 1\n set Model = von Mises\n subsection von Mises\n"
    "  set Young's modulus = 1e8\n  set Poisson's ratio = 0.25\n  set Yield stress = 0.6e5\n"
    "  set Hardening modulus = 1e7\n end\nend\n"
    "subsection Mesh\n set Subdivisions = 3, 3, 3\n"
    " set Material regions = 1: 0, 0, 0, 0.4, 0.4, 1\nend\n"
    "subsection Linear solver\n set Type = direct\nend\n"
    "subsection Newton\n set Residual tolerance = 1e-12\n set Absolute tolerance = 1e-14\n end\n"
    "subsection Boundary conditions\n set Dirichlet boundaries = 0: x; 2: y; 4: z; 5: xyz: 0, 0, "
    "-5e-3*t\nend\n";
} // namespace

// With the consistent tangent the residual falls quadratically: once it is
// small, log(r_{k+1}) / log(r_k) (relative to the force scale) is about 2.
TEST(Newton, QuadraticConvergenceWithConsistentTangent)
{
  auto problem                        = make_problem(plastic_problem +
                              "subsection Time stepping\n set Initial step = "
                                                     "1\nend\n");
  problem.parameters.output.vtu       = false;
  problem.parameters.output.verbosity = 0;
  QuasiStaticSolver solver(MPI_COMM_WORLD, problem.parameters, problem.models);
  solver.setup();
  const auto stats = solver.advance(1.0);
  ASSERT_TRUE(stats.converged) << stats.failure;
  const auto &r = stats.residual_norms;
  ASSERT_GE(r.size(), 3u);
  std::vector<double> rel;
  for (const double v : r)
    rel.push_back(v / stats.force_scale);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::cout << "relative residuals:";
      for (const double v : rel)
        std::cout << ' ' << v;
      std::cout << std::endl;
    }
  unsigned int checked = 0;
  for (std::size_t k = 0; k + 1 < rel.size(); ++k)
    if (rel[k] < 1e-2 && rel[k + 1] > 1e-13)
      {
        EXPECT_GT(std::log(rel[k + 1]) / std::log(rel[k]), 1.8)
          << "iteration " << k;
        ++checked;
      }
  EXPECT_GE(checked, 1u);
  double max_alpha = 0;
  solver.for_each_point([&](const QuadraturePointData &p) {
    std::vector<double> s;
    p.material->get_state_variables(s);
    max_alpha = std::max(max_alpha, s[0]);
  });
  EXPECT_GT(Utilities::MPI::max(max_alpha, MPI_COMM_WORLD),
            1e-3); // really plastic
}

// A material point that refuses the trial (strain increment above its limit)
// makes the solver cut the step; the run still reaches the end time and the
// answer is the uncut one.
TEST(StepCutting, RefusedEvaluationCutsTheStepAndTheRunCompletes)
{
  const std::string prm =
    elastic_material +
    "subsection Material 0\n set Maximum strain increment = 6e-4\nend\n"
    "subsection Time stepping\n set Initial step = 1\n set Maximum step = 1\n"
    "end\n"
    "subsection Boundary conditions\n set Dirichlet boundaries = 0: x; 2: y; "
    "4: z; 5: z: -1e-3*t\nend\n";
  auto problem = make_problem(prm);
  auto solver  = solve(problem);
  EXPECT_GE(solver->totals().cuts, 1u);
  EXPECT_GE(solver->totals().steps, 2u);
  EXPECT_DOUBLE_EQ(solver->time(), 1.0);
  EXPECT_NEAR(record_of(*solver, 5).force[2], -E * 1e-3, 1e-9 * E);

  // Cutting below the minimum step is an error that says so.
  problem = make_problem(
    prm + "subsection Material 0\n set Maximum strain increment = 1e-12\n"
          "end\nsubsection Time stepping\n set Minimum step = 0.1\nend\n");
  try
    {
      solve(problem);
      FAIL() << "no error";
    }
  catch (const std::exception &e)
    {
      EXPECT_NE(std::string(e.what()).find("Minimum step"), std::string::npos)
        << e.what();
    }
}

// Modified Newton (tangent once per step) converges to the same state as
// full Newton, in more iterations (linear instead of quadratic rate).
TEST(Newton, ModifiedVariantReachesTheSameSolution)
{
  const std::string steps =
    "subsection Time stepping\n set Initial step = 0.25\n"
    " set Maximum step = 0.25\nend\n";
  auto full     = make_problem(plastic_problem + steps);
  auto modified = make_problem(plastic_problem + steps +
                               "subsection Newton\n set Variant = modified\n"
                               " set Maximum iterations = 200\nend\n");
  auto a        = solve(full);
  auto b        = solve(modified);
  EXPECT_GT(b->totals().newton_iterations, a->totals().newton_iterations);
  const double fa = record_of(*a, 5).force[2], fb = record_of(*b, 5).force[2];
  EXPECT_NEAR(fa, fb, 1e-8 * std::abs(fa));
  EXPECT_DOUBLE_EQ(a->time(), 1.0);
  EXPECT_DOUBLE_EQ(b->time(), 1.0);
}

// BFGS (tangent once per step, quasi-Newton updates of its inverse) reaches
// the same state as full Newton, in fewer iterations than modified Newton
// from the same matrix: the updates must do something (with the update
// switched off, BFGS is modified Newton and this test fails).
TEST(Newton, BfgsReachesTheSameSolutionFasterThanModified)
{
  const std::string steps =
    "subsection Time stepping\n set Initial step = 0.25\n"
    " set Maximum step = 0.25\nend\n";
  const std::string newton =
    "subsection Newton\n set Maximum iterations = 200\n"
    " set Line search = false\n";
  auto full     = make_problem(plastic_problem + steps);
  auto modified = make_problem(plastic_problem + steps + newton +
                               " set Variant = modified\nend\n");
  auto bfgs     = make_problem(plastic_problem + steps + newton +
                           " set Variant = BFGS\nend\n");
  auto a        = solve(full);
  auto b        = solve(modified);
  auto c        = solve(bfgs);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "Newton iterations: full " << a->totals().newton_iterations
              << ", modified " << b->totals().newton_iterations << ", BFGS "
              << c->totals().newton_iterations << std::endl;
  // Measured: full 17, modified 111, BFGS 58.
  EXPECT_LT(c->totals().newton_iterations,
            3 * b->totals().newton_iterations / 4);
  const double fa = record_of(*a, 5).force[2], fc = record_of(*c, 5).force[2];
  EXPECT_NEAR(fa, fc, 1e-7 * std::abs(fa));
  EXPECT_DOUBLE_EQ(c->time(), 1.0);
}

// Convergence criterion = displacement (YADE's): a step ends when the last
// correction is below the tolerance times the step's increment; a looser
// tolerance ends it in fewer iterations, and never on the predictor alone.
TEST(Newton, DisplacementCriterionStopsOnTheCorrection)
{
  const std::string steps =
    "subsection Time stepping\n set Initial step = 0.25\n"
    " set Maximum step = 0.25\nend\n";
  auto criterion = [&](const std::string &tol) {
    return make_problem(plastic_problem + steps +
                        "subsection Newton\n set Variant = modified\n"
                        " set Maximum iterations = 200\n"
                        " set Convergence criterion = displacement\n"
                        " set Displacement tolerance = " +
                        tol + "\nend\n");
  };
  auto loose = criterion("1e-1"), tight = criterion("1e-6");
  auto a = solve(loose), b = solve(tight);
  EXPECT_GE(a->totals().newton_iterations, 2u * a->totals().steps);
  EXPECT_LT(a->totals().newton_iterations, b->totals().newton_iterations);
  auto         reference = make_problem(plastic_problem + steps);
  auto         r         = solve(reference);
  const double fr = record_of(*r, 5).force[2], fb = record_of(*b, 5).force[2];
  EXPECT_NEAR(fb, fr, 1e-4 * std::abs(fr));
}

namespace
{
  /** A point that forwards to the point of another model; the test models
   *  below override what they change. */
  class ForwardingPoint : public MaterialPoint
  {
  public:
    explicit ForwardingPoint(std::unique_ptr<MaterialPoint> inner)
      : inner(std::move(inner))
    {}
    MaterialResponse
    evaluate(const Tensor<2, 3> &grad_u, const double dt) override
    {
      return inner->evaluate(grad_u, dt);
    }
    void
    commit() override
    {
      inner->commit();
    }
    void
    get_state_variables(std::vector<double> &values) const override
    {
      inner->get_state_variables(values);
    }

  protected:
    std::unique_ptr<MaterialPoint> inner;
  };

  /** A model around another (@p inner), with its state variables. */
  class WrappingModel : public ConstitutiveModel
  {
  public:
    explicit WrappingModel(std::shared_ptr<const ConstitutiveModel> inner)
      : inner(std::move(inner))
    {}
    std::vector<std::string>
    state_variable_names() const override
    {
      return inner->state_variable_names();
    }

  protected:
    std::shared_ptr<const ConstitutiveModel> inner;
  };

  /** The model @p inner, except that Gauss point 3 of the cells whose
   *  centre has x, y, z > 0.5 returns a NaN stress (or, with
   *  @p bad_tangent, a NaN tangent) once its strain exceeds 1e-4. */
  class PoisonedModel : public WrappingModel
  {
  public:
    PoisonedModel(std::shared_ptr<const ConstitutiveModel> inner,
                  const bool                               bad_tangent)
      : WrappingModel(std::move(inner))
      , bad_tangent(bad_tangent)
    {}

    class Point : public ForwardingPoint
    {
    public:
      Point(std::unique_ptr<MaterialPoint> inner,
            const bool                     poisoned,
            const bool                     bad_tangent)
        : ForwardingPoint(std::move(inner))
        , poisoned(poisoned)
        , bad_tangent(bad_tangent)
      {}
      MaterialResponse
      evaluate(const Tensor<2, 3> &grad_u, const double dt) override
      {
        MaterialResponse r = inner->evaluate(grad_u, dt);
        if (poisoned && symmetrize(grad_u).norm() > 1e-4)
          {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            if (bad_tangent)
              r.tangent[0][0][0][0] = nan;
            else
              r.stress[1][1] = nan;
          }
        return r;
      }

    private:
      bool poisoned, bad_tangent;
    };

    std::unique_ptr<MaterialPoint>
    create_material_point(const PointInfo &info) const override
    {
      const bool far = info.position[0] > 0.5 && info.position[1] > 0.5 &&
                       info.position[2] > 0.5;
      return std::make_unique<Point>(inner->create_material_point(info),
                                     far && info.q_point == 3,
                                     bad_tangent);
    }

  private:
    bool bad_tangent;
  };
} // namespace

// A NaN or inf anywhere stops the step at its origin, named (issue 14,
// section 3): a material response that is not finite names its cell (CellId)
// and Gauss point; a residual that is not finite while every response is
// counts the bad dofs, names a cell of the first and points to the loads. The
// run then stops at the Minimum step with that reason, never writing a NaN.
TEST(NonFinite, ResponsesAndResidualsNameWhereTheyCameFrom)
{
  const std::string mesh_and_steps =
    "subsection Mesh\n set Subdivisions = 2, 2, 2\nend\n"
    "subsection Time stepping\n set Initial step = 0.5\n set Maximum step = "
    "0.5\n set Minimum step = 0.1\nend\n";
  const std::string compressed =
    "subsection Boundary conditions\n set Dirichlet boundaries = 0: x; 2: y; "
    "4: z; 5: z: -1e-3*t\nend\n";
  for (const bool bad_tangent : {false, true})
    {
      auto problem =
        make_problem(elastic_material + mesh_and_steps + compressed);
      problem.models[0] =
        std::make_shared<PoisonedModel>(problem.models[0], bad_tangent);
      try
        {
          solve(problem);
          FAIL() << "no error";
        }
      catch (const std::exception &e)
        {
          const std::string what = e.what();
          for (const std::string &needle :
               {std::string("non-finite ") +
                  (bad_tangent ? "tangent" : "stress") +
                  " returned by the material",
                std::string("Gauss point 3 of 8"),
                std::string("[cell ")})
            EXPECT_NE(what.find(needle), std::string::npos)
              << "'" << needle << "' not in: " << what;
        }
    }
  // A traction that is NaN after t = 0.4 (all responses finite).
  auto problem = make_problem(
    elastic_material + mesh_and_steps +
    "subsection Boundary conditions\n set Dirichlet boundaries = 0: x; 2: y; "
    "4: z\n set Tractions = 5: 0, 0, -1e3*sqrt(0.4-t)\nend\n");
  try
    {
      solve(problem);
      FAIL() << "no error";
    }
  catch (const std::exception &e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("non-finite residual in"), std::string::npos) << what;
      EXPECT_NE(what.find("the first at dof"), std::string::npos) << what;
      EXPECT_NE(what.find("check the loads"), std::string::npos) << what;
    }
}

namespace
{
  /** The model @p inner with a deterministic "chaotic" part added to its
   *  stress, as a relaxed DEM RVE has: every component gets
   *  amplitude * |sigma| * h, h in [-1, 1) a hash of the trial grad_u (every
   *  new trial a new draw, the same trial the same answer). */
  class NoisyModel : public WrappingModel
  {
  public:
    NoisyModel(std::shared_ptr<const ConstitutiveModel> inner,
               const double                             amplitude)
      : WrappingModel(std::move(inner))
      , amplitude(amplitude)
    {}

    class Point : public ForwardingPoint
    {
    public:
      Point(std::unique_ptr<MaterialPoint> inner,
            const double                   amplitude,
            const std::uint64_t            salt)
        : ForwardingPoint(std::move(inner))
        , amplitude(amplitude)
        , salt(salt)
      {}
      MaterialResponse
      evaluate(const Tensor<2, 3> &grad_u, const double dt) override
      {
        MaterialResponse r     = inner->evaluate(grad_u, dt);
        std::uint64_t    h     = salt;
        const auto       mix64 = [](std::uint64_t z) { // splitmix64
          z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
          z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
          return z ^ (z >> 31);
        };
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            {
              std::uint64_t bits;
              std::memcpy(&bits, &grad_u[i][j], sizeof bits);
              h = mix64(h ^ bits);
            }
        const double size = r.stress.norm();
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = i; j < 3; ++j)
            {
              h = mix64(h + 0x9e3779b97f4a7c15ULL);
              r.stress[i][j] +=
                amplitude * size * (double(h >> 11) * 0x1.0p-52 - 1.0);
            }
        return r;
      }

    private:
      double        amplitude;
      std::uint64_t salt;
    };

    std::unique_ptr<MaterialPoint>
    create_material_point(const PointInfo &info) const override
    {
      std::uint64_t salt = info.q_point;
      for (unsigned int d = 0; d < 3; ++d)
        salt = salt * 1000003 + std::uint64_t(1e6 * info.position[d]);
      return std::make_unique<Point>(inner->create_material_point(info),
                                     amplitude,
                                     salt);
    }

  private:
    double amplitude;
  };
} // namespace

// Acceptance at the noise floor (Newton/Stagnation iterations,
// docs/newton.md): with a stress noise of 1e-3 of |sigma| the residual cannot
// fall below about 1e-3 |f|, so a tolerance of 1e-8 fails every step (the run
// stops at the Minimum step). With Stagnation iterations = 2 each step ends
// once the iterations stop reducing |R|, and the stresses are those of the
// noiseless run to within the noise; a Stagnation tolerance below the floor
// accepts nothing.
TEST(Stagnation, NoisyMaterialIsAcceptedAtItsFloorAndOnlyThere)
{
  const std::string prm =
    elastic_material +
    "subsection Mesh\n set Subdivisions = 2, 2, 2\nend\n"
    "subsection Time stepping\n set Initial step = 0.25\n set Maximum step = "
    "0.25\n set Minimum step = 0.125\nend\n"
    "subsection Boundary conditions\n set Dirichlet boundaries = 0: x; 2: y; "
    "4: z\n set Tractions = 5: 0, 0, -1e5*t\nend\n";
  const auto newton = [](const std::string &m, const std::string &tol) {
    return "subsection Newton\n set Residual tolerance = 1e-8\n set "
           "Absolute tolerance = 0\n set Stagnation iterations = " +
           m + "\n set Stagnation tolerance = " + tol + "\nend\n";
  };
  auto clean = make_problem(prm + newton("0", "0.1"));
  auto exact = solve(clean);
  EXPECT_EQ(exact->totals().stagnated_steps, 0u);
  std::vector<SymmetricTensor<2, 3>> reference;
  exact->for_each_point([&](const QuadraturePointData &p) {
    reference.push_back(p.response.stress);
  });

  const auto noisy = [&](const std::string &m, const std::string &tol) {
    auto p      = make_problem(prm + newton(m, tol));
    p.models[0] = std::make_shared<NoisyModel>(p.models[0], 1e-3);
    return p;
  };
  for (const auto &[m, tol] :
       {std::pair<std::string, std::string>{"0", "0.1"}, {"2", "1e-5"}})
    {
      auto p = noisy(m, tol);
      try
        {
          solve(p);
          ADD_FAILURE() << "no error with Stagnation iterations = " << m
                        << ", tolerance " << tol;
        }
      catch (const std::exception &e)
        {
          EXPECT_NE(std::string(e.what()).find("Minimum step"),
                    std::string::npos)
            << e.what();
        }
    }

  auto p      = noisy("2", "1e-2");
  auto solver = solve(p);
  EXPECT_EQ(solver->totals().steps, 4u);
  EXPECT_EQ(solver->totals().cuts, 0u);
  EXPECT_EQ(solver->totals().stagnated_steps, 4u);
  // 10 measured; 15 when the line-search tries do not count.
  EXPECT_LE(solver->totals().newton_iterations, 12u);
  std::size_t i     = 0;
  double      worst = 0;
  solver->for_each_point([&](const QuadraturePointData &q) {
    worst =
      std::max(worst,
               (q.response.stress - reference[i]).norm() / reference[i].norm());
    ++i;
  });
  EXPECT_EQ(i, reference.size());
  std::cout << "noise floor: " << solver->totals().newton_iterations
            << " Newton iterations in 4 steps, largest stress difference "
            << worst << " of |sigma|" << std::endl;
  EXPECT_LT(worst, 1e-2);
  EXPECT_GT(worst, 1e-5); // the noise is there

  // A smooth material (von Mises plasticity, BFGS with its line search) is
  // not taken for a stalled one: the same force as full Newton, no step
  // accepted by stagnation.
  auto plastic = make_problem(
    plastic_problem +
    "subsection Time stepping\n set Initial step = 0.25\n set Maximum step "
    "= 0.25\nend\nsubsection Newton\n set Maximum iterations = 200\n set "
    "Variant = BFGS\n set Stagnation iterations = 2\nend\n");
  auto full = make_problem(plastic_problem +
                           "subsection Time stepping\n set Initial step = "
                           "0.25\n set Maximum step = 0.25\nend\n");
  auto a = solve(full), b = solve(plastic);
  EXPECT_EQ(b->totals().stagnated_steps, 0u);
  const double fa = record_of(*a, 5).force[2], fb = record_of(*b, 5).force[2];
  EXPECT_NEAR(fa, fb, 1e-7 * std::abs(fa));
}

namespace
{
  /** The model @p inner with one more state variable, "marker": NaN (no
   *  defined value, as B_sigma at a point whose mean stress is not
   *  compressive) at the points with x > 0.5 and at those with x < 0.25 and
   *  z > 0.5, 1 + x + 2 y + 3 z elsewhere. On the 2 x 2 x 2 unit-cube mesh
   *  of the tests below: 4 cells where no point is defined, 2 where half
   *  the points are (those at x > 0.25), 2 where all are. */
  class MarkedModel : public WrappingModel
  {
  public:
    using WrappingModel::WrappingModel;

    class Point : public ForwardingPoint
    {
    public:
      Point(std::unique_ptr<MaterialPoint> inner, const double marker)
        : ForwardingPoint(std::move(inner))
        , marker(marker)
      {}
      void
      get_state_variables(std::vector<double> &values) const override
      {
        inner->get_state_variables(values);
        values.push_back(marker);
      }

    private:
      double marker;
    };

    static double
    marker_at(const dealii::Point<3> &x)
    {
      return x[0] > 0.5 || (x[0] < 0.25 && x[2] > 0.5) ?
               std::numeric_limits<double>::quiet_NaN() :
               1 + x[0] + 2 * x[1] + 3 * x[2];
    }
    std::unique_ptr<MaterialPoint>
    create_material_point(const PointInfo &info) const override
    {
      return std::make_unique<Point>(inner->create_material_point(info),
                                     marker_at(info.position));
    }
    std::vector<std::string>
    state_variable_names() const override
    {
      auto names = inner->state_variable_names();
      names.push_back("marker");
      return names;
    }
    /** A unit other than "-", so that summary.tsv's headings show it. */
    std::vector<std::string>
    state_variable_units() const override
    {
      auto units = inner->state_variable_units();
      units.push_back("Pa");
      return units;
    }
  };
} // namespace

// summary.tsv leaves the points where a variable is undefined (NaN) out of
// its RMS and largest value, on any number of ranks (docs/outputs.md): 40 of
// the 64 points carry NaN; the row must hold the RMS, the largest value and
// its position over the other 24. Seen failing with every point added (the
// NaN made the RMS NaN).
TEST(Summary, UndefinedValuesAreLeftOut)
{
  auto problem = make_problem(
    elastic_material +
    "subsection Mesh\n set Subdivisions = 2, 2, 2\nend\n"
    "subsection Time stepping\n set Initial step = 1\nend\n"
    "subsection Boundary conditions\n set Dirichlet boundaries = 0: x; 2: y; "
    "4: z; 5: z: -1e-3*t\nend\n"
    "subsection Output\n set Summary variables = marker\nend\n");
  problem.models[0]       = std::make_shared<MarkedModel>(problem.models[0]);
  auto             solver = solve(problem);
  double           sum = 0, largest = 0;
  unsigned int     n_defined = 0, n_all = 0;
  dealii::Point<3> where;
  solver->for_each_point([&](const QuadraturePointData &p) {
    ++n_all;
    const double v = MarkedModel::marker_at(p.info.position);
    if (std::isnan(v))
      return;
    ++n_defined;
    sum += v * v;
    if (v > largest)
      {
        largest = v;
        where   = p.info.position;
      }
  });
  n_all            = Utilities::MPI::sum(n_all, MPI_COMM_WORLD);
  n_defined        = Utilities::MPI::sum(n_defined, MPI_COMM_WORLD);
  sum              = Utilities::MPI::sum(sum, MPI_COMM_WORLD);
  const double top = Utilities::MPI::max(largest, MPI_COMM_WORLD);
  // The position of the largest value, from the rank that has it (one point
  // has it: 1 + x + 2 y + 3 z differs between the points).
  dealii::Point<3> top_at;
  for (unsigned int d = 0; d < 3; ++d)
    top_at[d] =
      Utilities::MPI::max(largest == top ? where[d] : -1e300, MPI_COMM_WORLD);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return;
  EXPECT_EQ(n_all, 64u);
  EXPECT_EQ(n_defined, 24u);
  std::ifstream file("fem_test_output/summary.tsv");
  std::string   header, line, last;
  ASSERT_TRUE(std::getline(file, header));
  // The header row of docs/outputs.md: "name (unit)", the variable's own
  // unit for its RMS and largest value, metres for where that is.
  EXPECT_EQ(header,
            "step (-)\ttime (s)\tmarker_rms (Pa)\tmarker_max_abs (Pa)\t"
            "marker_max_x (m)\tmarker_max_y (m)\tmarker_max_z (m)");
  while (std::getline(file, line))
    last = line;
  std::istringstream  row(last);
  std::vector<double> v;
  for (std::string cell; std::getline(row, cell, '\t');)
    v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 7u) << last;
  EXPECT_EQ(v[0], 1);
  EXPECT_NEAR(v[2], std::sqrt(sum / n_defined), 1e-9);
  EXPECT_NEAR(v[3], top, 1e-9);
  for (unsigned int d = 0; d < 3; ++d)
    EXPECT_NEAR(v[4 + d], top_at[d], 1e-9);
  EXPECT_LT(v[4], 0.5);
}

namespace
{
  /** The bytes of one binary DataArray of a deal.II VTU file: a base64
   *  UInt32 header (number of blocks, block size, last block size, the
   *  compressed sizes), then the base64 zlib blocks, encoded separately. */
  std::vector<unsigned char>
  decode_vtu_array(std::string text)
  {
    text.erase(std::remove_if(text.begin(),
                              text.end(),
                              [](const char c) { return std::isspace(c); }),
               text.end());
    const auto base64 = [](const std::string &s) {
      static const std::string alphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
      std::vector<unsigned char> out;
      unsigned int               buffer = 0, bits = 0;
      for (const char c : s)
        {
          if (c == '=')
            break;
          const auto k = alphabet.find(c);
          if (k == std::string::npos)
            throw std::runtime_error("not base64: " + s);
          buffer = (buffer << 6) | unsigned(k);
          bits += 6;
          if (bits >= 8)
            {
              bits -= 8;
              out.push_back((buffer >> bits) & 0xFF);
            }
        }
      return out;
    };
    const auto    first    = base64(text.substr(0, 8));
    std::uint32_t n_blocks = 0;
    std::memcpy(&n_blocks, first.data(), 4);
    const std::size_t header_chars = 4 * (((3 + n_blocks) * 4 + 2) / 3);
    const auto        header       = base64(text.substr(0, header_chars));
    const auto        body         = base64(text.substr(header_chars));
    std::vector<std::uint32_t> h(3 + n_blocks);
    std::memcpy(h.data(), header.data(), h.size() * 4);
    std::vector<unsigned char> out;
    std::size_t                at = 0;
    for (std::uint32_t b = 0; b < n_blocks; ++b)
      {
        uLongf size = (b + 1 == n_blocks && h[2]) ? h[2] : h[1];
        std::vector<unsigned char> block(size);
        if (at + h[3 + b] > body.size() ||
            uncompress(block.data(), &size, body.data() + at, h[3 + b]) != Z_OK)
          throw std::runtime_error("a zlib block that does not decode");
        out.insert(out.end(), block.begin(), block.begin() + size);
        at += h[3 + b];
      }
    if (at != body.size())
      throw std::runtime_error("VTU array longer than its header says");
    return out;
  }

  /** The DataArray of type @p type (Float32, Int32) named @p name in the VTU
   *  text @p xml; the Points array if @p name is empty. */
  template <typename T>
  std::vector<T>
  vtu_array(const std::string &xml,
            const std::string &name,
            const std::string &type)
  {
    const std::size_t key =
      xml.find(name.empty() ? "<Points>" : "Name=\"" + name + "\"");
    if (key == std::string::npos)
      throw std::runtime_error("no VTU array '" + name + "'");
    const std::size_t start =
      name.empty() ? xml.find("<DataArray", key) : xml.rfind("<DataArray", key);
    const std::size_t open = xml.find('>', start);
    const std::string tag  = xml.substr(start, open - start);
    if (tag.find("type=\"" + type + "\"") == std::string::npos)
      throw std::runtime_error("VTU array '" + name + "' is not " + type);
    const auto bytes = decode_vtu_array(
      xml.substr(open + 1, xml.find("</DataArray>", open) - open - 1));
    std::vector<T> v(bytes.size() / sizeof(T));
    std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
    return v;
  }
} // namespace

// The VTU cell averages leave the points where a variable is undefined (NaN)
// out, and a cell with no defined point is NaN (apps/bvp/README.md), on any
// number of ranks: on the 2 x 2 x 2 mesh of
// MarkedModel, each cell's "marker" in the written VTU (deal.II writes a cell
// value at each of the cell's vertices) is the mean over its defined Gauss
// points; in the 4 cells where no point is defined it is NaN (what
// DefinedStatistics::mean() gives, written as a Float32 NaN). The values are
// read back from the VTU pieces of the last step (base64 + zlib).
TEST(CellAverages, UndefinedValuesAreLeftOut)
{
  namespace fs = std::filesystem;
  auto problem = make_problem(
    elastic_material +
    "subsection Mesh\n set Subdivisions = 2, 2, 2\nend\n"
    "subsection Time stepping\n set Initial step = 1\nend\n"
    "subsection Boundary conditions\n set Dirichlet boundaries = 0: x; 2: y; "
    "4: z; 5: z: -1e-3*t\nend\n");
  problem.models[0] = std::make_shared<MarkedModel>(problem.models[0]);
  const bool  root  = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const char *dir   = "fem_test_cell_averages";
  if (root)
    fs::remove_all(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  auto &out     = problem.parameters.output;
  out.vtu       = true;
  out.hdf5      = false;
  out.verbosity = 0;
  out.directory = dir;
  QuasiStaticSolver solver(MPI_COMM_WORLD, problem.parameters, problem.models);
  solver.setup();
  solver.run();
  // Every Gauss point's position, from all ranks.
  std::vector<double> mine;
  solver.for_each_point([&](const QuadraturePointData &p) {
    for (unsigned int d = 0; d < 3; ++d)
      mine.push_back(p.info.position[d]);
  });
  std::vector<dealii::Point<3>> gauss;
  for (const auto &r : Utilities::MPI::all_gather(MPI_COMM_WORLD, mine))
    for (std::size_t i = 0; i + 2 < r.size(); i += 3)
      gauss.emplace_back(r[i], r[i + 1], r[i + 2]);
  if (!root)
    return;
  ASSERT_EQ(gauss.size(), 64u);
  // The pieces of the last step's PVTU.
  std::string pvtu;
  for (const auto &f : fs::directory_iterator(dir))
    if (f.path().extension() == ".pvtu" && f.path().string() > pvtu)
      pvtu = f.path().string();
  ASSERT_FALSE(pvtu.empty()) << "no PVTU in " << dir;
  const auto read = [](const std::string &path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string record  = read(pvtu);
  unsigned int      n_cells = 0, n_undefined = 0, n_partial = 0, n_full = 0;
  for (std::size_t at = 0;
       (at = record.find("Source=\"", at)) != std::string::npos;)
    {
      at += 8;
      const std::string xml = read(
        std::string(dir) + "/" + record.substr(at, record.find('"', at) - at));
      const auto points = vtu_array<float>(xml, "", "Float32");
      const auto marker = vtu_array<float>(xml, "marker", "Float32");
      const auto nodes  = vtu_array<std::int32_t>(xml, "connectivity", "Int32");
      const auto offsets = vtu_array<std::int32_t>(xml, "offsets", "Int32");
      ASSERT_EQ(marker.size() * 3, points.size()) << "one marker per point";
      for (std::size_t c = 0; c < offsets.size(); ++c, ++n_cells)
        {
          const int begin = c ? offsets[c - 1] : 0, end = offsets[c];
          ASSERT_EQ(end - begin, 8) << "a hexahedron per cell";
          dealii::Point<3> lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
          for (int v = begin; v < end; ++v)
            for (unsigned int d = 0; d < 3; ++d)
              {
                lo[d] = std::min<double>(lo[d], points[3 * nodes[v] + d]);
                hi[d] = std::max<double>(hi[d], points[3 * nodes[v] + d]);
              }
          // The cell's Gauss points, and the mean of their defined values.
          double       sum  = 0;
          unsigned int n_in = 0, n_defined = 0;
          for (const auto &x : gauss)
            if (x[0] > lo[0] && x[0] < hi[0] && x[1] > lo[1] && x[1] < hi[1] &&
                x[2] > lo[2] && x[2] < hi[2])
              {
                ++n_in;
                const double m = MarkedModel::marker_at(x);
                if (!std::isnan(m))
                  {
                    sum += m;
                    ++n_defined;
                  }
              }
          ASSERT_EQ(n_in, 8u) << "cell " << lo << " - " << hi;
          (n_defined == 0 ? n_undefined : n_defined < 8 ? n_partial : n_full)++;
          for (int v = begin; v < end; ++v)
            {
              const float value = marker[nodes[v]];
              if (n_defined == 0)
                EXPECT_TRUE(std::isnan(value))
                  << "cell " << lo << " - " << hi << ": " << value
                  << ", no point defined";
              else
                EXPECT_NEAR(value, sum / n_defined, 1e-6 * sum / n_defined)
                  << "cell " << lo << " - " << hi << ", " << n_defined
                  << " of 8 points defined";
            }
        }
    }
  EXPECT_EQ(n_cells, 8u);
  EXPECT_EQ(n_undefined, 4u);
  EXPECT_EQ(n_partial, 2u);
  EXPECT_EQ(n_full, 2u);
}

// BFGS minimum curvature: the pair rule drops a pair whose secant along s is
// below the floor times s.K_0 s (seen in FEM x DEM: a pair at 1.5e-4 made the
// next correction 1e7 times the modified-Newton one, a trial strain of 275),
// and every pair with y.s <= 0. In a run, a floor above every pair's
// curvature drops them all, which must give exactly the modified-Newton
// iterations; the default floor keeps the healthy pairs of a von Mises run
// (the same iterations as no floor).
TEST(Newton, BfgsCurvatureFloorDropsNoisyPairs)
{
  EXPECT_TRUE(keep_bfgs_pair(0.5, 1., 1., 1., 1e-2));
  EXPECT_TRUE(keep_bfgs_pair(1e-2, 1., 1., 1., 1e-2));
  EXPECT_FALSE(keep_bfgs_pair(1.5e-4, 1., 1., 1., 1e-2));
  EXPECT_TRUE(keep_bfgs_pair(1.5e-4, 1., 1., 1., 0.));
  EXPECT_FALSE(keep_bfgs_pair(-0.3, 1., 1., 1., 0.));
  EXPECT_FALSE(keep_bfgs_pair(0., 1., 1., 1., 0.));

  const auto run = [](const std::string &newton) {
    auto problem = make_problem(
      plastic_problem +
      "subsection Time stepping\n set Initial step = 0.25\n set Maximum step "
      "= 0.25\nend\nsubsection Newton\n set Maximum iterations = 200\n" +
      newton + "end\n");
    auto solver = solve(problem);
    return std::make_pair(solver->totals().newton_iterations,
                          record_of(*solver, 5).force[2]);
  };
  const auto modified = run(" set Variant = modified\n");
  const auto all_dropped =
    run(" set Variant = BFGS\n set BFGS minimum curvature = 1e10\n");
  const auto none_dropped =
    run(" set Variant = BFGS\n set BFGS minimum curvature = 0\n");
  const auto floored = run(" set Variant = BFGS\n");
  EXPECT_EQ(all_dropped, modified);
  EXPECT_EQ(floored, none_dropped);
  EXPECT_LT(floored.first, modified.first); // the pairs are used
}

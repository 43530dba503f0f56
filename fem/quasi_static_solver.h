/**
 * @file fem/quasi_static_solver.h
 * Distributed quasi-static small-strain solid mechanics on deal.II 9.4:
 * p4est mesh, FESystem of FE_Q (degree 1 or 2), Gauss quadrature of chosen
 * order, PETSc matrices/vectors, CG/GMRES + hypre BoomerAMG or MUMPS,
 * Newton-Raphson with the material points' tangents, backtracking line
 * search, adaptive load stepping with step cutting.
 *
 * Equilibrium (weak form, tension positive, SI units):
 *   R(u) = int_Omega B^T sigma(u) dV - int_Omega N^T b dV - int_Gamma_t N^T t
 * dA = 0 with t = traction, or t = -p n for a pressure p. Dirichlet values are
 * displacements [m] at pseudo-time t. Each step (t_n -> t_n + dt):
 *   predictor: K(u_n) du = -R(u_n) with du = g(t_n+dt) - u_n on Dirichlet dofs
 *   corrector: K(u_k) du = -R(u_k), du = 0 on Dirichlet dofs, line search on
 * |R| converged when |R_free| <= max(rtol * max(|f_int|, |f_ext|), atol). A
 * step fails (and is cut by Cut factor) when a material point reports failure,
 * Newton does not converge, or the linear solver fails.
 *
 * Material points live in CellDataStorage on locally owned cells; their
 * evaluations run on threads (deal.II's TBB pool). The solver knows only
 * the fem::MaterialPoint interface.
 */
#ifndef FEMXDEM_FEM_QUASI_STATIC_SOLVER_H
#define FEMXDEM_FEM_QUASI_STATIC_SOLVER_H

#include "fem/material_point.h"
#include "fem/parameters.h"

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/data_out_base.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/quadrature_point_data.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/numerics/vector_tools_common.h>

#include <tbb/partitioner.h>

#include <memory>

namespace femxdem::fem
{
  /** What the solver keeps at one quadrature point. */
  struct QuadraturePointData
  {
    std::unique_ptr<MaterialPoint> material;
    PointInfo                      info;
    /** deal.II CellId of its cell as text (messages that name the point). */
    std::string                    cell_id;
    Tensor<2, 3>                   grad_u;   ///< of the last evaluation
    MaterialResponse               response; ///< of the last evaluation
  };

  /**
   * The BFGS pair rule (docs/newton.md): a pair (s, y) of a corrector step
   * s and its change of residual y is kept only if its curvature is
   * positive, y.s > 1e-12 |y| |s| (else the update loses definiteness), and
   * at least @p minimum_curvature times s.K_0 s (= @p sks): a pair whose
   * secant along s is a tiny fraction of K_0's is mostly the material's
   * noise, and rho = 1 / y.s would blow the next correction up.
   */
  inline bool
  keep_bfgs_pair(const double ys,
                 const double sks,
                 const double y_norm,
                 const double s_norm,
                 const double minimum_curvature)
  {
    return ys > 1e-12 * y_norm * s_norm && ys >= minimum_curvature * sks;
  }

  /** Statistics of one attempted load step. */
  struct StepStatistics
  {
    bool                converged         = false;
    double              dt                = 0;
    unsigned int        newton_iterations = 0; ///< linear solves
    unsigned int        line_search_steps = 0; ///< extra residual evaluations
    unsigned int        linear_iterations = 0;
    std::vector<double> residual_norms;  ///< |R_free| after each update
    std::vector<double> increment_norms; ///< |du| of each solve
    double              force_scale = 0;
    /** Accepted at the noise floor (Stagnation iterations), not by the
     *  tolerance. */
    bool stagnated = false;
    /** Points whose accepted response was predicted, over all points. */
    double      predicted_fraction = 0;
    double      evaluate_seconds = 0, assemble_seconds = 0, solve_seconds = 0;
    std::string failure;
  };

  /** Mean displacement and total reaction (= internal force) on one boundary
   * id. */
  struct BoundaryRecord
  {
    types::boundary_id boundary_id;
    double             area;
    Tensor<1, 3>       mean_displacement; ///< [m]
    Tensor<1, 3>       force;             ///< [N], sum of nodal internal forces
  };

  class QuasiStaticSolver
  {
  public:
    /** @p models[id] is the model of material id id (null: id unused). */
    QuasiStaticSolver(
      const MPI_Comm                                        comm,
      const ProblemParameters                              &parameters,
      std::vector<std::shared_ptr<const ConstitutiveModel>> models,
      const std::string &input_directory = ".");
    ~QuasiStaticSolver();

    /** Mesh, partition (weights from cost_per_point), dofs, matrices, points.
     */
    void
    setup();

    /** The whole load history: steps, cuts, output, summary. Throws if the
     *  step had to be cut below Minimum step. */
    void
    run();

    /** One step attempt from the committed state to time() + dt; commits on
     *  success, leaves everything untouched on failure. */
    StepStatistics
    advance(const double dt);

    /** Field output of the committed state (VTU/PVTU + PVD, HDF5/XDMF) and
     *  the time series rows; called by run() after each step. */
    void
    write_output(const bool fields);

    /** Writes a checkpoint of the committed state into @p directory
     *  (collective): FE solution per cell, time, step, next step size, time
     *  series so far, and every point's response and save() record. Written
     *  into <directory>.tmp and renamed, so a crash leaves the previous
     *  checkpoint intact. */
    void
    write_checkpoint(const std::string &directory) const;

    /** Restores a checkpoint written by write_checkpoint (any number of
     *  ranks); call after setup(). Throws naming the file if it is missing,
     *  of another format, or does not match this problem. */
    void
    read_checkpoint(const std::string &directory);

    /** A fresh run's policy for the output directory @p directory (rank 0,
     *  after setup() accepted the input): the files an earlier run of this
     *  solver wrote there are removed (solution_NNNN[.r].vtu/pvtu/h5,
     *  gauss_points_NNNN.h5, solution.pvd/xdmf, its .tsv series), so that a
     *  shorter run leaves none beside its own, and its checkpoint is moved
     *  to checkpoint.previous (not deleted); other files are left alone.
     *  Returns the number of outputs removed or moved. A resumed run keeps
     *  them (it continues them). */
    static unsigned int
    remove_earlier_outputs(const std::string &directory);

    /** The input that defines the problem (the app's ShortPRM listing of
     *  every entry), stored in checkpoints: read_checkpoint() refuses one
     *  whose entries differ, except those a resume may change (Time
     *  stepping/End time, the Output subsection), naming them. */
    void
    set_problem_definition(const std::string &short_prm)
    {
      problem_definition = short_prm;
    }

    /** run() stops after this step number (job limits, tests); 0 = never. */
    void
    set_stop_after_step(const unsigned int step)
    {
      stop_after_step = step;
    }

    double
    time() const
    {
      return current_time;
    }
    unsigned int
    step() const
    {
      return step_number;
    }
    unsigned int
    n_dofs() const
    {
      return dof_handler.n_dofs();
    }

    const DoFHandler<3> &
    get_dof_handler() const
    {
      return dof_handler;
    }
    const parallel::distributed::Triangulation<3> &
    get_triangulation() const
    {
      return triangulation;
    }
    /** Committed displacement, with ghost entries. */
    const PETScWrappers::MPI::Vector &
    get_solution() const
    {
      return ghosted_solution;
    }

    /** Records of all loaded boundaries at the committed state (collective). */
    std::vector<BoundaryRecord>
    boundary_records() const;

    /** Global error of the committed solution against @p exact (collective). */
    double
    error_norm(const Function<3>          &exact,
               const VectorTools::NormType norm) const;

    /** Calls @p f for every locally owned quadrature point (committed state
     *  after a step). */
    void
    for_each_point(
      const std::function<void(const QuadraturePointData &)> &f) const;

    /** Number of quadrature points owned by this rank. */
    std::size_t
    n_local_points() const
    {
      return points.size();
    }

    /** Accumulated wall time of the material evaluations, assembly, linear
     *  solves [s] and the number of Newton iterations, over all steps. */
    struct Totals
    {
      double       evaluate = 0, assemble = 0, solve = 0;
      unsigned int newton_iterations = 0, steps = 0, cuts = 0, evaluations = 0;
      /** Line-search steps of the converged steps; Newton iterations spent
       *  in steps that failed (and were cut). */
      unsigned int line_search_steps = 0, failed_iterations = 0;
      /** Steps accepted at the noise floor (Stagnation iterations). */
      unsigned int stagnated_steps = 0;
    };
    const Totals &
    totals() const
    {
      return accumulated;
    }

  private:
    void
    evaluate_points(const PETScWrappers::MPI::Vector &u,
                    const double                      dt,
                    StepStatistics                   &stats);
    void
    assemble(const AffineConstraints<double> &constraints,
             const bool                       with_matrix,
             const double                     t,
             StepStatistics                  &stats);
    /** Solves system_matrix delta = @p rhs (system_rhs by default). */
    unsigned int
    solve_linear(PETScWrappers::MPI::Vector       &delta,
                 StepStatistics                   &stats,
                 const PETScWrappers::MPI::Vector *rhs = nullptr);
    void
    make_step_constraints(const double t);
    /** summary.tsv and gauss_points_NNNN.h5 (collective). */
    void
    write_point_data(const bool fields);
    bool
    any_point_failed(std::string &message) const;
    /** Why the residual is not finite: the first cell (of the dofs a rank
     *  owns) with a non-finite entry (collective). */
    std::string
    locate_non_finite_residual() const;

    MPI_Comm                                              mpi_communicator;
    std::string problem_definition; ///< set_problem_definition()
    ProblemParameters                                     parameters;
    std::vector<std::shared_ptr<const ConstitutiveModel>> models;
    std::string                                           input_directory;
    ConditionalOStream                                    pcout;

    parallel::distributed::Triangulation<3> triangulation;
    FESystem<3>                             fe;
    MappingQ<3>                             mapping;
    QGauss<3>                               quadrature;
    QGauss<2>                               face_quadrature;
    DoFHandler<3>                           dof_handler;
    IndexSet                                locally_owned, locally_relevant;
    AffineConstraints<double> hanging_constraints, homogeneous_constraints,
      step_constraints;

    PETScWrappers::MPI::SparseMatrix system_matrix;
    PETScWrappers::MPI::Vector       system_rhs, internal_force, solution,
      trial_solution, ghosted_solution, ghosted_trial;
    double external_force_norm = 0;

    CellDataStorage<typename Triangulation<3>::cell_iterator,
                    QuadraturePointData>
                                                      storage;
    std::vector<std::shared_ptr<QuadraturePointData>> points;
    /** Replays the point -> thread assignment between evaluations. */
    std::unique_ptr<tbb::affinity_partitioner> affinity =
      std::make_unique<tbb::affinity_partitioner>();
    std::vector<std::string> state_names;
    /** Their units (ConstitutiveModel::state_variable_units()). */
    std::vector<std::string> state_units;

    double       current_time    = 0;
    unsigned int step_number     = 0;
    double       next_dt         = 0;
    unsigned int stop_after_step = 0;
    Totals       accumulated;

    std::vector<std::pair<double, std::string>> pvd_records;
    std::vector<XDMFEntry>                      xdmf_entries;
    std::vector<std::string>                    series_rows;
    std::vector<std::string>                    step_rows;
    std::vector<std::string>                    summary_rows;
    StepStatistics                              last_step;
    std::vector<types::boundary_id>             loaded_boundaries;
  };

  /** Soil-mechanics invariants of a tension-positive stress [Pa]:
   *  p = -tr(sigma)/3 (compression positive), q = sqrt(3/2) |dev sigma|. */
  std::pair<double, double>
  soil_invariants(const SymmetricTensor<2, 3> &stress);
} // namespace femxdem::fem

#endif

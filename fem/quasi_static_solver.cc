#include "fem/quasi_static_solver.h"

#include "fem/exception_text.h"
#include "fem/hdf5_io.h"
#include "fem/mesh.h"
#include "fem/output_files.h"
#include "fem/paths.h"
#include "fem/point_statistics.h"
#include "fem/tsv_series.h"
#include "fem/voigt.h"

#include <deal.II/base/parallel.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/petsc_precondition.h>
#include <deal.II/lac/petsc_solver.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <petscsys.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace femxdem::fem
{
  namespace
  {
    using Clock = std::chrono::steady_clock;

    /** The message of an exception without deal.II's stack trace. */
    std::string
    short_message(const std::exception &e)
    {
      std::string m     = exception_text(e);
      const auto  blank = m.find("\n\n");
      if (blank != std::string::npos)
        m = m.substr(0, blank);
      return m;
    }

    double
    seconds_since(const Clock::time_point start)
    {
      return std::chrono::duration<double>(Clock::now() - start).count();
    }

    /** One boundary's Dirichlet values at time t as a 3-component function;
     *  unused components are masked out. */
    ComponentMask
    mask_of(const DirichletCondition &c)
    {
      return ComponentMask(
        std::vector<bool>(c.components.begin(), c.components.end()));
    }
  } // namespace

  std::pair<double, double>
  soil_invariants(const SymmetricTensor<2, 3> &stress)
  {
    return {-trace(stress) / 3.0, std::sqrt(1.5) * deviator(stress).norm()};
  }

  QuasiStaticSolver::QuasiStaticSolver(
    const MPI_Comm                                        comm,
    const ProblemParameters                              &prm,
    std::vector<std::shared_ptr<const ConstitutiveModel>> m,
    const std::string                                    &input_directory)
    : mpi_communicator(comm)
    , parameters(prm)
    , models(std::move(m))
    , input_directory(input_directory)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    , triangulation(
        comm,
        Triangulation<3>::maximum_smoothing,
        parallel::distributed::Triangulation<3>::no_automatic_repartitioning)
    , fe(FE_Q<3>(prm.discretisation.degree), 3)
    , mapping(prm.discretisation.degree)
    , quadrature(prm.discretisation.quadrature_order)
    , face_quadrature(prm.discretisation.degree + 1)
    , dof_handler(triangulation)
  {}

  QuasiStaticSolver::~QuasiStaticSolver()
  {
    points.clear();
    storage.clear();
    dof_handler.clear();
  }

  void
  QuasiStaticSolver::setup()
  {
    create_mesh(parameters.mesh, input_directory, triangulation);
    {
      // Boundary conditions against the mesh's ids, before any step (the
      // coarse mesh is on every rank; the union covers any partition).
      std::vector<types::boundary_id> ids = triangulation.get_boundary_ids();
      ids = Utilities::MPI::compute_set_union(ids, mpi_communicator);
      parameters.boundary.check_against_mesh(ids);
    }
    // A pressure acts along the face normal: on a face whose displacement
    // along that normal is prescribed it does no work and would be lost
    // without a word (a box face of a box mesh; curved faces are kept).
    for (const auto &n : parameters.boundary.neumann)
      if (n.is_pressure)
        {
          std::array<bool, 3> fixed = {{false, false, false}};
          for (const auto &c : parameters.boundary.dirichlet)
            if (c.boundary_id == n.boundary_id)
              for (unsigned int d = 0; d < 3; ++d)
                fixed[d] = fixed[d] || c.components[d];
          if (!(fixed[0] || fixed[1] || fixed[2]))
            continue;
          int faces = 0, along_fixed = 0, component = -1;
          for (const auto &cell : triangulation.active_cell_iterators())
            if (cell->is_locally_owned())
              for (const unsigned int f : cell->face_indices())
                if (cell->face(f)->at_boundary() &&
                    cell->face(f)->boundary_id() == n.boundary_id)
                  {
                    const auto   face = cell->face(f);
                    Tensor<1, 3> normal =
                      cross_product_3d(face->vertex(1) - face->vertex(0),
                                       face->vertex(2) - face->vertex(0));
                    normal /= normal.norm();
                    ++faces;
                    for (unsigned int d = 0; d < 3; ++d)
                      if (fixed[d] && std::abs(normal[d]) > 0.999)
                        {
                          ++along_fixed;
                          component = int(d);
                          break;
                        }
                  }
          faces       = Utilities::MPI::sum(faces, mpi_communicator);
          along_fixed = Utilities::MPI::sum(along_fixed, mpi_communicator);
          component   = Utilities::MPI::max(component, mpi_communicator);
          AssertThrow(faces == 0 || along_fixed < faces,
                      ExcMessage(
                        "Boundary conditions/Pressures: '" + n.text +
                        "': boundary id " + std::to_string(n.boundary_id) +
                        " is normal to " +
                        std::string(1, char('x' + component)) +
                        ", and Dirichlet boundaries prescribe its displacement "
                        "along " +
                        std::string(1, char('x' + component)) +
                        ", so this pressure would do no work; remove one of "
                        "the two"));
        }

    // Every material id in the mesh needs a model.
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const unsigned int id = cell->material_id();
          AssertThrow(id < models.size() && models[id],
                      ExcMessage("the mesh has cells with material id " +
                                 std::to_string(id) + " but no 'Material " +
                                 std::to_string(id) + "' model is set"));
        }

    // Partition with weights proportional to the cost of the points of a cell.
    const unsigned int n_q        = quadrature.size();
    auto               connection = triangulation.signals.weight.connect(
      [&](const typename parallel::distributed::Triangulation<3>::cell_iterator
            &cell,
          const typename parallel::distributed::Triangulation<3>::CellStatus)
        -> unsigned int {
        const unsigned int id = cell->material_id();
        const double       c =
          (id < models.size() && models[id]) ? models[id]->cost_per_point() : 1;
        return static_cast<unsigned int>(
          std::min(1.0e6, std::max(1.0, 10.0 * c * n_q)));
      });
    triangulation.repartition();
    connection.disconnect();

    dof_handler.distribute_dofs(fe);
    locally_owned = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant);

    hanging_constraints.clear();
    hanging_constraints.reinit(locally_relevant);
    DoFTools::make_hanging_node_constraints(dof_handler, hanging_constraints);
    hanging_constraints.close();

    // Homogeneous Dirichlet constraints: the sparsity pattern and the
    // corrector.
    make_step_constraints(0.0);

    DynamicSparsityPattern dsp(locally_relevant);
    DoFTools::make_sparsity_pattern(dof_handler,
                                    dsp,
                                    homogeneous_constraints,
                                    false);
    SparsityTools::distribute_sparsity_pattern(dsp,
                                               locally_owned,
                                               mpi_communicator,
                                               locally_relevant);
    system_matrix.reinit(locally_owned, locally_owned, dsp, mpi_communicator);
    system_rhs.reinit(locally_owned, mpi_communicator);
    internal_force.reinit(locally_owned, mpi_communicator);
    solution.reinit(locally_owned, mpi_communicator);
    trial_solution.reinit(locally_owned, mpi_communicator);
    ghosted_solution.reinit(locally_owned, locally_relevant, mpi_communicator);
    ghosted_trial.reinit(locally_owned, locally_relevant, mpi_communicator);

    // Material points on locally owned cells.
    points.clear();
    storage.clear();
    FEValues<3> fe_values(mapping, fe, quadrature, update_quadrature_points);
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          storage.initialize(cell, n_q);
          fe_values.reinit(cell);
          const auto data = storage.get_data(cell);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              PointInfo info;
              info.cell_key    = stable_cell_key(cell->id());
              info.q_point     = q;
              info.n_q_points  = n_q;
              info.position    = fe_values.quadrature_point(q);
              info.material_id = cell->material_id();
              data[q]->info    = info;
              data[q]->cell_id = cell->id().to_string();
              data[q]->material =
                models[cell->material_id()]->create_material_point(info);
              points.push_back(data[q]);
            }
        }

    // State variable names: union in material id order (missing ones are 0).
    state_names.clear();
    state_units.clear();
    for (const auto &m : models)
      if (m)
        {
          const auto names = m->state_variable_names();
          const auto units = m->state_variable_units();
          AssertThrow(units.size() == names.size(),
                      ExcMessage("a model gives " +
                                 std::to_string(units.size()) + " units for " +
                                 std::to_string(names.size()) +
                                 " state variables"));
          for (std::size_t k = 0; k < names.size(); ++k)
            if (std::find(state_names.begin(), state_names.end(), names[k]) ==
                state_names.end())
              {
                state_names.push_back(names[k]);
                state_units.push_back(units[k]);
              }
        }

    loaded_boundaries = parameters.boundary.loaded_boundaries();
    current_time      = 0;
    step_number       = 0;

    // Initial evaluation at zero strain: responses for the first predictor.
    StepStatistics stats;
    ghosted_trial = solution;
    evaluate_points(ghosted_trial, 0.0, stats);
    std::string message;
    AssertThrow(!any_point_failed(message),
                ExcMessage("material point failed at zero strain: " + message));
    for (const auto &p : points)
      p->material->commit();
    // Internal forces of the initial state (reactions at step 0).
    assemble(homogeneous_constraints, false, 0.0, stats);

    pcout << "femxdem-bvp: " << triangulation.n_global_active_cells()
          << " cells, " << dof_handler.n_dofs() << " dofs, Q"
          << parameters.discretisation.degree << " with " << n_q
          << " Gauss points per cell, "
          << Utilities::MPI::sum(points.size(), mpi_communicator)
          << " material points on "
          << Utilities::MPI::n_mpi_processes(mpi_communicator) << " rank(s) x "
          << MultithreadInfo::n_threads() << " thread(s)" << std::endl;
    // The cost balance of the partition (cells weighted by cost_per_point):
    // the relative material-point cost each rank carries.
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(mpi_communicator);
    if (n_ranks > 1)
      {
        double local_cost = 0;
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned())
            local_cost += models[cell->material_id()]->cost_per_point() * n_q;
        const std::vector<double> cost =
          Utilities::MPI::all_gather(mpi_communicator, local_cost);
        double total = 0, largest = 0;
        for (const double x : cost)
          {
            total += x;
            largest = std::max(largest, x);
          }
        std::ostringstream line;
        line << "partition: material-point cost per rank";
        for (unsigned int r = 0; r < n_ranks; ++r)
          line << (r == 0 ? " " : ", ") << std::setprecision(4) << cost[r];
        line << " (largest / mean " << std::fixed << std::setprecision(2)
             << largest / (total / n_ranks) << ")";
        pcout << line.str() << std::endl;
      }
  }

  void
  QuasiStaticSolver::make_step_constraints(const double t)
  {
    homogeneous_constraints.clear();
    homogeneous_constraints.reinit(locally_relevant);
    homogeneous_constraints.merge(hanging_constraints);
    step_constraints.clear();
    step_constraints.reinit(locally_relevant);
    step_constraints.merge(hanging_constraints);

    for (const auto &c : parameters.boundary.dirichlet)
      {
        c.displacement->set_time(t);
        std::map<types::global_dof_index, double> values;
        VectorTools::interpolate_boundary_values(mapping,
                                                 dof_handler,
                                                 c.boundary_id,
                                                 *c.displacement,
                                                 values,
                                                 mask_of(c));
        for (const auto &[dof, value] : values)
          {
            if (!homogeneous_constraints.is_constrained(dof))
              {
                homogeneous_constraints.add_line(dof);
              }
            if (!step_constraints.is_constrained(dof))
              {
                step_constraints.add_line(dof);
                const double current =
                  (step_number == 0 && t == 0) ? 0.0 : ghosted_solution[dof];
                step_constraints.set_inhomogeneity(dof, value - current);
              }
          }
      }
    homogeneous_constraints.close();
    step_constraints.close();
  }

  void
  QuasiStaticSolver::evaluate_points(const PETScWrappers::MPI::Vector &u,
                                     const double                      dt,
                                     StepStatistics                   &stats)
  {
    const auto start = Clock::now();
    // Gradients serially (cheap), then the material points on threads.
    FEValues<3> fe_values(mapping, fe, quadrature, update_gradients);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<Tensor<2, 3>>        grads(quadrature.size());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[displacement].get_function_gradients(u, grads);
          const auto data = storage.get_data(cell);
          for (unsigned int q = 0; q < grads.size(); ++q)
            data[q]->grad_u = grads[q];
        }
    // TBB's affinity partitioner replays the point -> thread assignment of
    // the previous call, so an RVE's data stays in the cache of one core.
    const auto evaluate_range = [&](const std::size_t begin,
                                    const std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        {
          QuadraturePointData &p = *points[i];
          try
            {
              p.response = p.material->evaluate(p.grad_u, dt);
            }
          catch (const std::exception &e)
            {
              p.response           = MaterialResponse();
              p.response.converged = false;
              p.response.message   = e.what();
            }
          // Every response is checked: a NaN or inf must stop the step at
          // the point that made it, not surface later in the residual.
          if (p.response.converged)
            {
              const bool stress_ok  = std::isfinite(p.response.stress.norm());
              const bool tangent_ok = std::isfinite(p.response.tangent.norm());
              if (!stress_ok || !tangent_ok)
                {
                  p.response.converged = false;
                  p.response.message   = std::string("non-finite ") +
                                       (stress_ok ? "tangent" : "stress") +
                                       " returned by the material";
                }
            }
        }
    };
    if (MultithreadInfo::n_threads() > 1)
      tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, points.size(), 1),
        [&](const tbb::blocked_range<std::size_t> &r) {
          evaluate_range(r.begin(), r.end());
        },
        *affinity);
    else
      evaluate_range(0, points.size());
    ++accumulated.evaluations;
    const double s = seconds_since(start);
    stats.evaluate_seconds += s;
    accumulated.evaluate += s;
  }

  std::string
  QuasiStaticSolver::locate_non_finite_residual() const
  {
    // The responses are finite (evaluate_points checks them), so a NaN or
    // inf here comes from the loads or the assembly. Counted over the dofs
    // each rank owns; the first one is named by a cell that holds it.
    double n_bad = 0;
    for (const auto dof : locally_owned)
      n_bad += !std::isfinite(system_rhs[dof]);
    std::string                          first;
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() && first.empty() && n_bad > 0)
        {
          cell->get_dof_indices(dofs);
          for (const auto dof : dofs)
            if (locally_owned.is_element(dof) &&
                !std::isfinite(system_rhs[dof]))
              {
                std::ostringstream s;
                s << ", the first at dof " << dof << " of cell "
                  << cell->id().to_string() << " (centre " << cell->center()
                  << ", material id " << cell->material_id() << ")";
                first = s.str();
                break;
              }
        }
    const double       total = Utilities::MPI::sum(n_bad, mpi_communicator);
    std::ostringstream s;
    s << "non-finite residual in " << total << " dof(s)" << first
      << ": every material response was finite, so check the loads "
         "(tractions, pressures, body force) and their functions of t";
    return s.str();
  }

  bool
  QuasiStaticSolver::any_point_failed(std::string &message) const
  {
    message.clear();
    for (const auto &p : points)
      if (!p->response.converged)
        {
          std::ostringstream s;
          s << "material point at (" << p->info.position << ") [cell "
            << p->cell_id << ", Gauss point " << p->info.q_point << " of "
            << p->info.n_q_points << ", material id " << p->info.material_id
            << "]: " << p->response.message;
          message = s.str();
          break;
        }
    // Every rank reports the same point: the first failing one of the
    // lowest rank that has one (its message travels to the others).
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(mpi_communicator);
    const unsigned int first =
      Utilities::MPI::min(message.empty() ?
                            n_ranks :
                            Utilities::MPI::this_mpi_process(mpi_communicator),
                          mpi_communicator);
    if (first == n_ranks)
      return false;
    if (n_ranks > 1)
      message = Utilities::MPI::broadcast(mpi_communicator, message, first);
    return true;
  }

  void
  QuasiStaticSolver::assemble(const AffineConstraints<double> &constraints,
                              const bool                       with_matrix,
                              const double                     t,
                              StepStatistics                  &stats)
  {
    const auto start = Clock::now();
    if (with_matrix)
      system_matrix = 0;
    system_rhs     = 0;
    internal_force = 0;
    PETScWrappers::MPI::Vector external_force(locally_owned, mpi_communicator);

    FEValues<3>        fe_values(mapping,
                          fe,
                          quadrature,
                          update_gradients | update_values |
                            update_quadrature_points | update_JxW_values);
    FEFaceValues<3>    fe_face_values(mapping,
                                   fe,
                                   face_quadrature,
                                   update_values | update_quadrature_points |
                                     update_normal_vectors | update_JxW_values);
    const unsigned int dofs_per_cell = fe.n_dofs_per_cell();
    const unsigned int n_q           = quadrature.size();
    FullMatrix<double> cell_matrix(dofs_per_cell, dofs_per_cell);
    Vector<double>     cell_rhs(dofs_per_cell), cell_fint(dofs_per_cell),
      cell_fext(dofs_per_cell);
    std::vector<types::global_dof_index> dof_indices(dofs_per_cell);
    std::vector<SymmetricTensor<2, 3>>   sym_grad(dofs_per_cell);
    const FEValuesExtractors::Vector     displacement(0);
    Vector<double>                       value(3), pressure(1);

    auto &body = *parameters.boundary.body_force;
    body.set_time(t);
    for (const auto &n : parameters.boundary.neumann)
      n.value->set_time(t);

    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell_matrix     = 0;
          cell_fint       = 0;
          cell_fext       = 0;
          const auto data = storage.get_data(cell);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const MaterialResponse &r   = data[q]->response;
              const double            JxW = fe_values.JxW(q);
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                sym_grad[i] = fe_values[displacement].symmetric_gradient(i, q);
              body.vector_value(fe_values.quadrature_point(q), value);
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  const unsigned int comp =
                    fe.system_to_component_index(i).first;
                  cell_fint(i) += (sym_grad[i] * r.stress) * JxW;
                  cell_fext(i) +=
                    fe_values.shape_value(i, q) * value(comp) * JxW;
                  if (with_matrix)
                    {
                      const SymmetricTensor<2, 3> c_grad =
                        r.tangent * sym_grad[i];
                      for (unsigned int j = 0; j < dofs_per_cell; ++j)
                        cell_matrix(i, j) += (c_grad * sym_grad[j]) * JxW;
                    }
                }
            }
          for (const auto &n : parameters.boundary.neumann)
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == n.boundary_id)
                {
                  fe_face_values.reinit(cell, f);
                  for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                    {
                      Tensor<1, 3> traction;
                      if (n.is_pressure)
                        traction =
                          -n.value->value(fe_face_values.quadrature_point(q)) *
                          fe_face_values.normal_vector(q);
                      else
                        for (unsigned int d = 0; d < 3; ++d)
                          traction[d] =
                            n.value->value(fe_face_values.quadrature_point(q),
                                           d);
                      for (unsigned int i = 0; i < dofs_per_cell; ++i)
                        {
                          const unsigned int comp =
                            fe.system_to_component_index(i).first;
                          cell_fext(i) += fe_face_values.shape_value(i, q) *
                                          traction[comp] *
                                          fe_face_values.JxW(q);
                        }
                    }
                }
          cell->get_dof_indices(dof_indices);
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            cell_rhs(i) = cell_fext(i) - cell_fint(i);
          if (with_matrix)
            constraints.distribute_local_to_global(cell_matrix,
                                                   cell_rhs,
                                                   dof_indices,
                                                   system_matrix,
                                                   system_rhs,
                                                   true);
          else
            constraints.distribute_local_to_global(cell_rhs,
                                                   dof_indices,
                                                   system_rhs);
          internal_force.add(dof_indices, cell_fint);
          external_force.add(dof_indices, cell_fext);
        }
    if (with_matrix)
      system_matrix.compress(VectorOperation::add);
    system_rhs.compress(VectorOperation::add);
    internal_force.compress(VectorOperation::add);
    external_force.compress(VectorOperation::add);
    external_force_norm = external_force.l2_norm();
    const double s      = seconds_since(start);
    stats.assemble_seconds += s;
    accumulated.assemble += s;
  }

  unsigned int
  QuasiStaticSolver::solve_linear(PETScWrappers::MPI::Vector       &delta,
                                  StepStatistics                   &stats,
                                  const PETScWrappers::MPI::Vector *rhs)
  {
    const auto                        start  = Clock::now();
    const auto                       &ls     = parameters.linear_solver;
    const PETScWrappers::MPI::Vector &b      = rhs ? *rhs : system_rhs;
    const double                      b_norm = b.l2_norm();
    delta                   = 0;
    unsigned int iterations = 0;
    if (b_norm > 0)
      {
        SolverControl control(ls.max_iterations,
                              ls.tolerance * b_norm,
                              false,
                              false);
        if (ls.type == "direct")
          {
            PETScWrappers::SparseDirectMUMPS solver(control, mpi_communicator);
            solver.solve(system_matrix, delta, b);
          }
        else
          {
            // Converge on the true (unpreconditioned) residual, which is a
            // force; the AMG-preconditioned one has units of displacement.
            PetscOptionsSetValue(nullptr, "-ksp_norm_type", "unpreconditioned");
            PetscOptionsSetValue(nullptr,
                                 "-ksp_pc_side",
                                 ls.type == "CG" ? "left" : "right");
            PETScWrappers::PreconditionBoomerAMG::AdditionalData data;
            data.symmetric_operator = (ls.type == "CG");
            data.strong_threshold   = ls.amg_threshold;
            PETScWrappers::PreconditionBoomerAMG amg(system_matrix, data);
            if (ls.type == "CG")
              {
                PETScWrappers::SolverCG solver(control, mpi_communicator);
                solver.solve(system_matrix, delta, b, amg);
              }
            else
              {
                PETScWrappers::SolverGMRES solver(control, mpi_communicator);
                solver.solve(system_matrix, delta, b, amg);
              }
          }
        iterations = control.last_step();
      }
    stats.linear_iterations += iterations;
    const double s = seconds_since(start);
    stats.solve_seconds += s;
    accumulated.solve += s;
    return iterations;
  }

  /**
   * Acceptance at the noise floor (docs/newton.md): @p R, the residual
   * norms of this step's evaluations so far (after the predictor, after each
   * correction and after each line-search try, in order); with m =
   * Stagnation iterations, stagnated when there are more than m, the
   * smallest of the last m is above 0.9 times the smallest before them (the
   * last m evaluations took less than 10 % off the best residual) and the
   * last is at most Stagnation tolerance * |f| (@p force_scale). A material
   * whose response carries noise (a relaxed DEM RVE answers a strain with its
   * stress plus a chaotic part) has a floor below which no iteration reduces
   * |R|; this ends the step there instead of cutting it, and ends a line
   * search that backtracks on the noise.
   */
  namespace
  {
    bool
    stagnated(const std::vector<double> &R,
              const double               force_scale,
              const NewtonParameters    &np)
    {
      const std::size_t m = np.stagnation_iterations;
      if (m == 0 || R.size() <= m)
        return false;
      const double before = *std::min_element(R.begin(), R.end() - m);
      const double recent = *std::min_element(R.end() - m, R.end());
      return recent > 0.9 * before &&
             R.back() <= np.stagnation_tolerance * force_scale;
    }
  } // namespace

  StepStatistics
  QuasiStaticSolver::advance(const double dt)
  {
    StepStatistics stats;
    stats.dt           = dt;
    const double t_new = current_time + dt;
    const auto  &np    = parameters.newton;

    auto fail = [&](const std::string &why) {
      stats.converged = false;
      stats.failure   = why;
      accumulated.failed_iterations += stats.newton_iterations;
      // Responses of the committed state for the next attempt's predictor:
      // a point evaluated at its committed strain returns its committed stress.
      StepStatistics ignore;
      evaluate_points(ghosted_solution, 0.0, ignore);
      return stats;
    };

    make_step_constraints(t_new);
    PETScWrappers::MPI::Vector delta(locally_owned, mpi_communicator);

    // Predictor with the committed state's tangent and the new Dirichlet
    // values.
    assemble(step_constraints, true, t_new, stats);
    try
      {
        solve_linear(delta, stats);
      }
    catch (const std::exception &e)
      {
        return fail("linear solver: " + short_message(e));
      }
    step_constraints.distribute(delta);
    stats.increment_norms.push_back(delta.l2_norm());
    trial_solution = solution;
    trial_solution += delta;
    stats.newton_iterations = 1;

    // BFGS (Variant = BFGS, Matthies & Strang 1979; docs/newton.md): pairs
    // s_i = u_{i+1} - u_i, y_i = R_i - R_{i+1} of the corrector iterations
    // of this step, applied to K_0^{-1} (the predictor's matrix) by the
    // two-loop recursion. Vectors live on the free dofs (before distribute).
    const bool                              bfgs = (np.variant == "BFGS");
    std::vector<PETScWrappers::MPI::Vector> bfgs_s, bfgs_y;
    std::vector<double>                     bfgs_rho;
    PETScWrappers::MPI::Vector              bfgs_step, bfgs_residual;
    bool                                    have_bfgs_step = false;

    bool evaluated = false;
    // Every residual of the step, line-search tries included, for the
    // acceptance at the noise floor; a line search that ended there.
    std::vector<double> evaluation_residuals;
    bool                line_search_stagnated = false;
    for (;;)
      {
        if (!evaluated)
          {
            ghosted_trial = trial_solution;
            evaluate_points(ghosted_trial, dt, stats);
            std::string message;
            if (any_point_failed(message))
              return fail(message);
          }
        const bool tangent = (np.variant == "full");
        // (modified and BFGS keep the predictor's matrix K_0.)
        assemble(homogeneous_constraints, tangent, t_new, stats);
        const double r = system_rhs.l2_norm();
        stats.force_scale =
          std::max(internal_force.l2_norm(), external_force_norm);
        stats.residual_norms.push_back(r);
        if (!evaluated)
          evaluation_residuals.push_back(r); // (a line search pushed its own)
        if (parameters.output.verbosity >= 2)
          pcout << "    Newton " << std::setw(2) << stats.newton_iterations
                << "  |R| = " << std::scientific << std::setprecision(3) << r
                << "  |du| = " << stats.increment_norms.back()
                << "  |f_int| = " << stats.force_scale << std::defaultfloat
                << std::endl;
        if (!std::isfinite(r))
          return fail(locate_non_finite_residual());
        const bool by_displacement = (np.criterion == "displacement");
        double     u_norm          = 0;
        if (by_displacement)
          {
            // The step's increment u - u_n (YADE's FEMxDEM: L2(du)/L2(u) of
            // the step's incremental solution u).
            PETScWrappers::MPI::Vector increment = trial_solution;
            increment -= solution;
            u_norm = increment.l2_norm();
          }
        if (by_displacement ?
              (stats.increment_norms.back() <=
                 np.displacement_tolerance * u_norm &&
               stats.newton_iterations > 1) :
              (r <= std::max(np.residual_tolerance * stats.force_scale,
                             np.absolute_tolerance)))
          break;
        if (line_search_stagnated ||
            stagnated(evaluation_residuals, stats.force_scale, np))
          {
            stats.stagnated = true;
            break;
          }
        if (stats.newton_iterations >= np.max_iterations)
          {
            std::ostringstream s;
            s << "Newton did not converge in " << np.max_iterations
              << " iterations (";
            if (by_displacement)
              s << "|du| = " << stats.increment_norms.back() << ", tolerance "
                << np.displacement_tolerance * u_norm;
            else
              s << "|R| = " << r << ", tolerance "
                << np.residual_tolerance * stats.force_scale;
            s << ")";
            return fail(s.str());
          }
        if (bfgs && have_bfgs_step)
          {
            // New pair from the last corrector step, kept if its curvature
            // y.s is positive (else the update would lose definiteness) and
            // at least BFGS minimum curvature times s.K_0 s: a pair whose
            // secant along s is far below K_0's (1.5e-4 of it, seen with
            // relaxed DEM RVEs, where y is mostly noise) makes rho = 1 / y.s,
            // and the next correction, 1e7 times too large.
            PETScWrappers::MPI::Vector y = bfgs_residual;
            y -= system_rhs;
            const double               ys = y * bfgs_step;
            PETScWrappers::MPI::Vector k_s(bfgs_step);
            system_matrix.vmult(k_s, bfgs_step);
            const double sks = bfgs_step * k_s;
            if (keep_bfgs_pair(ys,
                               sks,
                               y.l2_norm(),
                               bfgs_step.l2_norm(),
                               np.bfgs_minimum_curvature))
              {
                bfgs_s.push_back(bfgs_step);
                bfgs_y.push_back(y);
                bfgs_rho.push_back(1.0 / ys);
              }
          }
        try
          {
            if (bfgs && !bfgs_s.empty())
              {
                // Two-loop recursion: delta = H_k R with H_0 = K_0^{-1}.
                PETScWrappers::MPI::Vector q = system_rhs;
                std::vector<double>        a(bfgs_s.size());
                for (std::size_t i = bfgs_s.size(); i-- > 0;)
                  {
                    a[i] = bfgs_rho[i] * (bfgs_s[i] * q);
                    q.add(-a[i], bfgs_y[i]);
                  }
                solve_linear(delta, stats, &q);
                for (std::size_t i = 0; i < bfgs_s.size(); ++i)
                  {
                    const double b = bfgs_rho[i] * (bfgs_y[i] * delta);
                    delta.add(a[i] - b, bfgs_s[i]);
                  }
              }
            else
              solve_linear(delta, stats);
          }
        catch (const std::exception &e)
          {
            return fail("linear solver: " + short_message(e));
          }
        if (bfgs)
          {
            bfgs_residual  = system_rhs;
            bfgs_step      = delta; // scaled by the line search below
            have_bfgs_step = true;
          }
        homogeneous_constraints.distribute(delta);
        stats.increment_norms.push_back(delta.l2_norm());
        ++stats.newton_iterations;

        evaluated = false;
        if (np.line_search)
          {
            // Backtracking: accept the first alpha that reduces |R|.
            const PETScWrappers::MPI::Vector base  = trial_solution;
            double                           alpha = 1.0;
            for (unsigned int ls = 0;; ++ls)
              {
                trial_solution = base;
                trial_solution.add(alpha, delta);
                ghosted_trial = trial_solution;
                evaluate_points(ghosted_trial, dt, stats);
                std::string message;
                const bool  failed = any_point_failed(message);
                if (!failed)
                  {
                    assemble(homogeneous_constraints, false, t_new, stats);
                    const double r_try = system_rhs.l2_norm();
                    if (std::isfinite(r_try))
                      evaluation_residuals.push_back(r_try);
                    if (std::isfinite(r_try) &&
                        (r_try < (1.0 - 1e-4 * alpha) * r ||
                         ls >= np.max_line_search))
                      break;
                    // Backtracking on a stalled residual: the last
                    // correction had already taken less than 10 % off |R|
                    // and the tries of this line search take nothing off:
                    // go back to the state it started from (no try is
                    // better) and accept that. Not on the first overshoot
                    // of a converging iteration (its last correction took
                    // more than 10 % off).
                    const std::vector<double> &R = stats.residual_norms;
                    const bool                 iterations_stalled =
                      R.size() >= 2 && R.back() > 0.9 * R[R.size() - 2];
                    if (std::isfinite(r_try) && iterations_stalled &&
                        stagnated(evaluation_residuals,
                                  std::max(internal_force.l2_norm(),
                                           external_force_norm),
                                  np))
                      {
                        trial_solution = base;
                        ghosted_trial  = trial_solution;
                        evaluate_points(ghosted_trial, dt, stats);
                        if (any_point_failed(message))
                          return fail(message);
                        line_search_stagnated = true;
                        break;
                      }
                  }
                else if (ls >= np.max_line_search)
                  return fail(message);
                alpha *= 0.5;
                ++stats.line_search_steps;
              }
            if (bfgs && alpha != 1.0)
              bfgs_step *= alpha;
            evaluated = true;
          }
        else
          trial_solution += delta;
      }

    // Converged: commit.
    double n_predicted = 0;
    for (const auto &p : points)
      {
        n_predicted += p->response.predicted;
        p->material->commit();
      }
    stats.predicted_fraction =
      Utilities::MPI::sum(n_predicted, mpi_communicator) /
      std::max(1.,
               Utilities::MPI::sum(double(points.size()), mpi_communicator));
    solution         = trial_solution;
    ghosted_solution = solution;
    current_time     = t_new;
    ++step_number;
    stats.converged = true;
    accumulated.newton_iterations += stats.newton_iterations;
    accumulated.line_search_steps += stats.line_search_steps;
    accumulated.stagnated_steps += stats.stagnated;
    ++accumulated.steps;
    last_step = stats;
    return stats;
  }

  std::vector<BoundaryRecord>
  QuasiStaticSolver::boundary_records() const
  {
    std::vector<BoundaryRecord>      records;
    FEFaceValues<3>                  fe_face_values(mapping,
                                   fe,
                                   face_quadrature,
                                   update_values | update_JxW_values);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<Tensor<1, 3>>        u(face_quadrature.size());
    for (const auto id : loaded_boundaries)
      {
        BoundaryRecord r;
        r.boundary_id = id;
        r.area        = 0;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == id)
                {
                  fe_face_values.reinit(cell, f);
                  fe_face_values[displacement]
                    .get_function_values(ghosted_solution, u);
                  for (unsigned int q = 0; q < u.size(); ++q)
                    {
                      r.area += fe_face_values.JxW(q);
                      r.mean_displacement += u[q] * fe_face_values.JxW(q);
                    }
                }
        for (unsigned int d = 0; d < 3; ++d)
          {
            std::vector<bool> mask(3, false);
            mask[d] = true;
            const IndexSet on_face =
              DoFTools::extract_boundary_dofs(dof_handler,
                                              ComponentMask(mask),
                                              {id});
            for (const auto dof : on_face)
              if (locally_owned.is_element(dof))
                r.force[d] += internal_force[dof];
          }
        r.area = Utilities::MPI::sum(r.area, mpi_communicator);
        r.mean_displacement =
          Utilities::MPI::sum(r.mean_displacement, mpi_communicator);
        r.force = Utilities::MPI::sum(r.force, mpi_communicator);
        if (r.area > 0)
          r.mean_displacement /= r.area;
        records.push_back(r);
      }
    return records;
  }

  double
  QuasiStaticSolver::error_norm(const Function<3>          &exact,
                                const VectorTools::NormType norm) const
  {
    Vector<float> cellwise(triangulation.n_active_cells());
    VectorTools::integrate_difference(mapping,
                                      dof_handler,
                                      ghosted_solution,
                                      exact,
                                      cellwise,
                                      QGauss<3>(fe.degree + 2),
                                      norm);
    return VectorTools::compute_global_error(triangulation, cellwise, norm);
  }

  void
  QuasiStaticSolver::for_each_point(
    const std::function<void(const QuadraturePointData &)> &f) const
  {
    for (const auto &p : points)
      f(*p);
  }

  void
  QuasiStaticSolver::write_output(const bool fields)
  {
    const std::string &dir = parameters.output.directory;
    const bool root = Utilities::MPI::this_mpi_process(mpi_communicator) == 0;
    if (root)
      make_output_directory(dir, "Output/Directory");
    MPI_Barrier(mpi_communicator);

    // Time series: load-displacement per loaded boundary, and step statistics.
    const auto records = boundary_records();
    if (root)
      {
        std::vector<SeriesColumn> columns = {{"step", "-"}, {"time", "s"}};
        for (const auto &r : records)
          for (const char *q : {"u", "F"})
            for (const char c : {'x', 'y', 'z'})
              columns.push_back({std::string(q) + '_' + c + '_' +
                                   std::to_string(int(r.boundary_id)),
                                 q[0] == 'u' ? "m" : "N"});
        const std::vector<SeriesColumn> step_columns = {
          {"step", "-"},
          {"time", "s"},
          {"dt", "s"},
          {"newton_iterations", "-"},
          {"line_search_steps", "-"},
          {"linear_iterations", "-"},
          {"residual", "N"},
          {"evaluate", "s"},
          {"assemble", "s"},
          {"solve", "s"}};
        if (series_rows.empty())
          {
            series_rows.push_back(series_header(columns));
            step_rows.push_back(series_header(step_columns));
          }
        SeriesRow s(columns, 12);
        s << step_number << current_time;
        for (const auto &r : records)
          {
            for (unsigned int d = 0; d < 3; ++d)
              s << r.mean_displacement[d];
            for (unsigned int d = 0; d < 3; ++d)
              s << r.force[d];
          }
        series_rows.push_back(s.str());
        std::string text;
        for (const auto &row : series_rows)
          text += row + "\n";
        write_atomically(dir + "/load_displacement.tsv", text);
        if (step_number > 0)
          {
            SeriesRow st(step_columns, 6);
            st << step_number << current_time << last_step.dt
               << last_step.newton_iterations << last_step.line_search_steps
               << last_step.linear_iterations
               << (last_step.residual_norms.empty() ?
                     0.0 :
                     last_step.residual_norms.back())
               << last_step.evaluate_seconds << last_step.assemble_seconds
               << last_step.solve_seconds;
            step_rows.push_back(st.str());
            text.clear();
            for (const auto &row : step_rows)
              text += row + "\n";
            write_atomically(dir + "/steps.tsv", text);
          }
      }
    write_point_data(fields);
    if (!fields || (!parameters.output.vtu && !parameters.output.hdf5))
      return;

    // Cell averages of stress, strain, p, q and the state variables.
    const unsigned int n_cells = triangulation.n_active_cells();
    const auto                &comp    = voigt_names;
    const auto                &ij      = voigt_pairs;
    std::vector<Vector<float>> stress(6, Vector<float>(n_cells)),
      strain(6, Vector<float>(n_cells));
    Vector<float> p_field(n_cells), q_field(n_cells), material(n_cells),
      subdomain(n_cells);
    std::vector<Vector<float>> state(state_names.size(),
                                     Vector<float>(n_cells));
    std::vector<double>        values;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const unsigned int    c    = cell->active_cell_index();
          const auto            data = storage.get_data(cell);
          SymmetricTensor<2, 3> s_avg, e_avg;
          // A material reports NaN for a value undefined at a point (e.g.
          // B_sigma where p <= 0): the cell averages the defined ones, NaN if
          // none is.
          std::vector<DefinedStatistics> sv(state_names.size());
          const auto                     names =
            models[cell->material_id()]->state_variable_names();
          for (const auto &d : data)
            {
              s_avg += d->response.stress / double(data.size());
              e_avg += symmetrize(d->grad_u) / double(data.size());
              d->material->get_state_variables(values);
              for (unsigned int k = 0; k < names.size() && k < values.size();
                   ++k)
                sv[std::find(state_names.begin(), state_names.end(), names[k]) -
                   state_names.begin()]
                  .add(values[k]);
            }
          for (unsigned int k = 0; k < 6; ++k)
            {
              stress[k](c) = s_avg[ij[k][0]][ij[k][1]];
              strain[k](c) = e_avg[ij[k][0]][ij[k][1]];
            }
          const auto [p, q] = soil_invariants(s_avg);
          p_field(c)        = p;
          q_field(c)        = q;
          material(c)       = cell->material_id();
          subdomain(c)      = triangulation.locally_owned_subdomain();
          for (unsigned int k = 0; k < sv.size(); ++k)
            state[k](c) = sv[k].mean();
        }

    DataOut<3> data_out;
    data_out.attach_dof_handler(dof_handler);
    std::vector<DataComponentInterpretation::DataComponentInterpretation>
      interpretation(3,
                     DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(ghosted_solution,
                             std::vector<std::string>(3, "displacement"),
                             DataOut<3>::type_dof_data,
                             interpretation);
    for (unsigned int k = 0; k < 6; ++k)
      {
        data_out.add_data_vector(stress[k], std::string("stress_") + comp[k]);
        data_out.add_data_vector(strain[k], std::string("strain_") + comp[k]);
      }
    data_out.add_data_vector(p_field, "p");
    data_out.add_data_vector(q_field, "q");
    for (unsigned int k = 0; k < state.size(); ++k)
      data_out.add_data_vector(state[k], state_names[k]);
    data_out.add_data_vector(material, "material_id");
    data_out.add_data_vector(subdomain, "subdomain");
    data_out.build_patches(mapping, fe.degree);

    if (parameters.output.vtu)
      {
        // deal.II's writer reports a failed write (a full disk) as a bare
        // I/O error: name the step's files and the reason, and remove what
        // this rank left of them.
        std::string pvtu;
        errno = 0;
        try
          {
            pvtu = data_out.write_vtu_with_pvtu_record(dir + "/",
                                                       "solution",
                                                       step_number,
                                                       mpi_communicator,
                                                       4);
          }
        catch (const std::exception &e)
          {
            const std::string reason =
              errno != 0 ? " (" + std::string(std::strerror(errno)) + ")" : "";
            const std::string stem =
              dir + "/solution_" + Utilities::int_to_string(step_number, 4);
            // The piece as deal.II 9.4 names it: one file per rank below
            // 4 ranks (the n_groups = 4 of the call), else one per group.
            const unsigned int n_ranks =
              Utilities::MPI::n_mpi_processes(mpi_communicator);
            const unsigned int n_files = n_ranks < 4 ? n_ranks : 4;
            const std::string  piece =
              stem + "." +
              Utilities::int_to_string(
                Utilities::MPI::this_mpi_process(mpi_communicator) % n_files,
                Utilities::needed_digits(n_files - 1)) +
              ".vtu";
            // Only files this rank may have begun (never a directory that
            // stands in their place).
            std::error_code ignored;
            for (const std::string &f :
                 {piece, root ? stem + ".pvtu" : std::string()})
              if (!f.empty() && std::filesystem::is_regular_file(f, ignored))
                std::filesystem::remove(f, ignored);
            AssertThrow(false,
                        ExcMessage(
                          "cannot write the VTU output of step " +
                          std::to_string(step_number) + ": '" + piece +
                          "' (this rank's piece) or '" + stem + ".pvtu'" +
                          (reason.empty() ? "" : reason) + ": " +
                          short_message(e) +
                          "; this rank's files of this step were removed (on "
                          "several ranks the others' stay)"));
          }
        pvd_records.emplace_back(current_time, pvtu);
        if (root)
          {
            std::ostringstream pvd;
            DataOutBase::write_pvd_record(pvd, pvd_records);
            write_atomically(dir + "/solution.pvd", pvd.str());
          }
      }
    if (parameters.output.hdf5)
      {
        // Nodal fields (cell data is VTU-only in deal.II 9.4's HDF5 writer).
        DataOut<3> nodal;
        nodal.attach_dof_handler(dof_handler);
        nodal.add_data_vector(ghosted_solution,
                              std::vector<std::string>(3, "displacement"),
                              DataOut<3>::type_dof_data,
                              interpretation);
        nodal.build_patches(mapping, fe.degree);
        DataOutBase::DataOutFilter filter(
          DataOutBase::DataOutFilterFlags(true, true));
        nodal.write_filtered_data(filter);
        const std::string h5 =
          "solution_" + Utilities::int_to_string(step_number, 4) + ".h5";
        nodal.write_hdf5_parallel(filter, dir + "/" + h5, mpi_communicator);
        xdmf_entries.push_back(
          nodal.create_xdmf_entry(filter, h5, current_time, mpi_communicator));
        nodal.write_xdmf_file(xdmf_entries,
                              dir + "/solution.xdmf",
                              mpi_communicator);
      }
  }

  void
  QuasiStaticSolver::write_point_data(const bool fields)
  {
    const auto &out = parameters.output;
    if (out.summary_variables.empty() && !(fields && out.gauss_point_data))
      return;
    // Rows: x, y, z, the 6 stresses in Voigt order (fem/voigt.h), state
    // variables in state_names order.
    const std::size_t   width = 9 + state_names.size();
    std::vector<double> rows, values;
    for (const auto &p : points)
      {
        for (unsigned int d = 0; d < 3; ++d)
          rows.push_back(p->info.position[d]);
        for (const auto &c : voigt_pairs)
          rows.push_back(p->response.stress[c[0]][c[1]]);
        std::vector<double> sv(state_names.size(), 0.0);
        p->material->get_state_variables(values);
        const auto names = models[p->info.material_id]->state_variable_names();
        for (unsigned int k = 0; k < names.size() && k < values.size(); ++k)
          sv[std::find(state_names.begin(), state_names.end(), names[k]) -
             state_names.begin()] = values[k];
        rows.insert(rows.end(), sv.begin(), sv.end());
      }
    const auto all = Utilities::MPI::gather(mpi_communicator, rows, 0);
    if (Utilities::MPI::this_mpi_process(mpi_communicator) != 0)
      return;
    std::vector<double> table;
    for (const auto &r : all)
      table.insert(table.end(), r.begin(), r.end());
    const std::size_t  n   = table.size() / width;
    const std::string &dir = out.directory;
    if (!out.summary_variables.empty())
      {
        // Each variable's index among the state variables (its column in
        // the table is 9 + that), and its five columns.
        std::vector<SeriesColumn> columns = {{"step", "-"}, {"time", "s"}};
        std::vector<std::size_t>  index;
        for (const auto &v : out.summary_variables)
          {
            const auto it =
              std::find(state_names.begin(), state_names.end(), v);
            AssertThrow(it != state_names.end(),
                        ExcMessage(
                          "Output/Summary variables: '" + v +
                          "' is not a state variable of the materials in use"));
            index.push_back(it - state_names.begin());
            const std::string &unit = state_units[index.back()];
            columns.insert(columns.end(),
                           {{v + "_rms", unit},
                            {v + "_max_abs", unit},
                            {v + "_max_x", "m"},
                            {v + "_max_y", "m"},
                            {v + "_max_z", "m"}});
          }
        if (summary_rows.empty())
          summary_rows.push_back(series_header(columns));
        SeriesRow row(columns, 10);
        row << step_number << current_time;
        for (const std::size_t k : index)
          {
            const std::size_t c = 9 + k;
            // Points where the value is undefined (NaN) are left out.
            DefinedStatistics stats;
            for (std::size_t i = 0; i < n; ++i)
              stats.add(table[i * width + c], i);
            row << stats.rms() << stats.max_abs();
            for (unsigned int d = 0; d < 3; ++d)
              row << (stats.n_defined() ?
                        table[stats.max_abs_index() * width + d] :
                        std::numeric_limits<double>::quiet_NaN());
          }
        summary_rows.push_back(row.str());
        std::string text;
        for (const auto &r : summary_rows)
          text += r + "\n";
        write_atomically(dir + "/summary.tsv", text);
      }
    if (fields && out.gauss_point_data)
      {
        const std::string name = dir + "/gauss_points_" +
                                 Utilities::int_to_string(step_number, 4) +
                                 ".h5";
        // A failed write (a full disk) removes its temporary file.
        replace_atomically(name, [&](const std::string &part) {
          hdf5_io::File f(part, true);
          auto          column = [&](const std::size_t c) {
            std::vector<double> v(n);
            for (std::size_t i = 0; i < n; ++i)
              v[i] = table[i * width + c];
            return v;
          };
          const char *position[3] = {"x", "y", "z"};
          for (unsigned int c = 0; c < 3; ++c)
            hdf5_io::write(f, position[c], column(c));
          for (unsigned int c = 0; c < 6; ++c)
            hdf5_io::write(f,
                           std::string("stress_") + voigt_names[c],
                           column(3 + c));
          for (unsigned int k = 0; k < state_names.size(); ++k)
            hdf5_io::write(f, state_names[k], column(9 + k));
          hdf5_io::write(f, "time", std::vector<double>{current_time});
          f.close();
        });
      }
  }

  unsigned int
  QuasiStaticSolver::remove_earlier_outputs(const std::string &directory)
  {
    namespace fs = std::filesystem;
    if (!fs::is_directory(directory))
      return 0;
    // prefix + 4 or more digits, an optional ".<rank>", then one of the
    // solver's extensions (solution_0003.0.vtu, gauss_points_0003.h5).
    const auto numbered = [](const std::string           &name,
                             const std::string           &prefix,
                             const std::set<std::string> &extensions) {
      return numbered_file_index(name, prefix, extensions).has_value();
    };
    const std::set<std::string> series  = {"load_displacement.tsv",
                                           "steps.tsv",
                                           "summary.tsv",
                                           "solution.pvd",
                                           "solution.xdmf",
                                           "run_statistics.tsv"};
    unsigned int                removed = 0;
    for (const auto &entry : fs::directory_iterator(directory))
      {
        // A file of the solver's, or one it left half-written by a killed
        // run (NAME.part, only of the files written through
        // replace_atomically(): not deal.II's fields).
        std::string       name = entry.path().filename().string();
        const std::size_t n    = std::strlen(partial_suffix);
        const bool        partial =
          name.size() > n &&
          name.compare(name.size() - n, n, partial_suffix) == 0;
        if (partial)
          name.erase(name.size() - n);
        const bool ours =
          partial ? (series.count(name) > 0 && name != "solution.xdmf") ||
                      numbered(name, "gauss_points_", {"h5"}) :
                    series.count(name) > 0 ||
                      numbered(name, "solution_", {"vtu", "pvtu", "h5"}) ||
                      numbered(name, "gauss_points_", {"h5"});
        if (entry.is_regular_file() && ours)
          removed += fs::remove(entry.path());
      }
    // The earlier run's checkpoint is kept aside, not deleted (a run started
    // without --resume by mistake loses nothing): checkpoint.previous. Its
    // temporary and old copies go.
    const fs::path checkpoint = fs::path(directory) / "checkpoint";
    if (fs::exists(checkpoint / "manifest.h5"))
      {
        fs::remove_all(fs::path(directory) / "checkpoint.previous");
        fs::rename(checkpoint, fs::path(directory) / "checkpoint.previous");
        ++removed;
      }
    for (const char *aside : {"checkpoint.old", "checkpoint.tmp"})
      removed += fs::remove_all(fs::path(directory) / aside) > 0;
    return removed;
  }

  void
  QuasiStaticSolver::run()
  {
    const auto &tp    = parameters.time;
    const auto  start = Clock::now();
    double      dt    = next_dt > 0 ? next_dt : tp.initial_step;
    // After a converged Minimum-step try of the first step: the step size
    // to go on with (see below); 0 otherwise.
    double probe_resume_dt = 0.;
    if (step_number == 0)
      write_output(true);
    while (current_time < tp.end_time * (1 - 1e-12))
      {
        const double dt_try = std::min(dt, tp.end_time - current_time);
        const auto   t0     = Clock::now();
        const auto   stats  = advance(dt_try);
        if (!stats.converged)
          {
            ++accumulated.cuts;
            dt = dt_try * tp.cut_factor;
            pcout << "  step cut at t = " << current_time << " (dt " << dt_try
                  << " -> " << dt << "): " << stats.failure << std::endl;
            // Stopping at the Minimum step: the last converged state is
            // checkpointed first (also when Checkpoint every is 0), so that
            // the run can resume with other step controls.
            if (dt < tp.minimum_step && step_number > 0)
              write_checkpoint(parameters.output.directory + "/checkpoint");
            // The first step failed at two step sizes. Loads that do not
            // depend on time are applied in full at any step size, so
            // gradual cuts cannot help when they are what fails: one try at
            // the Minimum step, then stop (naming them).
            std::string fixed_loads;
            if (step_number == 0 && accumulated.cuts >= 2)
              for (const auto &load :
                   parameters.boundary.time_independent_loads(
                     current_time + dt_try,
                     current_time + dt_try / tp.cut_factor))
                fixed_loads += (fixed_loads.empty() ? "" : ", ") + load;
            if (!fixed_loads.empty() && dt_try > tp.minimum_step &&
                dt >= tp.minimum_step)
              {
                probe_resume_dt = dt;
                dt              = tp.minimum_step;
                pcout << "  the first step failed twice and the loads "
                      << fixed_loads
                      << " do not depend on time (applied in full at any "
                         "step size): one try at the Minimum step "
                      << dt << std::endl;
                continue;
              }
            AssertThrow(dt >= tp.minimum_step || fixed_loads.empty(),
                        ExcMessage(
                          "the first load step failed down to the Minimum "
                          "step = " +
                          std::to_string(tp.minimum_step) + " (" +
                          stats.failure + "). The loads " + fixed_loads +
                          " do not depend on time, so they are applied in "
                          "full whatever the step size: ramp them in time "
                          "(e.g. 'p*t'), lower them, or check their units "
                          "(applied: " +
                          parameters.boundary.describe() + ")"));
            AssertThrow(dt >= tp.minimum_step,
                        ExcMessage(
                          "load step cut below Minimum step = " +
                          std::to_string(tp.minimum_step) + " at t = " +
                          std::to_string(current_time) + ": " + stats.failure +
                          " (the load may exceed what the material "
                          "can carry, or the step is one Newton "
                          "cannot take: see the step-cut lines "
                          "above; applied: " +
                          parameters.boundary.describe() +
                          "; outputs up to t = " +
                          std::to_string(current_time) + " are kept" +
                          (step_number > 0 ?
                             std::string(", and a checkpoint of that state "
                                         "(--resume, e.g. with a smaller "
                                         "Minimum step)") :
                             std::string()) +
                          ")"));
            continue;
          }
        const bool fields = parameters.output.every > 0 ?
                              (step_number % parameters.output.every == 0) :
                              false;
        const bool last   = current_time >= tp.end_time * (1 - 1e-12);
        write_output(fields || last);
        if (parameters.output.verbosity >= 1)
          pcout << "step " << std::setw(4) << step_number
                << "  t = " << std::setw(10) << current_time
                << "  dt = " << std::setw(10) << dt_try << "  Newton "
                << std::setw(2) << stats.newton_iterations
                << "  |R| = " << std::scientific << std::setprecision(2)
                << stats.residual_norms.back() << std::defaultfloat
                << std::setprecision(6) << "  " << std::fixed
                << std::setprecision(3) << seconds_since(t0) << " s"
                << std::defaultfloat << std::setprecision(6);
        if (parameters.output.verbosity >= 1 && stats.stagnated)
          pcout << "  accepted as stalled (|R|/|f| = " << std::scientific
                << std::setprecision(2)
                << stats.residual_norms.back() / stats.force_scale << ")"
                << std::defaultfloat << std::setprecision(6);
        if (parameters.output.verbosity >= 1 && stats.predicted_fraction > 0)
          pcout << "  predicted " << std::fixed << std::setprecision(1)
                << 100 * stats.predicted_fraction << " %" << std::defaultfloat
                << std::setprecision(6);
        if (parameters.output.verbosity >= 1)
          pcout << std::endl;
        if (stats.newton_iterations <= tp.easy_iterations)
          dt = std::min(dt_try * tp.growth_factor, tp.maximum_step);
        else
          dt = dt_try;
        // The Minimum-step try of a first step that failed twice converged:
        // the constant loads were not what failed, so the cuts go on from
        // where they were (not from the Minimum step, from which the step
        // would grow back slowly or, with many Newton iterations, never).
        if (probe_resume_dt > 0.)
          {
            dt              = std::max(dt, probe_resume_dt);
            probe_resume_dt = 0.;
          }
        next_dt                  = dt;
        const unsigned int every = parameters.output.checkpoint_every;
        // A --max-steps stop always checkpoints, whatever Checkpoint every
        // says: the job's progress is what it is for.
        const bool stopping =
          stop_after_step > 0 && step_number >= stop_after_step && !last;
        if ((every > 0 && (step_number % every == 0 || last)) || stopping)
          write_checkpoint(parameters.output.directory + "/checkpoint");
        if (stopping)
          {
            pcout << "stopped after step " << step_number
                  << " at t = " << current_time << "; checkpoint written to "
                  << parameters.output.directory
                  << "/checkpoint (resume with --resume)" << std::endl;
            return;
          }
      }
    const double       total = seconds_since(start);
    const unsigned int n_it  = std::max(1u, accumulated.newton_iterations);
    pcout << "done: " << accumulated.steps << " steps, " << accumulated.cuts
          << " cuts, " << accumulated.newton_iterations << " Newton iterations";
    if (parameters.newton.stagnation_iterations > 0)
      pcout << " (" << accumulated.stagnated_steps
            << " steps accepted as stalled)";
    pcout << " in " << std::setprecision(4) << total << " s (material "
          << accumulated.evaluate << " s, assembly " << accumulated.assemble
          << " s, linear solves " << accumulated.solve
          << " s); per Newton iteration: assembly "
          << accumulated.assemble / n_it << " s, solve "
          << accumulated.solve / n_it << " s" << std::defaultfloat << std::endl;
  }
} // namespace femxdem::fem

// Builds solver inputs from .prm text, as femxdem-bvp does from a file.
#ifndef FEMXDEM_TESTS_FEM_TEST_TOOLS_H
#define FEMXDEM_TESTS_FEM_TEST_TOOLS_H

#include "fem/model_factory.h"
#include "fem/quasi_static_solver.h"

#include <deal.II/base/parameter_handler.h>

namespace femxdem::fem::testing
{
  struct Problem
  {
    ProblemParameters                                     parameters;
    std::vector<std::shared_ptr<const ConstitutiveModel>> models;
  };

  inline Problem
  make_problem(const std::string &prm_text)
  {
    ModelRegistry registry;
    register_builtin_models(registry);
    ParameterHandler prm;
    ProblemParameters::declare_parameters(prm);
    registry.declare_parameters(prm);
    prm.parse_input_from_string(prm_text);
    Problem p;
    p.parameters.parse_parameters(prm);
    for (unsigned int id = 0; id < ModelRegistry::n_material_ids; ++id)
      p.models.push_back(registry.create(prm, id, ModelContext()));
    return p;
  }

  /** Runs the whole load history without field output. */
  inline std::unique_ptr<QuasiStaticSolver>
  solve(Problem &p)
  {
    p.parameters.output.vtu       = false;
    p.parameters.output.verbosity = 0;
    p.parameters.output.directory = "fem_test_output";
    auto solver = std::make_unique<QuasiStaticSolver>(MPI_COMM_WORLD,
                                                      p.parameters,
                                                      p.models);
    solver->setup();
    solver->run();
    return solver;
  }

  inline BoundaryRecord
  record_of(const QuasiStaticSolver &solver, const types::boundary_id id)
  {
    for (const auto &r : solver.boundary_records())
      if (r.boundary_id == id)
        return r;
    throw std::runtime_error("no record for boundary " + std::to_string(id));
  }
} // namespace femxdem::fem::testing

#endif

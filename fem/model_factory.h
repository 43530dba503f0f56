/**
 * @file fem/model_factory.h
 * Name -> constitutive model registry, and the per-material-id parameter
 * subsections ("Material 0" ... "Material 3") of a boundary-value problem.
 *
 * fem/ registers its own models (register_builtin_models); coupling/ adds the
 * DEM RVE model, so the solver never names a DEM type. Each model declares its
 * parameters in a subsection named after it inside every "Material k":
 *
 *   subsection Material 0
 *     set Model = von Mises
 *     set Maximum strain increment = 0
 *     subsection von Mises
 *       set Young's modulus = 1e8
 *       ...
 *     end
 *   end
 */
#ifndef FEMXDEM_FEM_MODEL_FACTORY_H
#define FEMXDEM_FEM_MODEL_FACTORY_H

#include "fem/material_point.h"

#include <deal.II/base/mpi.h>

#include <functional>
#include <map>

namespace femxdem::fem
{
  /** What a model may need beyond its parameters while being created. */
  struct ModelContext
  {
    /** Directory of the parameter file: relative file names resolve here. */
    std::string input_directory = ".";
    /** Output directory of the run: models may write per-point files here. */
    std::string output_directory = "output";
    MPI_Comm    mpi_communicator = MPI_COMM_WORLD;
  };

  class ModelRegistry
  {
  public:
    using Declare = std::function<void(ParameterHandler &)>;
    using Create =
      std::function<std::unique_ptr<ConstitutiveModel>(ParameterHandler &,
                                                       const ModelContext &)>;

    /** Adds a model; @p declare is called inside the model's own subsection,
     *  @p create too. Throws if @p name is taken. */
    void
    add(const std::string &name, Declare declare, Create create);

    /** Names separated by '|', for Patterns::Selection. */
    std::string
    names() const;

    bool
    has(const std::string &name) const;

    /** Declares "Material 0" ... "Material <n_material_ids-1>". */
    void
    declare_parameters(ParameterHandler &prm) const;

    /** Creates the model of material id @p material_id from its subsection.
     *  Wraps it in a strain-increment guard if that parameter is positive. */
    std::unique_ptr<ConstitutiveModel>
    create(ParameterHandler   &prm,
           const unsigned int  material_id,
           const ModelContext &context) const;

    static constexpr unsigned int n_material_ids = 4;

  private:
    struct Entry
    {
      Declare declare;
      Create  create;
    };
    std::map<std::string, Entry> entries;
  };

  /** Registers "linear elastic" and "von Mises". */
  void
  register_builtin_models(ModelRegistry &registry);

  /** Subsection name of material id @p id. */
  std::string
  material_subsection(const unsigned int id);
} // namespace femxdem::fem

#endif

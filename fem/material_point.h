/**
 * @file fem/material_point.h
 * The material-point interface of the FEM core: one object per Gauss point
 * that turns a trial displacement gradient into Cauchy stress and tangent.
 *
 * Conventions (one for the whole project, see dem/conventions.h for the DEM
 * side): small-strain kinematics in the solver, stress and strain tension
 * positive, SI units (stress in Pa, strain dimensionless, time in s). The
 * soil-mechanics quantities p, q (compression positive) are produced only at
 * the output edge (fem/output.h, soil_invariants()).
 *
 * The contract that lets a costly, stateful point (a DEM RVE) fit without
 * special cases in the solver:
 *  - evaluate() starts from the last committed state every time and never
 *    modifies it; Newton iterations, line-search trials and cut steps simply
 *    call evaluate() again.
 *  - commit() accepts the state of the last evaluate(); the solver calls it
 *    once per converged step, for every point.
 *  - evaluate() may fail (converged = false with a message); the solver then
 *    cuts the step. It never throws for a physical failure.
 *  - evaluate() of different points may run concurrently on threads; a point
 *    must not share mutable data with other points.
 *  - A point may cache: evaluate() called twice with the same input may
 *    return the stored response without recomputing it.
 */
#ifndef FEMXDEM_FEM_MATERIAL_POINT_H
#define FEMXDEM_FEM_MATERIAL_POINT_H

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace femxdem::fem
{
  using namespace dealii;

  /** Stress and tangent at one quadrature point. Cauchy stress, tension
   *  positive [Pa]; tangent d(stress)/d(strain) [Pa]. */
  struct MaterialResponse
  {
    SymmetricTensor<2, 3> stress;
    SymmetricTensor<4, 3> tangent;
    bool                  converged = true;
    /** The model predicted this response without running its full
     *  computation (e.g. an RVE's elastic prediction); counted per step. */
    bool predicted = false;
    /** Why the evaluation failed (empty when converged). */
    std::string message;
  };

  /** Where a material point lives; everything a model needs to set a point
   *  up deterministically (independent of the MPI partition). */
  struct PointInfo
  {
    /** Stable index of the cell: independent of the number of ranks. */
    std::uint64_t cell_key = 0;
    /** Quadrature point index in the cell. */
    unsigned int q_point = 0;
    /** Number of quadrature points per cell. */
    unsigned int n_q_points = 1;
    /** Position of the point in the reference configuration [m]. */
    Point<3> position;
    /** Material id of the cell. */
    unsigned int material_id = 0;
  };

  /** State of the material at one quadrature point. */
  class MaterialPoint
  {
  public:
    virtual ~MaterialPoint() = default;

    /** Response to the trial total displacement gradient @p grad_u at the end
     *  of a step of length @p dt [s], starting from the last committed state.
     *  Never modifies the committed state. */
    virtual MaterialResponse
    evaluate(const Tensor<2, 3> &grad_u, const double dt) = 0;

    /** Accept the state of the last evaluate() as converged. */
    virtual void
    commit() = 0;

    /** Committed state variables, in the order of the model's
     *  state_variable_names(); overwrites @p values. */
    virtual void
    get_state_variables(std::vector<double> &values) const = 0;

    /** Committed state as bytes (checkpoints); the default is stateless. */
    virtual void
    save(std::vector<char> &bytes) const
    {
      bytes.clear();
    }

    /** Restore a committed state written by save(). */
    virtual void
    load(const std::vector<char> &bytes)
    {
      (void)bytes;
    }
  };

  /** One material family with its parameters (one object per material id);
   *  creates the points of the cells with that id. */
  class ConstitutiveModel
  {
  public:
    virtual ~ConstitutiveModel() = default;

    virtual std::unique_ptr<MaterialPoint>
    create_material_point(const PointInfo &info) const = 0;

    /** Names of the state variables its points report (may be empty). */
    virtual std::vector<std::string>
    state_variable_names() const = 0;

    /** Their units, in the same order: SI symbols, "-" for a pure number
     *  (the headings of summary.tsv, fem/tsv_series.h). By default all
     *  "-". */
    virtual std::vector<std::string>
    state_variable_units() const
    {
      return std::vector<std::string>(state_variable_names().size(), "-");
    }

    /** Relative cost of one evaluate() of its points (1 for a closed-form
     *  law); sets the cell weights of the MPI partition. */
    virtual double
    cost_per_point() const
    {
      return 1.0;
    }
  };
} // namespace femxdem::fem

#endif

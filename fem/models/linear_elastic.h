/**
 * @file fem/models/linear_elastic.h
 * Isotropic linear elasticity (Hooke's law), small strain:
 *   sigma = lambda tr(eps) 1 + 2 mu eps = K tr(eps) 1 + 2 G dev(eps)
 * E [Pa], nu [-]; lambda = E nu / ((1+nu)(1-2nu)), mu = G = E / (2(1+nu)).
 */
#ifndef FEMXDEM_FEM_MODELS_LINEAR_ELASTIC_H
#define FEMXDEM_FEM_MODELS_LINEAR_ELASTIC_H

#include "fem/material_point.h"

namespace femxdem::fem
{
  struct ElasticParameters
  {
    double youngs_modulus = 1.0e8;
    double poisson_ratio  = 0.25;

    double
    shear_modulus() const
    {
      return youngs_modulus / (2.0 * (1.0 + poisson_ratio));
    }
    double
    bulk_modulus() const
    {
      return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio));
    }
    double
    lambda() const
    {
      return youngs_modulus * poisson_ratio /
             ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio));
    }

    /** "Young's modulus" and "Poisson's ratio", one table
     *  (fem/parameter_table.h; the defaults above). */
    template <class Table>
    void
    entries(Table &t);

    /** Declares "Young's modulus" and "Poisson's ratio" in the current
     * subsection. */
    static void
    declare_parameters(ParameterHandler &prm);
    /** Reads them; throws naming the key if E <= 0 or nu not in (-1, 0.5). */
    void
    parse_parameters(ParameterHandler &prm);
  };

  /** K 1(x)1 + 2G I_dev [Pa]. */
  SymmetricTensor<4, 3>
  isotropic_stiffness(const double bulk_modulus, const double shear_modulus);

  /** Small-strain tensor sym(grad_u). */
  inline SymmetricTensor<2, 3>
  small_strain(const Tensor<2, 3> &grad_u)
  {
    return symmetrize(grad_u);
  }

  class LinearElasticModel : public ConstitutiveModel
  {
  public:
    explicit LinearElasticModel(const ElasticParameters &parameters);

    std::unique_ptr<MaterialPoint>
    create_material_point(const PointInfo &info) const override;

    std::vector<std::string>
    state_variable_names() const override
    {
      return {};
    }

    static void
    declare_parameters(ParameterHandler &prm);

  private:
    SymmetricTensor<4, 3> stiffness;
  };
} // namespace femxdem::fem

#endif

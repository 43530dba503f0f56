#include "fem/models/linear_elastic.h"

#include "fem/parameter_table.h"

namespace femxdem::fem
{
  template <class Table>
  void
  ElasticParameters::entries(Table &t)
  {
    t.number("Young's modulus", youngs_modulus, Patterns::Double(), "E [Pa]");
    t.number("Poisson's ratio",
             poisson_ratio,
             Patterns::Double(),
             "nu [-], in (-1, 0.5)");
  }

  void
  ElasticParameters::declare_parameters(ParameterHandler &prm)
  {
    declare_entries<ElasticParameters>(prm);
  }

  void
  ElasticParameters::parse_parameters(ParameterHandler &prm)
  {
    parse_entries(prm, *this);
    AssertThrow(youngs_modulus > 0,
                ExcMessage(
                  "Young's modulus = " + std::to_string(youngs_modulus) +
                  ": must be positive"));
    AssertThrow(poisson_ratio > -1.0 && poisson_ratio < 0.5,
                ExcMessage(
                  "Poisson's ratio = " + std::to_string(poisson_ratio) +
                  ": must lie in (-1, 0.5)"));
  }

  SymmetricTensor<4, 3>
  isotropic_stiffness(const double bulk_modulus, const double shear_modulus)
  {
    const SymmetricTensor<2, 3> one = unit_symmetric_tensor<3>();
    return bulk_modulus * outer_product(one, one) +
           2.0 * shear_modulus * deviator_tensor<3>();
  }

  namespace
  {
    class LinearElasticPoint : public MaterialPoint
    {
    public:
      explicit LinearElasticPoint(const SymmetricTensor<4, 3> &stiffness)
        : stiffness(stiffness)
      {}

      MaterialResponse
      evaluate(const Tensor<2, 3> &grad_u, const double) override
      {
        MaterialResponse r;
        r.tangent = stiffness;
        r.stress  = stiffness * small_strain(grad_u);
        return r;
      }

      void
      commit() override
      {}

      void
      get_state_variables(std::vector<double> &values) const override
      {
        values.clear();
      }

    private:
      const SymmetricTensor<4, 3> stiffness;
    };
  } // namespace

  LinearElasticModel::LinearElasticModel(const ElasticParameters &p)
    : stiffness(isotropic_stiffness(p.bulk_modulus(), p.shear_modulus()))
  {}

  std::unique_ptr<MaterialPoint>
  LinearElasticModel::create_material_point(const PointInfo &) const
  {
    return std::make_unique<LinearElasticPoint>(stiffness);
  }

  void
  LinearElasticModel::declare_parameters(ParameterHandler &prm)
  {
    ElasticParameters::declare_parameters(prm);
  }
} // namespace femxdem::fem

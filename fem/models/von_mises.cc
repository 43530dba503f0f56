#include "fem/models/von_mises.h"

#include "fem/parameter_table.h"

#include <cmath>
#include <cstring>

namespace femxdem::fem
{
  template <class Table>
  void
  VonMisesParameters::entries(Table &t)
  {
    t.number("Yield stress",
             yield_stress,
             Patterns::Double(),
             "sigma_y0 [Pa], in terms of q");
    t.number(
      "Hardening modulus",
      hardening_modulus,
      Patterns::Double(),
      "H [Pa]: d sigma_y / d alpha; negative for softening (needs 3G + H > 0)");
    t.number("Residual yield stress",
             residual_yield_stress,
             Patterns::Double(),
             "sigma_res [Pa]: floor of the yield stress under softening");
  }

  void
  VonMisesParameters::declare_parameters(ParameterHandler &prm)
  {
    ElasticParameters::declare_parameters(prm);
    declare_entries<VonMisesParameters>(prm);
  }

  void
  VonMisesParameters::parse_parameters(ParameterHandler &prm)
  {
    elastic.parse_parameters(prm);
    parse_entries(prm, *this);
    validate();
  }

  void
  VonMisesParameters::validate() const
  {
    AssertThrow(yield_stress > 0,
                ExcMessage("Yield stress = " + std::to_string(yield_stress) +
                           ": must be positive"));
    AssertThrow(residual_yield_stress >= 0 &&
                  residual_yield_stress <= yield_stress,
                ExcMessage("Residual yield stress = " +
                           std::to_string(residual_yield_stress) +
                           ": must lie in [0, Yield stress]"));
    AssertThrow(3.0 * elastic.shear_modulus() + hardening_modulus > 0,
                ExcMessage(
                  "Hardening modulus = " + std::to_string(hardening_modulus) +
                  ": 3G + H must be positive (G = " +
                  std::to_string(elastic.shear_modulus()) + " Pa)"));
  }

  MaterialResponse
  von_mises_return_mapping(const VonMisesParameters    &p,
                           const SymmetricTensor<2, 3> &strain,
                           const VonMisesState         &old,
                           VonMisesState               &updated)
  {
    const double                G   = p.elastic.shear_modulus();
    const double                K   = p.elastic.bulk_modulus();
    const SymmetricTensor<2, 3> one = unit_symmetric_tensor<3>();

    const SymmetricTensor<2, 3> elastic_strain = strain - old.plastic_strain;
    const SymmetricTensor<2, 3> s_trial = 2.0 * G * deviator(elastic_strain);
    const double                s_norm  = s_trial.norm();
    const double                q_trial = std::sqrt(1.5) * s_norm;
    const double                alpha_n = old.equivalent_plastic_strain;
    const double                sigma_y_n =
      std::max(p.yield_stress + p.hardening_modulus * alpha_n,
               p.residual_yield_stress);

    MaterialResponse r;
    updated = old;
    if (q_trial <= sigma_y_n * (1.0 + 1e-12))
      {
        r.stress  = K * trace(elastic_strain) * one + s_trial;
        r.tangent = isotropic_stiffness(K, G);
        return r;
      }

    // Active branch: the hardening/softening line, or the residual plateau.
    const bool on_plateau_already =
      p.yield_stress + p.hardening_modulus * alpha_n <= p.residual_yield_stress;
    double H_active = on_plateau_already ? 0.0 : p.hardening_modulus;
    double dgamma   = (q_trial - sigma_y_n) / (3.0 * G + H_active);
    if (!on_plateau_already &&
        p.yield_stress + p.hardening_modulus * (alpha_n + dgamma) <
          p.residual_yield_stress)
      {
        H_active = 0.0;
        dgamma   = (q_trial - p.residual_yield_stress) / (3.0 * G);
      }

    const SymmetricTensor<2, 3> n = s_trial / s_norm;
    updated.plastic_strain += dgamma * std::sqrt(1.5) * n;
    updated.equivalent_plastic_strain += dgamma;

    const double factor = 1.0 - 3.0 * G * dgamma / q_trial;
    r.stress            = K * trace(elastic_strain) * one + factor * s_trial;
    r.tangent           = K * outer_product(one, one) +
                2.0 * G * factor * deviator_tensor<3>() +
                6.0 * G * G * (dgamma / q_trial - 1.0 / (3.0 * G + H_active)) *
                  outer_product(n, n);
    return r;
  }

  namespace
  {
    class VonMisesPoint : public MaterialPoint
    {
    public:
      explicit VonMisesPoint(const VonMisesParameters &p)
        : parameters(p)
      {}

      MaterialResponse
      evaluate(const Tensor<2, 3> &grad_u, const double) override
      {
        return von_mises_return_mapping(parameters,
                                        small_strain(grad_u),
                                        committed,
                                        trial);
      }

      void
      commit() override
      {
        committed = trial;
      }

      void
      get_state_variables(std::vector<double> &values) const override
      {
        values = {committed.equivalent_plastic_strain,
                  std::max(parameters.yield_stress +
                             parameters.hardening_modulus *
                               committed.equivalent_plastic_strain,
                           parameters.residual_yield_stress)};
      }

      void
      save(std::vector<char> &bytes) const override
      {
        bytes.resize(sizeof(VonMisesState));
        std::memcpy(bytes.data(), &committed, sizeof(VonMisesState));
      }

      void
      load(const std::vector<char> &bytes) override
      {
        AssertThrow(bytes.size() == sizeof(VonMisesState),
                    ExcMessage("von Mises point: checkpoint record has " +
                               std::to_string(bytes.size()) +
                               " bytes, expected " +
                               std::to_string(sizeof(VonMisesState))));
        std::memcpy(&committed, bytes.data(), sizeof(VonMisesState));
        trial = committed;
      }

    private:
      const VonMisesParameters &parameters;
      VonMisesState             committed, trial;
    };
  } // namespace

  VonMisesModel::VonMisesModel(const VonMisesParameters &p)
    : parameters(p)
  {
    parameters.validate();
  }

  std::unique_ptr<MaterialPoint>
  VonMisesModel::create_material_point(const PointInfo &) const
  {
    return std::make_unique<VonMisesPoint>(parameters);
  }

  std::vector<std::string>
  VonMisesModel::state_variable_names() const
  {
    return {"equivalent_plastic_strain", "yield_stress"};
  }

  std::vector<std::string>
  VonMisesModel::state_variable_units() const
  {
    return {"-", "Pa"};
  }
} // namespace femxdem::fem

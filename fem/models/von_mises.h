/**
 * @file fem/models/von_mises.h
 * J2 (von Mises) elastoplasticity with linear isotropic hardening or
 * softening down to a residual yield stress; small strain, associated flow,
 * backward-Euler radial return and its consistent tangent (Simo & Hughes
 * 1998, Box 3.2; de Souza Neto et al. 2008, eqs. 7.91 and 7.120).
 *
 *   yield function  f = q - sigma_y(alpha),  q = sqrt(3/2) |dev sigma|
 *   yield stress    sigma_y(alpha) = max(sigma_y0 + H alpha, sigma_res)  [Pa]
 *   flow            d eps^p = d gamma sqrt(3/2) n,  n = s / |s|,  d alpha = d
 * gamma return          q_tr - 3 G dgamma = sigma_y(alpha_n + dgamma) tangent
 * K 1(x)1 + 2G (1 - 3G dgamma / q_tr) I_dev
 *                   + 6 G^2 (dgamma / q_tr - 1 / (3G + H_a)) n(x)n
 * with H_a the slope of the active branch (H, or 0 on the residual plateau).
 * H < 0 (softening) needs 3G + H > 0. Units: stresses and moduli in Pa.
 */
#ifndef FEMXDEM_FEM_MODELS_VON_MISES_H
#define FEMXDEM_FEM_MODELS_VON_MISES_H

#include "fem/models/linear_elastic.h"

namespace femxdem::fem
{
  struct VonMisesParameters
  {
    ElasticParameters elastic;
    double            yield_stress      = 1.0e5; ///< sigma_y0 [Pa]
    double            hardening_modulus = 0.0; ///< H [Pa], negative: softening
    double            residual_yield_stress = 0.0; ///< sigma_res [Pa]

    /** The three entries above (the elastic ones are ElasticParameters'),
     *  one table (fem/parameter_table.h; the defaults above). */
    template <class Table>
    void
    entries(Table &t);

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
    /** Throws naming the parameter when the set is not admissible. */
    void
    validate() const;
  };

  struct VonMisesState
  {
    SymmetricTensor<2, 3> plastic_strain;
    double                equivalent_plastic_strain = 0.0; ///< alpha [-]
  };

  /** Radial return from @p old for total strain @p strain: returns stress and
   *  consistent tangent and writes the new state into @p updated. */
  MaterialResponse
  von_mises_return_mapping(const VonMisesParameters    &p,
                           const SymmetricTensor<2, 3> &strain,
                           const VonMisesState         &old,
                           VonMisesState               &updated);

  class VonMisesModel : public ConstitutiveModel
  {
  public:
    explicit VonMisesModel(const VonMisesParameters &parameters);

    std::unique_ptr<MaterialPoint>
    create_material_point(const PointInfo &info) const override;

    /** equivalent_plastic_strain [-], yield_stress [Pa] */
    std::vector<std::string>
    state_variable_names() const override;

    /** "-", "Pa" */
    std::vector<std::string>
    state_variable_units() const override;

  private:
    VonMisesParameters parameters;
  };
} // namespace femxdem::fem

#endif

/**
 * @file coupling/rve_state_variables.h
 * The state variables of a 'dem rve' material point, computed from its
 * committed RVE state (coupling/rve_material_point.h), addressed by name:
 * B_N (eq. 24), B_0 (eq. 25), B_sigma (eq. 26 with the envelope eq. 27),
 * eps_d_p (the equivalent plastic strain of docs/model.md, AMBIG-8, with the
 * sample's moduli), void ratio, coordination number, intact-bond fraction,
 * fabric anisotropy, B_sigma_law (eq. 28 or 29 on eps_d_p), B_sigma_error =
 * B_sigma_law - B_sigma, and the DEM steps run since the sample. All
 * dimensionless (dem_steps a count).
 */
#ifndef FEMXDEM_COUPLING_RVE_STATE_VARIABLES_H
#define FEMXDEM_COUPLING_RVE_STATE_VARIABLES_H

#include "coupling/rve_material_point.h"

#include <array>
#include <vector>

namespace femxdem::coupling
{
  /** Index of a state variable; the order is that of
   *  rve_state_variable_names and RveModel::state_variable_names(). */
  enum StateVariable : unsigned int
  {
    sv_B_N,
    sv_B_0,
    sv_B_sigma,
    sv_eps_d_p,
    sv_void_ratio,
    sv_coordination_number,
    sv_intact_bond_fraction,
    sv_fabric_anisotropy,
    sv_B_sigma_law,
    sv_B_sigma_error,
    sv_dem_steps,
    n_state_variables
  };

  inline constexpr std::array<const char *, n_state_variables>
    rve_state_variable_names = {{"B_N",
                                 "B_0",
                                 "B_sigma",
                                 "eps_d_p",
                                 "void_ratio",
                                 "coordination_number",
                                 "intact_bond_fraction",
                                 "fabric_anisotropy",
                                 "B_sigma_law",
                                 "B_sigma_error",
                                 "dem_steps"}};

  /** The state variables of the RVE state @p s of a point that started
   *  from @p sample, with the envelope and evolution law of @p parameters;
   *  B_sigma (and B_sigma_error) NaN where eq. 26 is undefined (p <= 0 or
   *  B_0 outside [0, 1]). */
  std::vector<double>
  rve_state_variables(const dem::RveState      &s,
                      const RveSample          &sample,
                      const RveModelParameters &parameters);
} // namespace femxdem::coupling

#endif

#ifndef femxdem_coupling_dem_parameters_h
#define femxdem_coupling_dem_parameters_h

/**
 * @file
 * deal.II ParameterHandler entries of the plain dem:: parameter structs
 * (STYLE 5: dem/ stays free of deal.II, its .prm entries live here).
 * Units SI in every entry; Table 1 of He, Li & Rui (2024) as defaults.
 */

#include <deal.II/base/parameter_handler.h>

#include "dem/contact_parameters.h"
#include "dem/rve.h"
#include "dem/sample_generation.h"

namespace femxdem::coupling
{
  /** subsection "Contact model": dem::ContactParameters (paper Table 1). */
  void
  declare_contact_parameters(dealii::ParameterHandler &prm);
  dem::ContactParameters
  parse_contact_parameters(dealii::ParameterHandler &prm);

  /** subsection "Numerics": the rest of dem::RveParameters. */
  void
  declare_rve_numerics(dealii::ParameterHandler &prm);
  void
  parse_rve_numerics(dealii::ParameterHandler &prm,
                     dem::RveParameters       &parameters);
} // namespace femxdem::coupling

#endif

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
#include "dem/degradation_fits.h"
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

  /**
   * The eq-27 strength envelope as one entry, `Strength envelope = M, p_t,
   * p_c, n` (M [-], p_t [Pa], p_c [Pa], n [-]): the one schema of both apps
   * (femxdem-rve's `Degradation`, femxdem-bvp's `dem rve` material).
   */
  extern const char *const strength_envelope_documentation;

  /** "M, p_t, p_c, n" of @p envelope (shortest decimals that read back). */
  std::string
  strength_envelope_text(const dem::StrengthEnvelope &envelope);

  /** The envelope of @p text "M, p_t, p_c, n", checked (M > 0,
   *  0 <= p_t < p_c, n > 0); errors name @p where and the entry. */
  dem::StrengthEnvelope
  parse_strength_envelope(const std::string &text, const std::string &where);
} // namespace femxdem::coupling

#endif

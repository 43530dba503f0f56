#include "dem/contact_parameters.h"

#include "dem/assert.h"
#include "dem/laws/contact_law.h"

#include <cmath>

namespace femxdem::dem
{
  namespace
  {
    void
    require_in(const char  *name,
               const double value,
               const double lower,
               const double upper,
               const bool   lower_open)
    {
      DEM_REQUIRE(std::isfinite(value),
                  "parameter '" << name << "' is not finite: " << value);
      const bool lower_ok = lower_open ? value > lower : value >= lower;
      DEM_REQUIRE(lower_ok && value <= upper,
                  "parameter '" << name << "' = " << value << " is outside "
                                << (lower_open ? "(" : "[") << lower << ", "
                                << upper << "]");
    }
  } // namespace

  void
  ContactParameters::validate() const
  {
    constexpr double inf = HUGE_VAL;
    require_in("density", density, 0., inf, true);
    require_in("local damping", local_damping, 0., 1., false);
    require_in("particle modulus", particle_modulus, 0., inf, true);
    require_in("stiffness ratio", stiffness_ratio, 0., inf, true);
    require_in("friction coefficient", friction_coefficient, 0., inf, false);
    require_in("shape factor", shape_factor, 0., 1., false);
    require_in("crushing parameter", crushing_parameter, 0., inf, false);
    require_in("van der Waals force", van_der_waals_force, 0., inf, false);
    require_in("bond modulus", bond_modulus, 0., inf, true);
    require_in("bond modulus reduction", bond_modulus_reduction, 0., 1., true);
    require_in("bond stiffness ratio", bond_stiffness_ratio, 0., inf, true);
    require_in("bond compressive strength",
               bond_compressive_strength,
               0.,
               inf,
               true);
    require_in("bond strength ratio", bond_strength_ratio, 0., 1., true);
    require_in("bond radius multiplier", bond_radius_multiplier, 0., 1., true);
    require_in("bond gap threshold", bond_gap_threshold, 0., inf, false);
    require_in("size effect c1", size_effect_c1, 0., inf, true);
    require_in("size effect c2", size_effect_c2, -inf, inf, false);
    require_in("size effect c3", size_effect_c3, -inf, inf, false);
    require_in("envelope shear", envelope_shear, 0., inf, true);
    require_in("envelope rolling", envelope_rolling, 0., inf, true);
    require_in("envelope twisting", envelope_twisting, 0., inf, true);
    DEM_REQUIRE(static_cast<int>(law) >= 0 &&
                  static_cast<int>(law) < n_contact_laws,
                "unknown contact law " << static_cast<int>(law));
    require_in("Young modulus", young_modulus, 0., inf, true);
    require_in("Poisson ratio", poisson_ratio, -1., 0.5, true);
    DEM_REQUIRE(poisson_ratio < 0.5,
                "parameter 'Poisson ratio' = " << poisson_ratio
                                               << " is outside (-1, 0.5)");
  }

  std::string
  to_string(const ContactLaw law)
  {
    return law_name(law);
  }

  std::string
  contact_law_names(const std::string &separator, const std::string &quote)
  {
    std::string names;
    internal::for_each_law(ContactLawKernels(), [&](auto l) {
      names += (names.empty() ? "" : separator) + quote +
               decltype(l)::traits::name + quote;
    });
    return names;
  }

  std::string
  contact_law_descriptions()
  {
    std::string text;
    int         index = 0;
    internal::for_each_law(ContactLawKernels(), [&](auto l) {
      if (index > 0)
        text += index + 1 == n_contact_laws ? ", or " : ", ";
      text += decltype(l)::traits::description;
      ++index;
    });
    return text;
  }

  ContactLaw
  parse_contact_law(const std::string &name)
  {
    for (int law = 0; law < n_contact_laws; ++law)
      if (name == to_string(static_cast<ContactLaw>(law)))
        return static_cast<ContactLaw>(law);
    DEM_REQUIRE(false,
                "unknown contact law '" << name << "' (known: "
                                        << contact_law_names(", ", "'") << ")");
    return ContactLaw::bonded_rolling_twisting; // not reached
  }
} // namespace femxdem::dem

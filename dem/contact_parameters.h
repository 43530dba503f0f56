#ifndef femxdem_dem_contact_parameters_h
#define femxdem_dem_contact_parameters_h

/**
 * @file
 * Material parameters of the bonded contact model of He, Li & Rui (2024),
 * "Discrete Element Method Analyses of Bond Degradation Evolutions for
 * Cemented Soils", Fractal Fract. 8(2):119, Table 1. Defaults are Table 1
 * (sample I, bond compressive strength 5 MPa). Units SI.
 * Equation numbers refer to the paper; tags (P1, B6, ...) to
 * docs/model.md.
 */

#include "dem/laws/law_registry.h"

#include <string>

namespace femxdem::dem
{
#define FEMXDEM_CONTACT_LAW_ENUMERATOR(id, name, Interaction, bonds) name = id,
  /** The contact laws (docs/model.md section 1), ContactLaw::<name> = <id>,
   *  made by the build from the registration line of every
   *  dem/laws/<name>_kernel.h (dem/laws/law_registration.h; dem/README.md,
   *  "Adding a contact law"; the list is the generated
   *  <build dir>/generated/dem/laws/law_registry.h). */
  enum class ContactLaw
  {
    FEMXDEM_CONTACT_LAWS(FEMXDEM_CONTACT_LAW_ENUMERATOR)
  };
#undef FEMXDEM_CONTACT_LAW_ENUMERATOR

  /** The .prm name of @p law (its LawTraits::name), e.g. "hertz mindlin". */
  std::string
  to_string(ContactLaw law);

  /** The names of every law (to_string()), each between @p quote, joined
   *  by @p separator, e.g. "bonded rolling twisting|hertz mindlin". */
  std::string
  contact_law_names(const std::string &separator,
                    const std::string &quote = "");

  /** What every law is (LawTraits::description), in the order of the
   *  registry, joined as "A, B, or C" (the .prm help of Contact law). */
  std::string
  contact_law_descriptions();

  /** The law named @p name (to_string()); throws dem::Error naming it and
   *  the known names otherwise. */
  ContactLaw
  parse_contact_law(const std::string &name);

  /** Table 1 of the paper: particle interaction, van der Waals and bond;
   *  and the Hertz-Mindlin law's grain elasticity. */
  struct ContactParameters
  {
    /** The contact law. Its particle-interaction constants: particle
     *  modulus and stiffness ratio (bonded law), or Young's modulus and
     *  Poisson's ratio (Hertz-Mindlin); the rest is shared. */
    ContactLaw law = ContactLaw::bonded_rolling_twisting;
    /** Grain Young's modulus E [Pa] (Hertz-Mindlin, HM2). */
    double young_modulus = 70e9;
    /** Grain Poisson's ratio nu in (-1, 0.5) [-] (Hertz-Mindlin, HM2-HM3). */
    double poisson_ratio = 0.25;
    /** Particle density rho [kg/m^3]. */
    double density = 2710.;
    /** Cundall local damping coefficient alpha [-] (spec N3). */
    double local_damping = 0.7;
    /** Particle effective modulus E* [Pa] (eq. 5). */
    double particle_modulus = 800e6;
    /** Normal-to-shear stiffness ratio kappa* = k_n/k_s [-] (eq. 6). */
    double stiffness_ratio = 1.5;
    /** Inter-particle friction coefficient mu [-] (eq. 2). */
    double friction_coefficient = 0.5;
    /** Shape parameter beta: contact radius R_c = beta R [-] (eqs. 3-4). */
    double shape_factor = 0.21;
    /** Local crushing parameter zeta_c of the rolling limit [-] (eq. 3). */
    double crushing_parameter = 2.1;
    /** Constant van der Waals attraction F_v, ball-ball only [N] (eq. 1). */
    double van_der_waals_force = 1.6e-6;

    /** Bond effective modulus E-bar* [Pa] (eq. 11). */
    double bond_modulus = 200e6;
    /** Bond modulus reduction factor eta_E in (0, 1] [-] (eq. 11). */
    double bond_modulus_reduction = 0.2;
    /** Bond normal-to-shear stiffness ratio kappa-bar* [-] (eq. 12). */
    double bond_stiffness_ratio = 2.0;
    /** Bond material compressive strength sigma_c^b [Pa] (eq. 13). */
    double bond_compressive_strength = 5e6;
    /** Tensile-to-compressive strength ratio eta_sigma [-] (eq. 14). */
    double bond_strength_ratio = 0.1;
    /** Bond radius multiplier lambda_b, R_b = lambda_b R [-]. */
    double bond_radius_multiplier = 0.35;
    /** Bond gap threshold g_c: a bond forms if gap < g_c R_b [-]. */
    double bond_gap_threshold = 0.1;
    /** Size-effect constants c1, c2, c3 of eq. 13 [-]. */
    double size_effect_c1 = 1.45;
    double size_effect_c2 = -0.7;
    double size_effect_c3 = 1. / 6.;
    /** Envelope shape constants m_s, m_r, m_t of eq. 15 [-]. */
    double envelope_shear    = 0.5;
    double envelope_rolling  = 0.3;
    double envelope_twisting = 0.36;

    /**
     * Throw dem::Error naming the first parameter that is out of range
     * (non-finite, negative where it must be positive, ratios outside their
     * intervals).
     */
    void
    validate() const;
  };
} // namespace femxdem::dem

#endif

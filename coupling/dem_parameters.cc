#include "coupling/dem_parameters.h"

#include "fem/parameter_table.h"

namespace femxdem::coupling
{
  using fem::shortest_decimal;

  using dealii::ParameterHandler;
  using dealii::Patterns::Double;

  namespace
  {
    // One table for declaration and parsing, so the two cannot drift apart.
    template <class Function>
    void
    for_each_contact_entry(dem::ContactParameters &c, const Function &f)
    {
      f("Density", c.density, 0., "Particle density rho [kg/m^3]");
      f("Local damping",
        c.local_damping,
        0.,
        "Cundall local damping alpha [-] (spec N3)");
      f("Particle modulus",
        c.particle_modulus,
        0.,
        "Particle effective modulus E* [Pa] (eq. 5)");
      f("Stiffness ratio",
        c.stiffness_ratio,
        0.,
        "k_n/k_s of the particle interaction [-] (eq. 6)");
      f("Friction coefficient",
        c.friction_coefficient,
        0.,
        "Inter-particle friction mu [-] (eq. 2)");
      f("Shape factor",
        c.shape_factor,
        0.,
        "beta, contact radius R_c = beta R [-]; 0 switches rolling and twisting off");
      f("Crushing parameter",
        c.crushing_parameter,
        0.,
        "zeta_c of the rolling limit [-] (eq. 3)");
      f("Van der Waals force",
        c.van_der_waals_force,
        0.,
        "Constant attraction F_v, ball-ball [N] (eq. 1); 0 switches it off");
      f("Bond modulus",
        c.bond_modulus,
        0.,
        "Bond effective modulus [Pa] (eq. 11)");
      f("Bond modulus reduction",
        c.bond_modulus_reduction,
        0.,
        "eta_E in (0, 1] [-] (eq. 11)");
      f("Bond stiffness ratio",
        c.bond_stiffness_ratio,
        0.,
        "k_n^b/k_s^b [-] (eq. 12)");
      f("Bond compressive strength",
        c.bond_compressive_strength,
        0.,
        "sigma_c^b [Pa] (eq. 13): 5e6 sample I, 25e6 sample II");
      f("Bond strength ratio",
        c.bond_strength_ratio,
        0.,
        "eta_sigma = sigma_t^b/sigma_c^b [-] (eq. 14)");
      f("Bond radius multiplier",
        c.bond_radius_multiplier,
        0.,
        "lambda_b, R_b = lambda_b R [-]");
      f("Bond gap threshold",
        c.bond_gap_threshold,
        0.,
        "g_c: a bond forms if the gap < g_c R_b [-]");
      f("Size effect c1", c.size_effect_c1, 0., "c1 of eq. 13 [-]");
      f("Size effect c2", c.size_effect_c2, -1e300, "c2 of eq. 13 [-]");
      f("Size effect c3", c.size_effect_c3, -1e300, "c3 of eq. 13 [-]");
      f("Envelope shear", c.envelope_shear, 0., "m_s of eq. 15 [-]");
      f("Envelope rolling", c.envelope_rolling, 0., "m_r of eq. 15 [-]");
      f("Envelope twisting", c.envelope_twisting, 0., "m_t of eq. 15 [-]");
      f("Young modulus",
        c.young_modulus,
        0.,
        "Grain Young's modulus E [Pa] (Contact law = hertz mindlin only, "
        "docs/model.md HM2)");
      f("Poisson ratio",
        c.poisson_ratio,
        -1.,
        "Grain Poisson's ratio nu in (-1, 0.5) [-] (Contact law = hertz "
        "mindlin only, HM2-HM3)");
    }
  } // namespace

  void
  declare_contact_parameters(ParameterHandler &prm)
  {
    dem::ContactParameters defaults;
    prm.enter_subsection("Contact model");
    prm.declare_entry("Contact law",
                      dem::to_string(defaults.law),
                      dealii::Patterns::Selection(dem::contact_law_names("|")),
                      "The contact law (docs/model.md section 1): " +
                        dem::contact_law_descriptions());
    for_each_contact_entry(defaults,
                           [&](const char   *name,
                               const double &value,
                               const double  lower,
                               const char   *doc) {
                             prm.declare_entry(name,
                                               shortest_decimal(value),
                                               Double(lower),
                                               doc);
                           });
    prm.leave_subsection();
  }

  dem::ContactParameters
  parse_contact_parameters(ParameterHandler &prm)
  {
    dem::ContactParameters c;
    prm.enter_subsection("Contact model");
    c.law = dem::parse_contact_law(prm.get("Contact law"));
    for_each_contact_entry(c,
                           [&](const char *name,
                               double     &value,
                               double,
                               const char *) { value = prm.get_double(name); });
    prm.leave_subsection();
    c.validate();
    return c;
  }

  void
  declare_rve_numerics(ParameterHandler &prm)
  {
    const dem::RveParameters d;
    prm.enter_subsection("Numerics");
    prm.declare_entry("Skin factor",
                      shortest_decimal(d.skin_factor),
                      Double(0.),
                      "Verlet skin / smallest radius [-]");
    prm.declare_entry("Time step",
                      shortest_decimal(d.time_step),
                      Double(0.),
                      "Fixed time step [s]; 0 = automatic (spec N4)");
    prm.declare_entry("Time step safety",
                      shortest_decimal(d.time_step_safety),
                      Double(0., 1.),
                      "Safety factor of the automatic time step [-]");
    prm.declare_entry("Density scaling",
                      shortest_decimal(d.density_scaling),
                      Double(1.),
                      "Multiplier of the inertial masses [-] (spec 2.5)");
    prm.leave_subsection();
  }

  void
  parse_rve_numerics(ParameterHandler &prm, dem::RveParameters &p)
  {
    prm.enter_subsection("Numerics");
    p.skin_factor      = prm.get_double("Skin factor");
    p.time_step        = prm.get_double("Time step");
    p.time_step_safety = prm.get_double("Time step safety");
    p.density_scaling  = prm.get_double("Density scaling");
    prm.leave_subsection();
    p.validate();
  }

  const char *const strength_envelope_documentation =
    "M, p_t, p_c, n of eq. 27: M [-], p_t [Pa], p_c [Pa], n [-], with "
    "M > 0, 0 <= p_t < p_c, n > 0 (fitted by femxdem-rve-analyze to the "
    "CTT peaks of a campaign, apps/bvp/samples/fit_library.sh)";

  std::string
  strength_envelope_text(const dem::StrengthEnvelope &e)
  {
    return shortest_decimal(e.M) + ", " + shortest_decimal(e.p_t) + ", " +
           shortest_decimal(e.p_c) + ", " + shortest_decimal(e.n);
  }

  dem::StrengthEnvelope
  parse_strength_envelope(const std::string &text, const std::string &where)
  {
    const std::string              entry = where + ": 'Strength envelope'";
    const std::vector<std::string> values =
      dealii::Utilities::split_string_list(text);
    AssertThrow(values.size() == 4,
                dealii::ExcMessage(entry + " = '" + text +
                                   "' must be four numbers M, p_t, p_c, n"));
    std::vector<double> v;
    for (const std::string &value : values)
      try
        {
          v.push_back(dealii::Utilities::string_to_double(value));
        }
      catch (...)
        {
          AssertThrow(false,
                      dealii::ExcMessage(entry + ": '" + value +
                                         "' is not a number"));
        }
    AssertThrow(v[0] > 0. && v[1] >= 0. && v[2] > v[1] && v[3] > 0.,
                dealii::ExcMessage(entry + " = '" + text +
                                   "' needs M > 0, 0 <= p_t < p_c, n > 0"));
    dem::StrengthEnvelope envelope;
    envelope.M   = v[0];
    envelope.p_t = v[1];
    envelope.p_c = v[2];
    envelope.n   = v[3];
    return envelope;
  }
} // namespace femxdem::coupling

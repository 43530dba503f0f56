// The RVE mode of femxdem-rve (apps/rve_element_test/main.cc, the driver):
// its parameter entries, the sample preparation, the element-test settings,
// the eq-27 envelope and the series writer (see rve_element_test.h).
#include "coupling/rve_element_test.h"

#include "coupling/dem_parameters.h"
#include "dem/conventions.h"
#include "dem/degradation_fits.h"
#include "dem/io/packing_text.h"
#include "dem/io/rve_state_hdf5.h"
#include "dem/io/write_atomically.h"
#include "fem/output_files.h"
#include "fem/parameter_table.h"

#include <deal.II/base/utilities.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

namespace femxdem::coupling
{
  using fem::ChoiceNames;
  using fem::declare_entries;
  using fem::parse_entries;

  using namespace dealii;

  namespace
  {
    /** The entries of a generated sample's gas (subsection Sample), with
     *  dem::GasParameters' defaults. */
    const auto gas_entries = [](auto &table, auto &gas) {
      table.count("Number of particles",
                  gas.n_particles,
                  Patterns::Integer(10),
                  "Spheres of a generated sample");
      table.count("Seed",
                  gas.seed,
                  Patterns::Integer(0),
                  "Random seed of a generated sample");
      table.number("Minimum diameter",
                   gas.min_diameter,
                   Patterns::Double(0.),
                   "Mass-uniform GSD, smallest d [m]");
      table.number("Maximum diameter",
                   gas.max_diameter,
                   Patterns::Double(0.),
                   "Mass-uniform GSD, largest d [m]");
      table.number("Initial solid fraction",
                   gas.solid_fraction,
                   Patterns::Double(0., 0.5),
                   "Solid fraction of the gas [-]");
    };

    /** Where femxdem-rve's sample comes from (Sample/Source). */
    enum class SampleSource
    {
      generate,
      hdf5,
      text
    };

    /** Subsection Sample of femxdem-rve: the sample's source and its
     *  preparation. The defaults are these members' and those of
     *  dem::GasParameters and dem::PreparationSettings. */
    struct SampleSettings
    {
      SampleSource             source = SampleSource::generate;
      std::string              input_file;
      dem::GasParameters       gas;
      double                   preparation_friction = 0.5;
      dem::PreparationSettings preparation;
      double                   target_void_ratio          = 0.;
      double                   void_ratio_tolerance       = 0.005;
      std::vector<double>      preparation_friction_range = {0., 1.};
      std::string              save_unbonded_sample;
      bool                     install_bonds = true;
      std::string              save_sample;
    };

    const auto sample_entries = [](auto &table, auto &s) {
      table.choice(
        "Source",
        s.source,
        ChoiceNames<SampleSource>{{SampleSource::generate, "generate"},
                                  {SampleSource::hdf5, "hdf5"},
                                  {SampleSource::text, "text"}},
        "generate: periodic gas + compaction + bonds; hdf5: a sample saved "
        "by femxdem-rve (used as is); text: a packing 'cell ...' + 'x y z r' "
        "lines, compacted and bonded like a generated one");
      table.text("Input file",
                 s.input_file,
                 Patterns::Anything(),
                 "Sample file for Source = hdf5|text");
      gas_entries(table, s.gas);
      table.number(
        "Preparation friction",
        s.preparation_friction,
        Patterns::Double(0.),
        "Friction during compaction (higher = looser; spec 4.3) [-]");
      table.number("Preparation pressure",
                   s.preparation.preparation_pressure,
                   Patterns::Double(0.),
                   "Isotropic compaction stress before bonding [Pa]",
                   "10000");
      table.number("Target void ratio",
                   s.target_void_ratio,
                   Patterns::Double(0.),
                   "If > 0: choose the preparation friction in "
                   "'Preparation friction range' "
                   "(regula falsi) so that e after K0 preconsolidation is "
                   "this value (paper: 0.945); 0 = use 'Preparation "
                   "friction'. Small RVEs may jump over it (then an error "
                   "names the closest e)");
      table.number("Void ratio tolerance",
                   s.void_ratio_tolerance,
                   Patterns::Double(0.),
                   "Tolerance of 'Target void ratio' [-]");
      table.numbers("Preparation friction range",
                    s.preparation_friction_range,
                    Patterns::List(Patterns::Double(0.), 2, 2, ","),
                    "Bracket [low, high] of the preparation friction "
                    "searched for 'Target void ratio' (e must be below the "
                    "target at low and above it at high) [-]");
      table.number("K0 vertical stress",
                   s.preparation.k0_vertical_stress,
                   Patterns::Double(0.),
                   "K0 preconsolidation after the isotropic compaction: "
                   "sigma_zz servo-controlled to this value with zero "
                   "lateral strain (paper 2.2.1: 12.5 kPa) [Pa]; 0 = skip",
                   "12500");
      table.text("Save unbonded sample",
                 s.save_unbonded_sample,
                 Patterns::Anything(),
                 "HDF5 file for the prepared sample before bond "
                 "installation, so that samples I and II can be bonded "
                 "from the same packing (empty: none)");
      table.flag("Install bonds",
                 s.install_bonds,
                 "Bond pairs with gap < g_c R_b after preparation");
      table.text("Save sample",
                 s.save_sample,
                 Patterns::Anything(),
                 "HDF5 file to save the prepared sample to (empty: none)");
    };

    /** Subsection Output of femxdem-rve; the defaults are these members'. */
    struct OutputSettings
    {
      std::string   directory        = "output";
      bool          test_mode        = false;
      std::uint64_t checkpoint_every = 0;
      bool          energy_balance   = false;
    };

    const auto output_entries = [](auto &table, auto &o) {
      table.text("Directory",
                 o.directory,
                 Patterns::Anything(),
                 "Output directory (created)");
      table.flag("Test mode", o.test_mode, "No timings in the screen output");
      table.count("Checkpoint every",
                  o.checkpoint_every,
                  Patterns::Integer(0),
                  "DEM steps between checkpoints of the element test "
                  "(in <Directory>/checkpoint; femxdem-rve --resume "
                  "continues from the newest, exactly as if never "
                  "stopped); 0 = none. Removed when the run ends");
      table.flag(
        "Energy balance",
        o.energy_balance,
        "Keep the energy balance of the element test (from its first step, "
        "after the preparation and the elastic probes) and write its terms to "
        "every series row [J]: boundary work, stored (contact and bond "
        "springs), kinetic, dissipated by sliding, rolling, twisting, local "
        "damping, bond breakage and FIRE, and the imbalance "
        "(docs/energy_balance.md). Off: the engine does none of that work");
    };

    const ChoiceNames<dem::ElementTest> &
    element_test_names()
    {
      using T                           = dem::ElementTest;
      static const ChoiceNames<T> names = {{T::isotropic, "isotropic"},
                                           {T::constant_stress_ratio, "csr"},
                                           {T::oedometric, "oedometric"},
                                           {T::conventional_triaxial, "ctt"},
                                           {T::true_triaxial, "ttt"}};
      return names;
    }

    /** The entries of subsection Element test, with
     *  dem::ElementTestSettings' defaults. */
    const auto element_test_entries = [](auto &table, auto &settings) {
      table.choice(
        "Type",
        settings.test,
        element_test_names(),
        "isotropic / csr / oedometric: stress increments to equilibrium; "
        "ctt: isotropic to sigma_3 then axial strain; ttt: constant p and b");
      table.numbers("Stress levels",
                    settings.stress_levels,
                    Patterns::List(Patterns::Double(0.)),
                    "sigma_1 levels of the incremental tests [Pa]");
      table.number("Unload fraction",
                   settings.unload_fraction,
                   Patterns::Double(0., 1.),
                   "isotropic/csr/oedometric: after each level unload to "
                   "this fraction of it and reload (0 = no cycles) [-]");
      table.numbers("Unload-reload strains",
                    settings.unload_reload_strains,
                    Patterns::List(Patterns::Double(0.)),
                    "ctt/ttt: axial strains of the shearing at which q is "
                    "unloaded to 'Unload fraction' (0.5 if 0) of its value "
                    "and reloaded, e.g. '0.01, 0.03' (empty: none)");
      table.number("Stress ratio",
                   settings.stress_ratio,
                   Patterns::Double(0., 1.),
                   "CSR = sigma_3/sigma_1 [-]");
      table.number("CSR strain rate",
                   settings.csr_axial_strain_rate,
                   Patterns::Double(0.),
                   "csr: 0 = each level reached by the stress servo (its "
                   "rate capped by Maximum strain rate); > 0 = each level "
                   "approached at this axial strain rate [1/s] with the "
                   "lateral stresses following Stress ratio times the axial "
                   "one, then equilibrated at the level (a CSR loaded at a "
                   "set rate)");
      table.number("Confining pressure",
                   settings.confining_pressure,
                   Patterns::Double(0.),
                   "sigma_3 of the CTT [Pa]");
      table.number("Mean stress",
                   settings.mean_stress,
                   Patterns::Double(0.),
                   "p of the TTT [Pa]");
      table.number("Intermediate coefficient",
                   settings.intermediate_coefficient,
                   Patterns::Double(0., 1.),
                   "b of the TTT [-]");
      table.number("Axial strain rate",
                   settings.axial_strain_rate,
                   Patterns::Double(0.),
                   "Shearing rate [1/s]");
      table.number("Final axial strain",
                   settings.final_axial_strain,
                   Patterns::Double(0.),
                   "End of shearing [-]");
      table.number("Maximum strain rate",
                   settings.max_strain_rate,
                   Patterns::Double(0.),
                   "Cap of servo strain rates [1/s]");
      table.number("Stress tolerance",
                   settings.stress_tolerance,
                   Patterns::Double(0.),
                   "Equilibrium: relative stress error [-]");
      table.number("Unbalanced force tolerance",
                   settings.unbalanced_tolerance,
                   Patterns::Double(0.),
                   "Equilibrium: unbalanced-force ratio [-]");
      table.count("Output interval",
                  settings.output_interval,
                  Patterns::Integer(1),
                  "DEM steps between series rows");
    };

    /**
     * A progress line at most every 10 s of wall time during the compactions
     * of a preparation (large samples take minutes to hours).
     */
    dem::PreparationProgress
    progress_reporter(std::ostream &log)
    {
      using clock = std::chrono::steady_clock;
      auto last   = std::make_shared<clock::time_point>(clock::now());
      return [&log, last](const std::string       &stage,
                          const std::uint64_t      steps,
                          const dem::Measurements &m) {
        const clock::time_point now = clock::now();
        if (now - *last < std::chrono::seconds(10))
          return;
        *last = now;
        log << "  preparing: " << stage << ", step " << steps
            << ": p = " << -m.stress.trace() / 3. << " Pa, e = " << m.void_ratio
            << ", Z = " << m.coordination_number
            << ", unbalanced force ratio = " << m.unbalanced_force_ratio
            << std::endl;
      };
    }
  } // namespace

  void
  declare_rve_mode_parameters(ParameterHandler &prm)
  {
    femxdem::coupling::declare_contact_parameters(prm);
    femxdem::coupling::declare_rve_numerics(prm);
    prm.enter_subsection("Sample");
    declare_entries<SampleSettings>(prm, sample_entries);
    prm.leave_subsection();

    prm.enter_subsection("Element test");
    declare_entries<dem::ElementTestSettings>(prm, element_test_entries);
    prm.declare_entry("Elastic probe strain",
                      "1e-5",
                      Patterns::Double(0., 1e-2),
                      "Amplitude of the unload-reload probes that measure K "
                      "and G of the prepared sample (plastic strains, "
                      "AMBIG-8) [-]");
    prm.leave_subsection();

    prm.enter_subsection("Degradation");
    prm.declare_entry("Strength envelope",
                      "",
                      Patterns::Anything(),
                      std::string(strength_envelope_documentation) +
                        ". If given, every series row also has eta_f(p) and "
                        "B_sigma = 2 B_0 / (1 + (eta/eta_f)^2) (eq. 26); "
                        "empty: those columns are left out");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    declare_entries<OutputSettings>(prm, output_entries);
    prm.leave_subsection();
  }

  void
  check_rve_mode_outputs_writable(ParameterHandler &prm)
  {
    OutputSettings output;
    prm.enter_subsection("Output");
    parse_entries(prm, output, output_entries);
    prm.leave_subsection();
    fem::ensure_writable_directory(output.directory, "Output/Directory");
    SampleSettings sample;
    prm.enter_subsection("Sample");
    parse_entries(prm, sample, sample_entries);
    prm.leave_subsection();
    for (const auto &[path, key] :
         {std::pair(sample.save_sample, "Sample/Save sample"),
          std::pair(sample.save_unbonded_sample,
                    "Sample/Save unbonded sample")})
      if (!path.empty())
        fem::ensure_writable_parent(path, key);
  }

  dem::PeriodicRve
  prepare_rve_mode_sample(ParameterHandler         &prm,
                          const dem::RveParameters &parameters,
                          std::ostream             &log,
                          const bool                report_progress)
  {
    prm.enter_subsection("Sample");
    SampleSettings sample;
    parse_entries(prm, sample, sample_entries);
    // The source's word, and the entries as written, go into the saved
    // samples' metadata.
    const std::string  source = prm.get("Source");
    const std::string &input  = sample.input_file;
    if (sample.source == SampleSource::hdf5)
      {
        AssertThrow(!input.empty(),
                    ExcMessage(
                      "Sample: 'Input file' is empty but Source = hdf5"));
        const dem::RveStateFileContents c = dem::read_rve_state_hdf5(input);
        dem::PeriodicRve                rve(parameters, c.state);
        std::size_t                     installed = 0;
        if (c.state.bonds.size() == 0 && sample.install_bonds)
          installed = rve.install_bonds();
        log << "sample: " << c.state.particles.size() << " particles from "
            << input << ", " << rve.state().bonds.n_intact << " intact bonds"
            << (installed > 0 ? " (installed now)" : "") << "\n";
        prm.leave_subsection();
        return rve;
      }
    dem::RveState state;
    if (sample.source == SampleSource::text)
      {
        AssertThrow(!input.empty(),
                    ExcMessage(
                      "Sample: 'Input file' is empty but Source = text"));
        const dem::Packing p = dem::read_packing_text(input);
        state = dem::make_rve_state(p.h, p.positions, p.radii, parameters);
      }
    else
      {
        state = dem::generate_periodic_gas(sample.gas, parameters);
      }
    dem::PreparationSettings &preparation = sample.preparation;
    if (report_progress)
      preparation.progress = progress_reporter(log);
    const double target_e = sample.target_void_ratio;
    // Always (also in Test mode): one line per preparation of the search.
    preparation.preparation_done =
      [&log, target_e](const double mu, const double e, const std::uint64_t n) {
        log << "  search: preparation friction " << mu << " -> e = " << e
            << " after " << n << " steps (target " << target_e << ")"
            << std::endl;
      };
    const double friction_low  = sample.preparation_friction_range[0];
    const double friction_high = sample.preparation_friction_range[1];
    AssertThrow(target_e <= 0. || friction_high > friction_low,
                ExcMessage("Sample: 'Preparation friction range' = " +
                           prm.get("Preparation friction range") +
                           " must be low, high with low < high"));
    const dem::PreparationResult prepared =
      target_e > 0. ?
        dem::prepare_sample_to_void_ratio(state,
                                          parameters,
                                          preparation,
                                          target_e,
                                          sample.void_ratio_tolerance,
                                          friction_low,
                                          friction_high) :
        dem::prepare_sample(state,
                            parameters,
                            preparation,
                            sample.preparation_friction);
    const auto to_text = [](const double x) {
      std::ostringstream s;
      s << x;
      return s.str();
    };
    AssertThrow(
      prepared.converged,
      ExcMessage(
        target_e > 0. ?
          "Sample: no preparation friction in [" +
            prm.get("Preparation friction range") +
            "] gave the target void ratio " + std::to_string(target_e) +
            " within " + std::to_string(prepared.iterations) +
            " preparations (closest e = " +
            std::to_string(prepared.void_ratio) + " with friction " +
            std::to_string(prepared.preparation_friction) + ")" :
          "Sample: preparation did not reach equilibrium within " +
            std::to_string(preparation.max_steps) + " steps: at the end p = " +
            to_text(-prepared.state.measurements.stress.trace() / 3.) +
            " Pa (Preparation pressure " + prm.get("Preparation pressure") +
            " Pa), unbalanced-force ratio " +
            to_text(prepared.state.measurements.unbalanced_force_ratio) +
            " (needs <= " + to_text(preparation.unbalanced_tolerance) +
            "); very low or very high pressures need more steps "
            "(spec 4.3)"));
    dem::PeriodicRve rve(parameters, prepared.state);
    const double     k0 = prepared.k0;
    log << "prepared with friction " << prepared.preparation_friction << " ("
        << prepared.iterations
        << " preparation(s)): e = " << prepared.void_ratio
        << ", K0 = sigma_xx/sigma_zz = " << k0 << "\n";
    // Recorded so that a FEM x DEM run with another value can say so.
    std::ostringstream scaling_text;
    scaling_text << std::setprecision(17) << parameters.density_scaling;
    const std::string  scaling       = scaling_text.str();
    const std::string &save_unbonded = sample.save_unbonded_sample;
    if (!save_unbonded.empty())
      {
        dem::write_rve_state_hdf5(save_unbonded,
                                  rve.state(),
                                  parameters.contact,
                                  {{"source", source},
                                   {"seed", prm.get("Seed")},
                                   {"K0", std::to_string(k0)},
                                   {"density_scaling", scaling}});
        log << "unbonded sample saved to " << save_unbonded << "\n";
      }
    std::size_t bonds = 0;
    if (sample.install_bonds)
      bonds = rve.install_bonds();
    log << "sample: " << rve.state().particles.size()
        << " particles, e = " << rve.measurements().void_ratio
        << ", Z = " << rve.measurements().coordination_number << ", " << bonds
        << " bonds after " << prepared.steps << " preparation steps\n";
    const std::string &save = sample.save_sample;
    if (!save.empty())
      {
        // The friction the sample was prepared with: the entry as written,
        // or the one the target void ratio search chose.
        std::ostringstream chosen;
        chosen << std::setprecision(17) << prepared.preparation_friction;
        const std::string preparation_friction =
          target_e > 0. ? chosen.str() : prm.get("Preparation friction");
        std::ostringstream seed;
        seed << prm.get("Seed");
        dem::write_rve_state_hdf5(
          save,
          rve.state(),
          parameters.contact,
          {{"source", source},
           {"seed", seed.str()},
           {"preparation_pressure", prm.get("Preparation pressure")},
           {"preparation_friction", preparation_friction},
           {"K0", std::to_string(k0)},
           {"density_scaling", scaling}});
        log << "sample saved to " << save << "\n";
      }
    prm.leave_subsection();
    return rve;
  }

  /** The eq. 27 envelope of subsection Degradation, if one is given. */
  std::optional<dem::StrengthEnvelope>
  parse_strength_envelope(ParameterHandler &prm)
  {
    prm.enter_subsection("Degradation");
    const std::string text = prm.get("Strength envelope");
    prm.leave_subsection();
    if (Utilities::trim(text).empty())
      return std::nullopt;
    return parse_strength_envelope(text, "Degradation");
  }

  dem::ElementTestSettings
  parse_element_test_settings(ParameterHandler &prm)
  {
    dem::ElementTestSettings settings;
    prm.enter_subsection("Element test");
    parse_entries(prm, settings, element_test_entries);
    prm.leave_subsection();
    return settings;
  }

  namespace
  {
    /** The columns of a series (fem/tsv_series.h), with eta_f and B_sigma
     *  when there is an @p envelope and the energies when @p energy is
     *  tracked. */
    std::vector<fem::SeriesColumn>
    series_columns(const bool envelope, const bool energy)
    {
      std::vector<fem::SeriesColumn> c = {{"stage", "-"},
                                          {"step", "-"},
                                          {"time", "s"},
                                          {"epsilon_1", "-"},
                                          {"epsilon_2", "-"},
                                          {"epsilon_3", "-"},
                                          {"epsilon_v", "-"},
                                          {"epsilon_s", "-"},
                                          {"sigma_1", "Pa"},
                                          {"sigma_2", "Pa"},
                                          {"sigma_3", "Pa"},
                                          {"p", "Pa"},
                                          {"q", "Pa"},
                                          {"void_ratio", "-"},
                                          {"B_N", "-"},
                                          {"B_0", "-"},
                                          {"coordination_number", "-"},
                                          {"intact_bonds", "-"},
                                          {"broken_bonds", "-"},
                                          {"inertial_number", "-"},
                                          {"unbalanced_force_ratio", "-"},
                                          {"epsilon_v_p", "-"},
                                          {"epsilon_s_p", "-"},
                                          {"epsilon_d_p", "-"},
                                          {"B_0_axial", "-"}};
      if (envelope)
        c.insert(c.end(), {{"eta_f", "-"}, {"B_sigma", "-"}});
      if (energy)
        for (const char *name : {"boundary_work",
                                 "stored_energy",
                                 "kinetic_energy",
                                 "dissipated_sliding",
                                 "dissipated_rolling",
                                 "dissipated_twisting",
                                 "dissipated_damping",
                                 "dissipated_bond_breakage",
                                 "dissipated_fire",
                                 "energy_imbalance"})
          c.push_back({name, "J"});
      return c;
    }
  } // namespace

  RveSeriesWriter::RveSeriesWriter(
    const std::string                          &file,
    const dem::PeriodicRve                     &start,
    const dem::ElasticModuli                   &moduli,
    const std::optional<dem::StrengthEnvelope> &envelope)
    : out(file)
    , strain0(start.state().cell.strain)
    , stress0_tensor(start.measurements().stress)
    , stress0(dem::to_soil_stress(start.measurements().stress))
    , moduli(moduli)
    , envelope(envelope)
  {
    columns =
      series_columns(envelope.has_value(), start.parameters().track_energy);
    std::ostream &out = this->out.stream();
    out
      << "# femxdem-rve series: compression positive; strains from the start of the test,\n"
         "# epsilon_1 = axial (z), epsilon_2 = x, epsilon_3 = y; sigma_1 >= sigma_2 >= sigma_3\n"
      << "# plastic strains: eps_v^p = eps_v - (p - p0)/K, eps_s^p = eps_s - (q - q0)/(3G),\n"
      << "# eps_d^p = sqrt(eps_v^p^2 + eps_s^p^2); unload-reload probe moduli K = "
      << moduli.bulk << " Pa, G = " << moduli.shear << " Pa; p0 = " << stress0.p
      << " Pa, q0 = " << stress0.q << " Pa\n"
      << "# B_0 = tr sigma^(d) / tr sigma (eq. 25, AMBIG-7); B_0_axial the same "
         "of the zz (axial) components\n";
    if (envelope)
      out << "# eq. 27 envelope M = " << envelope->M
          << ", p_t = " << envelope->p_t << " Pa, p_c = " << envelope->p_c
          << " Pa, n = " << envelope->n << "\n";
    if (start.parameters().track_energy)
      out << "# energies from the first step of the test (the stored "
             "and kinetic ones as they are; the others from 0); nan "
             "before it\n";
    out << fem::series_header(columns) << "\n";
  }

  void
  RveSeriesWriter::write(const int stage, const dem::PeriodicRve &rve)
  {
    // The row is formatted first and written at once, so that errno is
    // the write's when it fails (the arithmetic may set it too).
    if (columns.empty()) // a resumed series
      columns =
        series_columns(envelope.has_value(), rve.parameters().track_energy);
    fem::SeriesRow           row(columns, 8);
    const dem::Measurements &m      = rve.measurements();
    const Eigen::Matrix3d    eps    = rve.state().cell.strain - strain0;
    const dem::SoilStress    s      = dem::to_soil_stress(m.stress);
    const dem::SoilStrain    strain = dem::to_soil_strain(eps);
    row << stage << rve.state().step << rve.state().time << -eps(2, 2)
        << -eps(0, 0) << -eps(1, 1) << strain.volumetric << strain.shear
        << s.principal[0] << s.principal[1] << s.principal[2] << s.p << s.q
        << m.void_ratio << m.bond_degradation_number
        << m.bond_degradation_stress << m.coordination_number
        << m.n_intact_bonds << m.n_broken_bonds << m.inertial_number
        << m.unbalanced_force_ratio;
    const dem::PlasticStrains plastic =
      dem::plastic_strains(eps, m.stress, stress0, moduli);
    row << plastic.volumetric << plastic.shear << plastic.equivalent
        << dem::axial_bond_degradation_stress(m);
    if (envelope)
      {
        // nan where eta_f or B_sigma is undefined (p <= 0, B_0 outside
        // [0, 1]: dem/degradation_fits.h).
        const double nan = std::numeric_limits<double>::quiet_NaN();
        row
          << (s.p > 0. ? envelope->failure_stress_ratio(s.p) : nan)
          << dem::stress_path_independent_degradation(m.bond_degradation_stress,
                                                      s.p,
                                                      s.q,
                                                      *envelope);
      }
    if (rve.parameters().track_energy)
      {
        // Before the first tracked step (row 0) the balance has no
        // origin yet: nan, not zeros that would read as energies.
        const dem::EnergyAccounts &e = rve.state().energy;
        const double nan             = std::numeric_limits<double>::quiet_NaN();
        if (!e.started)
          for (int c = 0; c < 10; ++c)
            row << nan;
        else
          for (const double v : {e.boundary_work,
                                 e.elastic,
                                 e.kinetic,
                                 e.sliding,
                                 e.rolling,
                                 e.twisting,
                                 e.damping,
                                 e.breakage,
                                 e.fire,
                                 e.imbalance()})
            row << v;
      }
    // A full disk shows when the stream's buffer is written: stop then,
    // not after the whole test.
    errno = 0;
    out.stream() << row.str() << '\n';
    out.check();
  }

  RveSeriesWriter::RveSeriesWriter(
    const std::string                          &file,
    const Eigen::Matrix3d                      &strain0,
    const Eigen::Matrix3d                      &start_stress,
    const dem::ElasticModuli                   &moduli,
    const std::optional<dem::StrengthEnvelope> &envelope,
    const std::string                          &written)
    : out(file)
    , strain0(strain0)
    , stress0_tensor(start_stress)
    , stress0(dem::to_soil_stress(start_stress))
    , moduli(moduli)
    , envelope(envelope)
  {
    errno = 0;
    out.stream() << written;
    out.check();
  }

  std::string
  RveSeriesWriter::text_so_far()
  {
    out.flush();
    std::ifstream      in(out.partial_path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  namespace
  {
    /** Exact text of a double (hexadecimal, strtod reads it back). */
    std::string
    exact(const double v)
    {
      char buffer[64];
      std::snprintf(buffer, sizeof(buffer), "%a", v);
      return buffer;
    }

    std::string
    exact(const Eigen::Matrix3d &m)
    {
      std::string out;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          out += (out.empty() ? "" : " ") + exact(m(i, j));
      return out;
    }

    double
    exact_double(const std::string &text, const std::string &what)
    {
      char        *end = nullptr;
      const double v   = std::strtod(text.c_str(), &end);
      AssertThrow(end != text.c_str() && *end == '\0',
                  ExcMessage("checkpoint entry '" + what + "' = '" + text +
                             "' is not a number"));
      return v;
    }

    Eigen::Matrix3d
    exact_matrix(const std::string &text, const std::string &what)
    {
      std::istringstream words(text);
      Eigen::Matrix3d    m;
      std::string        w;
      for (int k = 0; k < 9; ++k)
        {
          AssertThrow(static_cast<bool>(words >> w),
                      ExcMessage("checkpoint entry '" + what +
                                 "' has fewer than 9 numbers"));
          m(k / 3, k % 3) = exact_double(w, what);
        }
      return m;
    }

    std::string
    checkpoint_file(const std::string  &directory,
                    const std::uint64_t number,
                    const char         *kind)
    {
      return directory + "/" + kind + "_" + std::to_string(number) +
             (std::string(kind) == "rve" ? ".h5" : ".tsv");
    }
  } // namespace

  void
  write_rve_mode_checkpoint(const std::string       &directory,
                            const dem::PeriodicRve  &rve,
                            const RveModeCheckpoint &c)
  {
    namespace fs = std::filesystem;
    fem::make_output_directory(directory,
                               "Output/Directory (its checkpoint folder)");
    dem::write_file_atomically(checkpoint_file(directory, c.number, "series"),
                               c.series_text);
    const dem::StageProgress          &p = c.progress;
    std::map<std::string, std::string> meta{
      {"femxdem-rve checkpoint", "1"},
      {"number", std::to_string(c.number)},
      {"stage", std::to_string(c.stage)},
      {"stage strain0", exact(p.strain0)},
      {"stage q0", exact(p.q0)},
      {"stage stress0", exact(p.stress0)},
      {"stage steps", std::to_string(p.steps)},
      {"stage since output", std::to_string(p.since_output)},
      {"strain origin", exact(c.strain_origin)},
      {"series strain0", exact(c.series_strain0)},
      {"series stress0", exact(c.series_stress0)},
      {"bulk modulus", exact(c.moduli.bulk)},
      {"shear modulus", exact(c.moduli.shear)},
      {"series bytes", std::to_string(c.series_text.size())},
      {"parameters", c.parameters},
      {"program", c.program}};
    dem::write_rve_state_hdf5(checkpoint_file(directory, c.number, "rve"),
                              rve.state(),
                              rve.parameters().contact,
                              meta);
    // The new checkpoint is complete: the older ones go.
    for (const auto &entry : fs::directory_iterator(directory))
      {
        const std::string name = entry.path().filename().string();
        const std::string mine = "_" + std::to_string(c.number) + ".";
        if ((name.rfind("rve_", 0) == 0 || name.rfind("series_", 0) == 0) &&
            name.find(mine) == std::string::npos)
          fs::remove(entry.path());
      }
  }

  std::pair<RveModeCheckpoint, dem::RveStateFileContents>
  read_rve_mode_checkpoint(const std::string &directory)
  {
    namespace fs = std::filesystem;
    AssertThrow(fs::is_directory(directory),
                ExcMessage("--resume: no checkpoint folder '" + directory +
                           "' (the run wrote none: set Output/Checkpoint "
                           "every > 0)"));
    // The newest complete one: the highest number with its RVE file.
    std::uint64_t newest = 0;
    for (const auto &entry : fs::directory_iterator(directory))
      {
        const std::string name = entry.path().filename().string();
        if (name.rfind("rve_", 0) == 0 && entry.path().extension() == ".h5")
          {
            const std::string digits = name.substr(4, name.size() - 7);
            if (!digits.empty() &&
                digits.find_first_not_of("0123456789") == std::string::npos)
              newest = std::max<std::uint64_t>(newest, std::stoull(digits));
          }
      }
    AssertThrow(newest > 0,
                ExcMessage("--resume: no checkpoint in '" + directory + "'"));
    const std::string rve_file = checkpoint_file(directory, newest, "rve");
    dem::RveStateFileContents contents = dem::read_rve_state_hdf5(rve_file);
    const auto get = [&](const std::string &key) -> const std::string & {
      const auto it = contents.metadata.find(key);
      AssertThrow(it != contents.metadata.end(),
                  ExcMessage("checkpoint '" + rve_file + "' has no entry '" +
                             key + "' (not a femxdem-rve checkpoint?)"));
      return it->second;
    };
    get("femxdem-rve checkpoint");
    RveModeCheckpoint c;
    c.number           = std::stoull(get("number"));
    c.stage            = std::stoull(get("stage"));
    c.progress.started = true;
    c.progress.strain0 = exact_matrix(get("stage strain0"), "stage strain0");
    c.progress.q0      = exact_double(get("stage q0"), "stage q0");
    c.progress.stress0 = exact_double(get("stage stress0"), "stage stress0");
    c.progress.steps   = std::stoull(get("stage steps"));
    c.progress.since_output = std::stoull(get("stage since output"));
    c.strain_origin  = exact_matrix(get("strain origin"), "strain origin");
    c.series_strain0 = exact_matrix(get("series strain0"), "series strain0");
    c.series_stress0 = exact_matrix(get("series stress0"), "series stress0");
    c.moduli.bulk    = exact_double(get("bulk modulus"), "bulk modulus");
    c.moduli.shear   = exact_double(get("shear modulus"), "shear modulus");
    c.parameters     = get("parameters");
    c.program        = get("program");
    const std::string  series = checkpoint_file(directory, newest, "series");
    std::ifstream      in(series, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    c.series_text = text.str();
    AssertThrow(in &&
                  std::to_string(c.series_text.size()) == get("series bytes"),
                ExcMessage("checkpoint series '" + series +
                           "' is missing or "
                           "has " +
                           std::to_string(c.series_text.size()) +
                           " bytes, not the " + get("series bytes") +
                           " its checkpoint recorded"));
    return {c, contents};
  }

  void
  RveSeriesWriter::close()
  {
    out.commit();
  }

  void
  run_rve_element_test(ParameterHandler        &prm,
                       dem::RveParameters       parameters,
                       const RveModeRunOptions &options,
                       std::ostream            &log)
  {
    OutputSettings output;
    prm.enter_subsection("Output");
    parse_entries(prm, output, output_entries);
    prm.leave_subsection();
    const std::string             &directory        = output.directory;
    const bool                     test_mode        = output.test_mode;
    const bool                     energy_balance   = output.energy_balance;
    const std::uint64_t            checkpoint_every = output.checkpoint_every;
    const dem::ElementTestSettings settings = parse_element_test_settings(prm);
    const std::vector<dem::LoadingStage> stages =
      dem::make_element_test(settings);

    const std::optional<dem::StrengthEnvelope> envelope =
      parse_strength_envelope(prm);
    // The parameters a checkpoint is bound to (a resume with others is
    // refused): every entry as read, in deal.II's canonical listing.
    std::ostringstream listing;
    prm.print_parameters(listing, ParameterHandler::ShortPRM);
    const std::string checkpoint_directory = directory + "/checkpoint";
    std::optional<std::pair<RveModeCheckpoint, dem::RveStateFileContents>>
      resumed;
    if (options.resume)
      {
        resumed = read_rve_mode_checkpoint(checkpoint_directory);
        AssertThrow(resumed->first.parameters == listing.str(),
                    ExcMessage(
                      "--resume: the parameters of '" + options.parameter_file +
                      "' differ from those of the run that wrote "
                      "the checkpoint in '" +
                      checkpoint_directory + "' (resume with the same file)"));
        AssertThrow(resumed->first.program == options.program,
                    ExcMessage("--resume: the checkpoint in '" +
                               checkpoint_directory + "' was written by '" +
                               resumed->first.program + "', not by this '" +
                               options.program +
                               "' (another build need not continue exactly; "
                               "resume with the binary that wrote it)"));
        AssertThrow(resumed->first.stage < stages.size(),
                    ExcMessage("--resume: the checkpoint's stage is beyond "
                               "this test's stages"));
      }
    // The input is accepted: an earlier run's series in the folder must not
    // pass for this run's result if this one fails. It is kept aside.
    if (!options.resume)
      {
        // A fresh run: checkpoints of an earlier run are no longer valid.
        std::filesystem::remove_all(checkpoint_directory);
        namespace fs         = std::filesystem;
        const fs::path older = fs::path(directory) / "series.tsv";
        if (fs::exists(older))
          {
            fs::rename(older, fs::path(directory) / "series.previous.tsv");
            log << "moved the earlier " << older.string()
                << " to series.previous.tsv\n";
          }
      }
    const auto start = std::chrono::steady_clock::now();
    if (resumed)
      {
        parameters.track_energy = energy_balance;
        // The contact parameters come from the .prm, which is the one the
        // checkpoint was written with (its listing was compared above).
      }
    dem::PeriodicRve rve =
      resumed ? dem::PeriodicRve(parameters, resumed->second.state) :
                prepare_rve_mode_sample(prm, parameters, log, !test_mode);
    // The checkpoint's time step, not one recomputed from its pair list
    // (dem::PeriodicRve::continue_state).
    if (resumed)
      rve.continue_state(resumed->second.state);
    dem::ElasticModuli moduli;
    if (resumed)
      moduli = resumed->first.moduli;
    else
      {
        prm.enter_subsection("Element test");
        const double probe_strain = prm.get_double("Elastic probe strain");
        prm.leave_subsection();
        moduli = dem::probe_elastic_moduli(rve, probe_strain);
        log << "elastic moduli (unload-reload probes of " << probe_strain
            << "): K = " << moduli.bulk << " Pa, G = " << moduli.shear
            << " Pa\n";
        if (energy_balance)
          rve.set_energy_tracking(true);
      }
    std::optional<RveSeriesWriter> series;
    if (resumed)
      series.emplace(directory + "/series.tsv",
                     resumed->first.series_strain0,
                     resumed->first.series_stress0,
                     moduli,
                     envelope,
                     resumed->first.series_text);
    else
      {
        series.emplace(directory + "/series.tsv", rve, moduli, envelope);
        series->write(0, rve);
      }
    Eigen::Matrix3d strain_origin =
      resumed ? resumed->first.strain_origin : rve.state().cell.strain;
    const std::size_t first_stage         = resumed ? resumed->first.stage : 0;
    std::uint64_t     checkpoints_written = resumed ? resumed->first.number : 0;
    if (resumed)
      log << "resumed from checkpoint " << checkpoints_written << " in stage "
          << first_stage + 1 << " after " << resumed->first.progress.steps
          << " of its steps (step " << rve.state().step << ")\n";
    for (std::size_t k = first_stage; k < stages.size(); ++k)
      {
        const int             stage_number = static_cast<int>(k + 1);
        dem::StageCheckpoints checkpoints;
        checkpoints.interval = checkpoint_every;
        if (resumed && k == first_stage)
          checkpoints.progress = resumed->first.progress;
        checkpoints.save = [&](const dem::StageProgress &progress) {
          RveModeCheckpoint c;
          c.number         = ++checkpoints_written;
          c.stage          = k;
          c.progress       = progress;
          c.strain_origin  = strain_origin;
          c.series_strain0 = series->strain_origin();
          c.series_stress0 = series->start_stress();
          c.moduli         = moduli;
          c.series_text    = series->text_so_far();
          c.parameters     = listing.str();
          c.program        = options.program;
          write_rve_mode_checkpoint(checkpoint_directory, rve, c);
          if (!test_mode)
            log << "  checkpoint " << c.number << ": stage " << stage_number
                << ", step " << rve.state().step << "\n";
          if (options.stop_after_checkpoint > 0 &&
              c.number >= options.stop_after_checkpoint)
            {
              log << "stopped after checkpoint " << c.number
                  << " (--stop-after-checkpoint); continue with "
                     "--resume\n";
              log.flush();
              std::_Exit(stopped_after_checkpoint);
            }
        };
        const dem::StageResult r = dem::run_stage(
          rve,
          stages[k],
          [&](const dem::PeriodicRve &v) { series->write(stage_number, v); },
          &strain_origin,
          &checkpoints);
        const dem::SoilStress s =
          dem::to_soil_stress(rve.measurements().stress);
        log << "stage " << stage_number << " (" << stages[k].name
            << "): " << dem::to_string(r.end) << " after " << r.steps
            << " steps; p = " << s.p << " Pa, q = " << s.q
            << " Pa, e = " << rve.measurements().void_ratio
            << ", B_N = " << rve.measurements().bond_degradation_number << "\n";
        AssertThrow(r.converged,
                    ExcMessage("stage '" + stages[k].name +
                               "' ended by its step budget of " +
                               std::to_string(stages[k].max_steps) + " steps"));
      }
    series->close();
    std::filesystem::remove_all(checkpoint_directory);
    log << "wrote " << directory << "/series.tsv";
    if (!test_mode)
      log << " ("
          << std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                           start)
               .count()
          << " s)";
    log << "\n";
  }
} // namespace femxdem::coupling

// femxdem-rve: standalone RVE mode. One .prm file describes the contact
// model, the sample (generated or loaded) and one element test of the paper
// (isotropic, CSR, 1D, CTT, TTT); the run writes a time series with named
// columns and units, and optionally saves the prepared sample as HDF5.
//
//   femxdem-rve case.prm
//   femxdem-rve --print-parameters all.prm
#include "apps/command_line.h"
#include "apps/error_message.h"
#include "apps/output_directory.h"
#include "apps/parameter_file.h"
#include "apps/parameter_listing.h"
#include <deal.II/base/parameter_handler.h>

#include "coupling/dem_parameters.h"
#include "dem/conventions.h"
#include "dem/degradation_fits.h"
#include "dem/elastic_probe.h"
#include "dem/element_tests.h"
#include "dem/io/packing_text.h"
#include "dem/io/rve_state_hdf5.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <sys/stat.h>

using namespace dealii;
namespace dem = femxdem::dem;

namespace
{
  void
  declare_parameters(ParameterHandler &prm)
  {
    femxdem::coupling::declare_contact_parameters(prm);
    femxdem::coupling::declare_rve_numerics(prm);
    prm.enter_subsection("Sample");
    prm.declare_entry(
      "Source",
      "generate",
      Patterns::Selection("generate|hdf5|text"),
      "generate: periodic gas + compaction + bonds; hdf5: a sample saved "
      "by femxdem-rve (used as is); text: a packing 'cell ...' + 'x y z r' "
      "lines, compacted and bonded like a generated one");
    prm.declare_entry("Input file",
                      "",
                      Patterns::Anything(),
                      "Sample file for Source = hdf5|text");
    prm.declare_entry("Number of particles",
                      "400",
                      Patterns::Integer(10),
                      "Spheres of a generated sample");
    prm.declare_entry("Seed",
                      "1",
                      Patterns::Integer(0),
                      "Random seed of a generated sample");
    prm.declare_entry("Minimum diameter",
                      "15e-6",
                      Patterns::Double(0.),
                      "Mass-uniform GSD, smallest d [m]");
    prm.declare_entry("Maximum diameter",
                      "25e-6",
                      Patterns::Double(0.),
                      "Mass-uniform GSD, largest d [m]");
    prm.declare_entry("Initial solid fraction",
                      "0.2",
                      Patterns::Double(0., 0.5),
                      "Solid fraction of the gas [-]");
    prm.declare_entry(
      "Preparation friction",
      "0.5",
      Patterns::Double(0.),
      "Friction during compaction (higher = looser; spec 4.3) [-]");
    prm.declare_entry("Preparation pressure",
                      "10000",
                      Patterns::Double(0.),
                      "Isotropic compaction stress before bonding [Pa]");
    prm.declare_entry("Target void ratio",
                      "0",
                      Patterns::Double(0.),
                      "If > 0: choose the preparation friction in "
                      "'Preparation friction range' "
                      "(regula falsi) so that e after K0 preconsolidation is "
                      "this value (paper: 0.945); 0 = use 'Preparation "
                      "friction'. Small RVEs may jump over it (then an error "
                      "names the closest e)");
    prm.declare_entry("Void ratio tolerance",
                      "0.005",
                      Patterns::Double(0.),
                      "Tolerance of 'Target void ratio' [-]");
    prm.declare_entry("Preparation friction range",
                      "0, 1",
                      Patterns::List(Patterns::Double(0.), 2, 2, ","),
                      "Bracket [low, high] of the preparation friction "
                      "searched for 'Target void ratio' (e must be below the "
                      "target at low and above it at high) [-]");
    prm.declare_entry("K0 vertical stress",
                      "12500",
                      Patterns::Double(0.),
                      "K0 preconsolidation after the isotropic compaction: "
                      "sigma_zz servo-controlled to this value with zero "
                      "lateral strain (paper 2.2.1: 12.5 kPa) [Pa]; 0 = skip");
    prm.declare_entry("Save unbonded sample",
                      "",
                      Patterns::Anything(),
                      "HDF5 file for the prepared sample before bond "
                      "installation, so that samples I and II can be bonded "
                      "from the same packing (empty: none)");
    prm.declare_entry("Install bonds",
                      "true",
                      Patterns::Bool(),
                      "Bond pairs with gap < g_c R_b after preparation");
    prm.declare_entry("Save sample",
                      "",
                      Patterns::Anything(),
                      "HDF5 file to save the prepared sample to (empty: none)");
    prm.leave_subsection();

    prm.enter_subsection("Element test");
    prm.declare_entry(
      "Type",
      "ctt",
      Patterns::Selection("isotropic|csr|oedometric|ctt|ttt"),
      "isotropic / csr / oedometric: stress increments to equilibrium; "
      "ctt: isotropic to sigma_3 then axial strain; ttt: constant p and b");
    prm.declare_entry("Stress levels",
                      "25e3, 50e3, 100e3, 200e3",
                      Patterns::List(Patterns::Double(0.)),
                      "sigma_1 levels of the incremental tests [Pa]");
    prm.declare_entry("Unload fraction",
                      "0",
                      Patterns::Double(0., 1.),
                      "isotropic/csr/oedometric: after each level unload to "
                      "this fraction of it and reload (0 = no cycles) [-]");
    prm.declare_entry("Unload-reload strains",
                      "",
                      Patterns::List(Patterns::Double(0.)),
                      "ctt/ttt: axial strains of the shearing at which q is "
                      "unloaded to 'Unload fraction' (0.5 if 0) of its value "
                      "and reloaded, e.g. '0.01, 0.03' (empty: none)");
    prm.declare_entry("Stress ratio",
                      "0.4",
                      Patterns::Double(0., 1.),
                      "CSR = sigma_3/sigma_1 [-]");
    prm.declare_entry("Confining pressure",
                      "50e3",
                      Patterns::Double(0.),
                      "sigma_3 of the CTT [Pa]");
    prm.declare_entry("Mean stress",
                      "50e3",
                      Patterns::Double(0.),
                      "p of the TTT [Pa]");
    prm.declare_entry("Intermediate coefficient",
                      "0.5",
                      Patterns::Double(0., 1.),
                      "b of the TTT [-]");
    prm.declare_entry("Axial strain rate",
                      "20",
                      Patterns::Double(0.),
                      "Shearing rate [1/s]");
    prm.declare_entry("Final axial strain",
                      "0.1",
                      Patterns::Double(0.),
                      "End of shearing [-]");
    prm.declare_entry("Maximum strain rate",
                      "200",
                      Patterns::Double(0.),
                      "Cap of servo strain rates [1/s]");
    prm.declare_entry("Stress tolerance",
                      "0.01",
                      Patterns::Double(0.),
                      "Equilibrium: relative stress error [-]");
    prm.declare_entry("Unbalanced force tolerance",
                      "1e-4",
                      Patterns::Double(0.),
                      "Equilibrium: unbalanced-force ratio [-]");
    prm.declare_entry("Elastic probe strain",
                      "1e-5",
                      Patterns::Double(0., 1e-2),
                      "Amplitude of the unload-reload probes that measure K "
                      "and G of the prepared sample (plastic strains, "
                      "AMBIG-8) [-]");
    prm.declare_entry("Output interval",
                      "2000",
                      Patterns::Integer(1),
                      "DEM steps between series rows");
    prm.leave_subsection();

    prm.enter_subsection("Degradation");
    prm.declare_entry(
      "Strength envelope",
      "",
      Patterns::Anything(),
      "M, p_t, p_c, n of eq. 27 (e.g. fitted by femxdem-rve-analyze to the "
      "CTT peaks of a campaign). If given, every series row also has "
      "eta_f(p) and B_sigma = 2 B_0 / (1 + (eta/eta_f)^2) (eq. 26); empty: "
      "those columns are left out");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    prm.declare_entry("Directory",
                      "output",
                      Patterns::Anything(),
                      "Output directory (created)");
    prm.declare_entry("Test mode",
                      "false",
                      Patterns::Bool(),
                      "No timings in the screen output");
    prm.declare_entry(
      "Energy balance",
      "false",
      Patterns::Bool(),
      "Keep the energy balance of the element test (from its first step, "
      "after the preparation and the elastic probes) and write its terms to "
      "every series row [J]: boundary work, stored (contact and bond "
      "springs), kinetic, dissipated by sliding, rolling, twisting, local "
      "damping, bond breakage and FIRE, and the imbalance "
      "(docs/energy_balance.md). Off: the engine does none of that work");
    prm.leave_subsection();
  }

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

  dem::PeriodicRve
  prepare_sample(ParameterHandler         &prm,
                 const dem::RveParameters &parameters,
                 std::ostream             &log,
                 const bool                report_progress)
  {
    prm.enter_subsection("Sample");
    const std::string source = prm.get("Source");
    const std::string input  = prm.get("Input file");
    if (source == "hdf5")
      {
        AssertThrow(!input.empty(),
                    ExcMessage(
                      "Sample: 'Input file' is empty but Source = hdf5"));
        const dem::RveStateFileContents c = dem::read_rve_state_hdf5(input);
        dem::PeriodicRve                rve(parameters, c.state);
        std::size_t                     installed = 0;
        if (c.state.bonds.size() == 0 && prm.get_bool("Install bonds"))
          installed = rve.install_bonds();
        log << "sample: " << c.state.particles.size() << " particles from "
            << input << ", " << rve.state().bonds.n_intact << " intact bonds"
            << (installed > 0 ? " (installed now)" : "") << "\n";
        prm.leave_subsection();
        return rve;
      }
    dem::RveState state;
    if (source == "text")
      {
        AssertThrow(!input.empty(),
                    ExcMessage(
                      "Sample: 'Input file' is empty but Source = text"));
        const dem::Packing p = dem::read_packing_text(input);
        state = dem::make_rve_state(p.h, p.positions, p.radii, parameters);
      }
    else
      {
        dem::GasParameters gas;
        gas.n_particles    = prm.get_integer("Number of particles");
        gas.seed           = prm.get_integer("Seed");
        gas.min_diameter   = prm.get_double("Minimum diameter");
        gas.max_diameter   = prm.get_double("Maximum diameter");
        gas.solid_fraction = prm.get_double("Initial solid fraction");
        state              = dem::generate_periodic_gas(gas, parameters);
      }
    dem::PreparationSettings preparation;
    preparation.preparation_pressure = prm.get_double("Preparation pressure");
    preparation.k0_vertical_stress   = prm.get_double("K0 vertical stress");
    if (report_progress)
      preparation.progress = progress_reporter(log);
    const double target_e = prm.get_double("Target void ratio");
    // Always (also in Test mode): one line per preparation of the search.
    preparation.preparation_done =
      [&log, target_e](const double mu, const double e, const std::uint64_t n) {
        log << "  search: preparation friction " << mu << " -> e = " << e
            << " after " << n << " steps (target " << target_e << ")"
            << std::endl;
      };
    const std::vector<std::string> range =
      Utilities::split_string_list(prm.get("Preparation friction range"));
    const double friction_low  = Utilities::string_to_double(range[0]);
    const double friction_high = Utilities::string_to_double(range[1]);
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
                                          prm.get_double(
                                            "Void ratio tolerance"),
                                          friction_low,
                                          friction_high) :
        dem::prepare_sample(state,
                            parameters,
                            preparation,
                            prm.get_double("Preparation friction"));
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
    const std::string scaling       = scaling_text.str();
    const std::string save_unbonded = prm.get("Save unbonded sample");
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
    if (prm.get_bool("Install bonds"))
      bonds = rve.install_bonds();
    log << "sample: " << rve.state().particles.size()
        << " particles, e = " << rve.measurements().void_ratio
        << ", Z = " << rve.measurements().coordination_number << ", " << bonds
        << " bonds after " << prepared.steps << " preparation steps\n";
    const std::string save = prm.get("Save sample");
    if (!save.empty())
      {
        std::ostringstream seed;
        seed << prm.get("Seed");
        dem::write_rve_state_hdf5(
          save,
          rve.state(),
          parameters.contact,
          {{"source", source},
           {"seed", seed.str()},
           {"preparation_pressure", prm.get("Preparation pressure")},
           {"preparation_friction", prm.get("Preparation friction")},
           {"K0", std::to_string(k0)},
           {"density_scaling", scaling}});
        log << "sample saved to " << save << "\n";
      }
    prm.leave_subsection();
    return rve;
  }

  /** Series writer: soil-mechanics columns at the output edge. */
  class Series
  {
  public:
    /** Strains and plastic parts are measured from the state of @p start;
     *  elastic strains from @p moduli (dem/elastic_probe.h, AMBIG-8). */
    Series(const std::string                          &file,
           const dem::PeriodicRve                     &start,
           const dem::ElasticModuli                   &moduli,
           const std::optional<dem::StrengthEnvelope> &envelope)
      : file(file)
      , out(file + ".part")
      , strain0(start.state().cell.strain)
      , stress0(dem::to_soil_stress(start.measurements().stress))
      , moduli(moduli)
      , envelope(envelope)
    {
      AssertThrow(out, ExcMessage("cannot write '" + file + ".part'"));
      const char *columns[] = {"stage (-)",
                               "step (-)",
                               "time (s)",
                               "epsilon_1 (-)",
                               "epsilon_2 (-)",
                               "epsilon_3 (-)",
                               "epsilon_v (-)",
                               "epsilon_s (-)",
                               "sigma_1 (Pa)",
                               "sigma_2 (Pa)",
                               "sigma_3 (Pa)",
                               "p (Pa)",
                               "q (Pa)",
                               "void_ratio (-)",
                               "B_N (-)",
                               "B_0 (-)",
                               "coordination_number (-)",
                               "intact_bonds (-)",
                               "broken_bonds (-)",
                               "inertial_number (-)",
                               "unbalanced_force_ratio (-)",
                               "epsilon_v_p (-)",
                               "epsilon_s_p (-)",
                               "epsilon_d_p (-)"};
      out
        << "# femxdem-rve series: compression positive; strains from the start of the test,\n"
           "# epsilon_1 = axial (z), epsilon_2 = x, epsilon_3 = y; sigma_1 >= sigma_2 >= sigma_3\n"
        << "# plastic strains: eps_v^p = eps_v - (p - p0)/K, eps_s^p = eps_s - (q - q0)/(3G),\n"
        << "# eps_d^p = sqrt(eps_v^p^2 + eps_s^p^2); unload-reload probe moduli K = "
        << moduli.bulk << " Pa, G = " << moduli.shear
        << " Pa; p0 = " << stress0.p << " Pa, q0 = " << stress0.q << " Pa\n";
      int k = 1;
      for (const char *c : columns)
        out << "# " << k++ << ": " << c << "\n";
      if (envelope)
        {
          out << "# " << k << ": eta_f (-)\n# " << k + 1
              << ": B_sigma (-)\n# eq. 27 envelope M = " << envelope->M
              << ", p_t = " << envelope->p_t << " Pa, p_c = " << envelope->p_c
              << " Pa, n = " << envelope->n << "\n";
          k += 2;
        }
      if (start.parameters().track_energy)
        {
          for (const char *c : energy_columns)
            out << "# " << k++ << ": " << c << "\n";
          out << "# energies from the first step of the test (the stored "
                 "and kinetic ones as they are; the others from 0); nan "
                 "before it\n";
        }
      out << std::setprecision(8);
    }

    void
    write(const int stage, const dem::PeriodicRve &rve)
    {
      errno                           = 0;
      const dem::Measurements &m      = rve.measurements();
      const Eigen::Matrix3d    eps    = rve.state().cell.strain - strain0;
      const dem::SoilStress    s      = dem::to_soil_stress(m.stress);
      const dem::SoilStrain    strain = dem::to_soil_strain(eps);
      out << stage << '\t' << rve.state().step << '\t' << rve.state().time
          << '\t' << -eps(2, 2) << '\t' << -eps(0, 0) << '\t' << -eps(1, 1)
          << '\t' << strain.volumetric << '\t' << strain.shear << '\t'
          << s.principal[0] << '\t' << s.principal[1] << '\t' << s.principal[2]
          << '\t' << s.p << '\t' << s.q << '\t' << m.void_ratio << '\t'
          << m.bond_degradation_number << '\t' << m.bond_degradation_stress
          << '\t' << m.coordination_number << '\t' << m.n_intact_bonds << '\t'
          << m.n_broken_bonds << '\t' << m.inertial_number << '\t'
          << m.unbalanced_force_ratio;
      const dem::PlasticStrains plastic =
        dem::plastic_strains(eps, m.stress, stress0, moduli);
      out << '\t' << plastic.volumetric << '\t' << plastic.shear << '\t'
          << plastic.equivalent;
      if (envelope)
        {
          // nan where eta_f or B_sigma is undefined (p <= 0, B_0 outside
          // [0, 1]: dem/degradation_fits.h).
          const double nan = std::numeric_limits<double>::quiet_NaN();
          out << '\t' << (s.p > 0. ? envelope->failure_stress_ratio(s.p) : nan)
              << '\t'
              << dem::stress_path_independent_degradation(
                   m.bond_degradation_stress,
                   s.p,
                   s.q,
                   *envelope);
        }
      if (rve.parameters().track_energy)
        {
          // Before the first tracked step (row 0) the balance has no
          // origin yet: nan, not zeros that would read as energies.
          const dem::EnergyAccounts &e = rve.state().energy;
          const double nan = std::numeric_limits<double>::quiet_NaN();
          if (!e.started)
            for (int c = 0; c < 10; ++c)
              out << '\t' << nan;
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
              out << '\t' << v;
        }
      out << '\n';
      // A full disk shows when the stream's buffer is written: stop then,
      // not after the whole test.
      if (!out)
        fail();
    }

    void
    close()
    {
      errno = 0;
      out.close();
      if (!out)
        fail();
      AssertThrow(std::rename((file + ".part").c_str(), file.c_str()) == 0,
                  ExcMessage("cannot rename '" + file + ".part' to '" + file +
                             "'"));
    }

  private:
    /** A write failed (a full disk, a file-size limit): the partial file
     *  is removed and the error names it and the system's reason. */
    [[noreturn]] void
    fail()
    {
      const std::string reason =
        errno != 0 ? " (" + std::string(std::strerror(errno)) + ")" : "";
      out.close();
      std::remove((file + ".part").c_str());
      AssertThrow(false,
                  ExcMessage("error while writing '" + file + ".part'" +
                             reason + "; the partial file was removed"));
      std::abort(); // not reached
    }

    static constexpr const char *energy_columns[] = {
      "boundary_work (J)",
      "stored_energy (J)",
      "kinetic_energy (J)",
      "dissipated_sliding (J)",
      "dissipated_rolling (J)",
      "dissipated_twisting (J)",
      "dissipated_damping (J)",
      "dissipated_bond_breakage (J)",
      "dissipated_fire (J)",
      "energy_imbalance (J)"};
    std::string                          file;
    std::ofstream                        out;
    Eigen::Matrix3d                      strain0;
    dem::SoilStress                      stress0;
    dem::ElasticModuli                   moduli;
    std::optional<dem::StrengthEnvelope> envelope;
  };

  /** The eq. 27 envelope of subsection Degradation, if one is given. */
  std::optional<dem::StrengthEnvelope>
  parse_envelope(ParameterHandler &prm)
  {
    prm.enter_subsection("Degradation");
    const std::string text = prm.get("Strength envelope");
    prm.leave_subsection();
    if (Utilities::trim(text).empty())
      return std::nullopt;
    const std::vector<std::string> values = Utilities::split_string_list(text);
    AssertThrow(values.size() == 4,
                ExcMessage("Degradation: 'Strength envelope' = '" + text +
                           "' must be four numbers M, p_t, p_c, n"));
    std::vector<double> v;
    for (const std::string &value : values)
      try
        {
          v.push_back(Utilities::string_to_double(value));
        }
      catch (...)
        {
          AssertThrow(false,
                      ExcMessage("Degradation: 'Strength envelope': '" + value +
                                 "' is not a number"));
        }
    AssertThrow(v[0] > 0. && v[1] >= 0. && v[2] > v[1] && v[3] > 0.,
                ExcMessage("Degradation: 'Strength envelope' = '" + text +
                           "' needs M > 0, 0 <= p_t < p_c, n > 0"));
    dem::StrengthEnvelope envelope;
    envelope.M   = v[0];
    envelope.p_t = v[1];
    envelope.p_c = v[2];
    envelope.n   = v[3];
    return envelope;
  }

  int
  run(const std::string &parameter_file, const std::string &output)
  {
    ParameterHandler prm;
    declare_parameters(prm);
    femxdem::apps::read_parameter_file(prm, parameter_file);
    // Every path of the .prm starts at its folder (not at the working
    // directory); --output replaces Output/Directory.
    femxdem::apps::resolve_relative_paths(prm,
                                          parameter_file,
                                          {"Sample/Input file",
                                           "Sample/Save sample",
                                           "Sample/Save unbonded sample",
                                           "Output/Directory"});
    if (!output.empty())
      femxdem::apps::set_output_directory(prm, output);

    dem::RveParameters parameters;
    parameters.contact = femxdem::coupling::parse_contact_parameters(prm);
    femxdem::coupling::parse_rve_numerics(prm, parameters);

    prm.enter_subsection("Output");
    const std::string directory      = prm.get("Directory");
    const bool        test_mode      = prm.get_bool("Test mode");
    const bool        energy_balance = prm.get_bool("Energy balance");
    prm.leave_subsection();
    // The output folder, and the folders of the samples to save, must take
    // files before the (possibly long) preparation starts.
    femxdem::apps::ensure_writable_directory(directory, "Output/Directory");
    prm.enter_subsection("Sample");
    for (const char *key : {"Save sample", "Save unbonded sample"})
      if (!prm.get(key).empty())
        femxdem::apps::ensure_writable_parent(prm.get(key),
                                              std::string("Sample/") + key);
    prm.leave_subsection();

    dem::ElementTestSettings settings;
    prm.enter_subsection("Element test");
    settings.test = dem::parse_element_test(prm.get("Type"));
    settings.stress_levels.clear();
    for (const std::string &v :
         Utilities::split_string_list(prm.get("Stress levels")))
      settings.stress_levels.push_back(Utilities::string_to_double(v));
    settings.stress_ratio       = prm.get_double("Stress ratio");
    settings.confining_pressure = prm.get_double("Confining pressure");
    settings.mean_stress        = prm.get_double("Mean stress");
    settings.intermediate_coefficient =
      prm.get_double("Intermediate coefficient");
    settings.axial_strain_rate  = prm.get_double("Axial strain rate");
    settings.final_axial_strain = prm.get_double("Final axial strain");
    settings.max_strain_rate    = prm.get_double("Maximum strain rate");
    settings.stress_tolerance   = prm.get_double("Stress tolerance");
    settings.unbalanced_tolerance =
      prm.get_double("Unbalanced force tolerance");
    settings.output_interval = prm.get_integer("Output interval");
    prm.leave_subsection();
    const std::vector<dem::LoadingStage> stages =
      dem::make_element_test(settings);

    const std::optional<dem::StrengthEnvelope> envelope = parse_envelope(prm);
    // The input is accepted: an earlier run's series in the folder must not
    // pass for this run's result if this one fails. It is kept aside.
    {
      namespace fs         = std::filesystem;
      const fs::path older = fs::path(directory) / "series.tsv";
      if (fs::exists(older))
        {
          fs::rename(older, fs::path(directory) / "series.previous.tsv");
          std::cout << "moved the earlier " << older.string()
                    << " to series.previous.tsv\n";
        }
    }
    const auto       start = std::chrono::steady_clock::now();
    dem::PeriodicRve rve =
      prepare_sample(prm, parameters, std::cout, !test_mode);

    prm.enter_subsection("Element test");
    const double probe_strain = prm.get_double("Elastic probe strain");
    prm.leave_subsection();
    const dem::ElasticModuli moduli =
      dem::probe_elastic_moduli(rve, probe_strain);
    std::cout << "elastic moduli (unload-reload probes of " << probe_strain
              << "): K = " << moduli.bulk << " Pa, G = " << moduli.shear
              << " Pa\n";
    if (energy_balance)
      rve.set_energy_tracking(true);
    Series series(directory + "/series.tsv", rve, moduli, envelope);
    series.write(0, rve);
    Eigen::Matrix3d strain_origin = rve.state().cell.strain;
    for (std::size_t k = 0; k < stages.size(); ++k)
      {
        const int              stage_number = static_cast<int>(k + 1);
        const dem::StageResult r            = dem::run_stage(
          rve,
          stages[k],
          [&](const dem::PeriodicRve &v) { series.write(stage_number, v); },
          &strain_origin);
        const dem::SoilStress s =
          dem::to_soil_stress(rve.measurements().stress);
        std::cout << "stage " << stage_number << " (" << stages[k].name
                  << "): " << dem::to_string(r.end) << " after " << r.steps
                  << " steps; p = " << s.p << " Pa, q = " << s.q
                  << " Pa, e = " << rve.measurements().void_ratio
                  << ", B_N = " << rve.measurements().bond_degradation_number
                  << "\n";
        AssertThrow(r.converged,
                    ExcMessage("stage '" + stages[k].name +
                               "' ended by its step budget of " +
                               std::to_string(stages[k].max_steps) + " steps"));
      }
    series.close();
    std::cout << "wrote " << directory << "/series.tsv";
    if (!test_mode)
      std::cout << " ("
                << std::chrono::duration<double>(
                     std::chrono::steady_clock::now() - start)
                     .count()
                << " s)";
    std::cout << "\n";
    return 0;
  }
} // namespace

int
main(int argc, char **argv)
{
  try
    {
      const std::string usage =
        "usage: femxdem-rve [--output DIR] <file.prm>\n"
        "       femxdem-rve --print-parameters <new file>  (all entries with docs;\n"
        "                                                    an existing file is refused)\n"
        "       femxdem-rve --help | --version\n"
        "Paths in <file.prm> (Sample/Input file, Save sample, Save unbonded "
        "sample,\n"
        "Output/Directory) are relative to the folder of <file.prm>; --output "
        "DIR (relative\n"
        "to the working directory) replaces Output/Directory.\n";
      const std::string first = argc > 1 ? argv[1] : "";
      if (argc == 2 && (first == "--help" || first == "-h"))
        {
          std::cout << usage;
          return 0;
        }
      if (argc == 2 && first == "--version")
        {
          std::cout << femxdem::apps::version_text("femxdem-rve") << "\n";
          return 0;
        }
      if (argc == 3 && first == "--print-parameters")
        {
          ParameterHandler prm;
          declare_parameters(prm);
          femxdem::apps::write_parameter_listing(prm, argv[2]);
          return 0;
        }
      // A run: [--output DIR] <file.prm>, in either order. The first other
      // argument that looks like an option, wherever it is, is refused.
      std::string              option, output, output_error;
      std::vector<std::string> files;
      bool                     output_seen = false;
      for (int a = 1; a < argc; ++a)
        {
          const std::string arg = argv[a];
          if (arg == "--output")
            {
              if (output_seen)
                output_error = "option --output given twice";
              else if (a + 1 >= argc || argv[a + 1][0] == '\0' ||
                       argv[a + 1][0] == '-')
                output_error = "--output needs a directory";
              else
                output = argv[++a];
              output_seen = true;
            }
          else if (arg.size() > 1 && arg[0] == '-')
            {
              if (option.empty())
                option = arg;
            }
          else
            files.push_back(arg);
        }
      if (files.size() != 1 || !option.empty() || !output_error.empty())
        {
          if (argc == 1)
            std::cerr << "femxdem-rve: no .prm file given\n";
          else if (first == "--print-parameters")
            std::cerr
              << "femxdem-rve: --print-parameters needs one file name\n";
          else if (!option.empty())
            std::cerr << "femxdem-rve: unknown option '" << option
                      << "' (a run takes --output DIR; --help, --version and "
                         "--print-parameters FILE come alone)\n";
          else if (!output_error.empty())
            std::cerr << "femxdem-rve: " << output_error << "\n";
          else if (files.empty())
            std::cerr << "femxdem-rve: no .prm file given\n";
          else
            std::cerr << "femxdem-rve: expected one .prm file, got "
                      << files.size() << " arguments\n";
          std::cerr << usage;
          return 1;
        }
      return run(files[0], output);
    }
  catch (std::exception &exc)
    {
      std::cerr << "femxdem-rve: error: " << femxdem::apps::error_message(exc)
                << "\n";
      return 1;
    }
}

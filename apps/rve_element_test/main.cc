// femxdem-rve: standalone RVE mode. One .prm file describes the contact
// model, the sample (generated or loaded) and one element test of the paper
// (isotropic, CSR, 1D, CTT, TTT); the run writes a time series with named
// columns and units, and optionally saves the prepared sample as HDF5.
// The thin driver: the entries, the preparation and the series writer are
// in coupling/rve_element_test.h.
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
#include "coupling/rve_element_test.h"
#include "dem/conventions.h"
#include "dem/elastic_probe.h"
#include "dem/element_tests.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

using namespace dealii;
namespace dem = femxdem::dem;

namespace
{
  int
  run(const std::string &parameter_file, const std::string &output)
  {
    ParameterHandler prm;
    femxdem::coupling::declare_rve_mode_parameters(prm);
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

    const dem::ElementTestSettings settings =
      femxdem::coupling::parse_element_test_settings(prm);
    const std::vector<dem::LoadingStage> stages =
      dem::make_element_test(settings);

    const std::optional<dem::StrengthEnvelope> envelope =
      femxdem::coupling::parse_strength_envelope(prm);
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
      femxdem::coupling::prepare_rve_mode_sample(prm,
                                                 parameters,
                                                 std::cout,
                                                 !test_mode);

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
    femxdem::coupling::RveSeriesWriter series(directory + "/series.tsv",
                                              rve,
                                              moduli,
                                              envelope);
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
          femxdem::coupling::declare_rve_mode_parameters(prm);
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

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
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

using namespace dealii;
namespace dem = femxdem::dem;

namespace
{
  /** Exit code of a run stopped by --stop-after-checkpoint. */
  constexpr int stopped_after_checkpoint = 75;

  int
  run(const std::string  &parameter_file,
      const std::string  &output,
      const bool          resume,
      const std::uint64_t stop_after_checkpoint)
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
    const std::uint64_t checkpoint_every = prm.get_integer("Checkpoint every");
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
    // The parameters a checkpoint is bound to (a resume with others is
    // refused): every entry as read, in deal.II's canonical listing.
    std::ostringstream listing;
    prm.print_parameters(listing, ParameterHandler::ShortPRM);
    const std::string checkpoint_directory = directory + "/checkpoint";
    std::optional<std::pair<femxdem::coupling::RveModeCheckpoint,
                            dem::RveStateFileContents>>
      resumed;
    if (resume)
      {
        resumed =
          femxdem::coupling::read_rve_mode_checkpoint(checkpoint_directory);
        AssertThrow(resumed->first.parameters == listing.str(),
                    ExcMessage(
                      "--resume: the parameters of '" + parameter_file +
                      "' differ from those of the run that wrote "
                      "the checkpoint in '" +
                      checkpoint_directory + "' (resume with the same file)"));
        AssertThrow(resumed->first.program ==
                      femxdem::apps::version_text("femxdem-rve"),
                    ExcMessage("--resume: the checkpoint in '" +
                               checkpoint_directory + "' was written by '" +
                               resumed->first.program + "', not by this '" +
                               femxdem::apps::version_text("femxdem-rve") +
                               "' (another build need not continue exactly; "
                               "resume with the binary that wrote it)"));
        AssertThrow(resumed->first.stage < stages.size(),
                    ExcMessage("--resume: the checkpoint's stage is beyond "
                               "this test's stages"));
      }
    // The input is accepted: an earlier run's series in the folder must not
    // pass for this run's result if this one fails. It is kept aside.
    if (!resume)
      {
        // A fresh run: checkpoints of an earlier run are no longer valid.
        std::filesystem::remove_all(checkpoint_directory);
        namespace fs         = std::filesystem;
        const fs::path older = fs::path(directory) / "series.tsv";
        if (fs::exists(older))
          {
            fs::rename(older, fs::path(directory) / "series.previous.tsv");
            std::cout << "moved the earlier " << older.string()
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
                femxdem::coupling::prepare_rve_mode_sample(prm,
                                                           parameters,
                                                           std::cout,
                                                           !test_mode);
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
        std::cout << "elastic moduli (unload-reload probes of " << probe_strain
                  << "): K = " << moduli.bulk << " Pa, G = " << moduli.shear
                  << " Pa\n";
        if (energy_balance)
          rve.set_energy_tracking(true);
      }
    std::optional<femxdem::coupling::RveSeriesWriter> series;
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
      std::cout << "resumed from checkpoint " << checkpoints_written
                << " in stage " << first_stage + 1 << " after "
                << resumed->first.progress.steps << " of its steps (step "
                << rve.state().step << ")\n";
    for (std::size_t k = first_stage; k < stages.size(); ++k)
      {
        const int              stage_number = static_cast<int>(k + 1);
        dem::StageCheckpoints  checkpoints;
        checkpoints.interval = checkpoint_every;
        if (resumed && k == first_stage)
          checkpoints.progress = resumed->first.progress;
        checkpoints.save = [&](const dem::StageProgress &progress) {
          femxdem::coupling::RveModeCheckpoint c;
          c.number         = ++checkpoints_written;
          c.stage          = k;
          c.progress       = progress;
          c.strain_origin  = strain_origin;
          c.series_strain0 = series->strain_origin();
          c.series_stress0 = series->start_stress();
          c.moduli         = moduli;
          c.series_text    = series->text_so_far();
          c.parameters     = listing.str();
          c.program        = femxdem::apps::version_text("femxdem-rve");
          femxdem::coupling::write_rve_mode_checkpoint(checkpoint_directory,
                                                       rve,
                                                       c);
          if (!test_mode)
            std::cout << "  checkpoint " << c.number << ": stage "
                      << stage_number << ", step " << rve.state().step << "\n";
          if (stop_after_checkpoint > 0 && c.number >= stop_after_checkpoint)
            {
              std::cout << "stopped after checkpoint " << c.number
                        << " (--stop-after-checkpoint); continue with "
                           "--resume\n";
              std::cout.flush();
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
    series->close();
    std::filesystem::remove_all(checkpoint_directory);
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
        "usage: femxdem-rve [--output DIR] [--resume] <file.prm>\n"
        "       femxdem-rve --print-parameters <new file>  (all entries with docs;\n"
        "                                                    an existing file is refused)\n"
        "       femxdem-rve --help | --version\n"
        "Paths in <file.prm> (Sample/Input file, Save sample, Save unbonded "
        "sample,\n"
        "Output/Directory) are relative to the folder of <file.prm>; --output "
        "DIR (relative\n"
        "to the working directory) replaces Output/Directory.\n"
        "--resume continues the run from its newest checkpoint (Output/"
        "Checkpoint every > 0)\n"
        "exactly as if it had never stopped; the .prm must be the same.\n"
        "--stop-after-checkpoint N (for tests of --resume) stops with exit "
        "code 75 after\n"
        "writing the N-th checkpoint.\n";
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
      bool                     output_seen = false, resume = false;
      std::uint64_t            stop_after = 0;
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
          else if (arg == "--resume")
            resume = true;
          else if (arg == "--stop-after-checkpoint")
            {
              const std::string n = a + 1 < argc ? argv[a + 1] : "";
              if (n.empty() ||
                  n.find_first_not_of("0123456789") != std::string::npos ||
                  n.size() > 9 || std::stoull(n) == 0)
                output_error =
                  "--stop-after-checkpoint needs a positive whole number";
              else
                stop_after = std::stoull(n);
              ++a;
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
                      << "' (a run takes --output DIR, --resume and "
                         "--stop-after-checkpoint N; --help, --version and "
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
      return run(files[0], output, resume, stop_after);
    }
  catch (std::exception &exc)
    {
      std::cerr << "femxdem-rve: error: " << femxdem::apps::error_message(exc)
                << "\n";
      return 1;
    }
}

// femxdem-rve: standalone RVE mode. One .prm file describes the contact
// model, the sample (generated or loaded) and one element test of the paper
// (isotropic, CSR, 1D, CTT, TTT); the run writes a time series with named
// columns and units, and optionally saves the prepared sample as HDF5.
// The thin driver: the entries, the preparation, the run with its
// checkpoints and the series writer are in coupling/rve_element_test.h.
//
//   femxdem-rve case.prm
//   femxdem-rve --print-parameters all.prm
#include "apps/command_line.h"
#include "apps/error_message.h"
#include "apps/parameter_file.h"
#include "apps/parameter_listing.h"
#include <deal.II/base/parameter_handler.h>

#include "coupling/dem_parameters.h"
#include "coupling/rve_element_test.h"

#include <iostream>
#include <string>

using namespace dealii;
namespace dem = femxdem::dem;

namespace
{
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

    femxdem::coupling::check_rve_mode_outputs_writable(prm);

    femxdem::coupling::RveModeRunOptions options;
    options.parameter_file        = parameter_file;
    options.resume                = resume;
    options.stop_after_checkpoint = stop_after_checkpoint;
    options.program               = femxdem::apps::version_text("femxdem-rve");
    femxdem::coupling::run_rve_element_test(prm,
                                            parameters,
                                            options,
                                            std::cout);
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

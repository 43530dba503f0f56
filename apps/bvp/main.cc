// femxdem-bvp: boundary-value problems (quasi-static solid mechanics) from a
// .prm file: mesh, boundary conditions, load stepping, material models by
// material id. Writes VTU/PVTU + solution.pvd, load_displacement.tsv (mean
// displacement and reaction force per loaded boundary id) and steps.tsv.
//
//   femxdem-bvp case.prm
//   mpirun -np 2 femxdem-bvp --threads 1 case.prm
//   femxdem-bvp --print-parameters all.prm
#include "apps/command_line.h"
#include "apps/error_message.h"
#include "apps/parameter_file.h"
#include "apps/parameter_listing.h"
#include "coupling/run_statistics.h"
#include "coupling/rve_material_point.h"
#include "fem/model_factory.h"
#include "fem/output_files.h"
#include "fem/quasi_static_solver.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

using namespace dealii;
namespace fem = femxdem::fem;

namespace
{
  /** CPU time of this process, all threads [s]. */
  double
  process_cpu_seconds()
  {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec +
           1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }

  const char *usage =
    "usage: femxdem-bvp [--threads N] [--resume] [--max-steps N] [--output DIR] <file.prm>\n"
    "       femxdem-bvp --print-parameters <new file>   (every entry with its documentation;\n"
    "                                                   an existing file is refused)\n"
    "       femxdem-bvp --help | --version\n"
    "Runs the quasi-static boundary-value problem of <file.prm>; run under mpirun for\n"
    "several ranks. --threads N: threads per rank for the material points (default:\n"
    "all cores, or DEAL_II_NUM_THREADS). --resume: continue from <Output directory>/checkpoint\n"
    "(written every 'Checkpoint every' steps). --max-steps N: stop after step N (a job\n"
    "limit; resume later). --output DIR: write the outputs to DIR (relative to the\n"
    "working directory) instead of Output/Directory. Paths in <file.prm> (Mesh/File,\n"
    "sample files, Output/Directory) are relative to the folder of <file.prm>.\n";

  fem::ModelRegistry
  make_registry()
  {
    fem::ModelRegistry registry;
    fem::register_builtin_models(registry);
    femxdem::coupling::register_dem_models(registry);
    return registry;
  }

  void
  declare_all(ParameterHandler &prm, const fem::ModelRegistry &registry)
  {
    fem::ProblemParameters::declare_parameters(prm);
    registry.declare_parameters(prm);
  }

  int
  run(const std::string &file,
      const bool         resume,
      const unsigned int max_steps,
      const std::string &output)
  {
    const MPI_Comm           comm     = MPI_COMM_WORLD;
    const fem::ModelRegistry registry = make_registry();
    ParameterHandler         prm;
    declare_all(prm, registry);
    femxdem::apps::read_parameter_file(prm, file);
    // Paths in the .prm start at its folder; --output at the working
    // directory (Mesh/File and the sample files are resolved by the mesh
    // reader and the DEM model against the same folder).
    if (!output.empty())
      femxdem::apps::set_output_directory(prm, output);
    else
      femxdem::apps::resolve_relative_paths(prm, file, {"Output/Directory"});

    fem::ProblemParameters parameters;
    parameters.parse_parameters(prm);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      femxdem::fem::ensure_writable_directory(parameters.output.directory,
                                              "Output/Directory");
    const std::string directory = femxdem::apps::folder_of(file);
    fem::ModelContext context;
    context.input_directory  = directory;
    context.mpi_communicator = comm;
    context.output_directory = parameters.output.directory;
    std::vector<std::shared_ptr<const fem::ConstitutiveModel>> models;
    for (unsigned int id = 0; id < fem::ModelRegistry::n_material_ids; ++id)
      models.push_back(registry.create(prm, id, context));

    fem::QuasiStaticSolver solver(comm, parameters, models, directory);
    std::ostringstream
      listing; // every entry: checkpoint digest, parameters.prm
    prm.print_parameters(listing, ParameterHandler::ShortPRM);
    solver.set_problem_definition(listing.str());
    solver.setup();
    // Written once the mesh and the boundary conditions have been accepted,
    // so that a refused input leaves an earlier run's parameters.prm alone.
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        // A fresh run replaces an earlier run's outputs in its directory
        // (a resumed one continues them): its numbered fields and series go,
        // its checkpoint moves to checkpoint.previous, other files stay. RVE
        // history files are rewritten
        // by the points that write them; those of points an earlier run
        // selected and this one does not stay (the points write their first
        // snapshot during setup, before this).
        if (!resume)
          {
            const std::string  dir = parameters.output.directory;
            const unsigned int removed =
              fem::QuasiStaticSolver::remove_earlier_outputs(dir);
            if (removed > 0)
              std::cout << "femxdem-bvp: removed " << removed
                        << " outputs of an earlier run in '" << dir
                        << "' (a fresh run; its checkpoint, if any, is now "
                           "checkpoint.previous; --resume continues a run)"
                        << std::endl;
          }
        fem::make_output_directory(parameters.output.directory,
                                   "Output/Directory");
      }
    const auto write_parameters = [&]() {
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        fem::write_atomically(parameters.output.directory + "/parameters.prm",
                              listing.str());
    };
    if (!resume)
      write_parameters();
    // The removal happens before any rank writes (the first output comes
    // after this barrier).
    MPI_Barrier(comm);
    // A resume writes parameters.prm only once its checkpoint is accepted:
    // a refused one leaves the run's tables, fields, checkpoint and RVE
    // histories as they were (setup has rewritten the history points'
    // step-0 snapshots, with the same contents).
    if (resume)
      {
        solver.read_checkpoint(parameters.output.directory + "/checkpoint");
        write_parameters();
      }
    solver.set_stop_after_step(max_steps);
    const auto   wall0 = std::chrono::steady_clock::now();
    const double cpu0  = process_cpu_seconds();
    solver.run();
    const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
        .count();
    femxdem::coupling::report_run_statistics(solver.totals(),
                                             wall,
                                             process_cpu_seconds() - cpu0,
                                             parameters.output.directory,
                                             comm,
                                             std::cout);
    return 0;
  }
} // namespace

int
main(int argc, char **argv)
{
  // The command line is checked before MPI and TBB start (--threads 0 would
  // abort inside TBB).
  std::vector<std::string> args;
  unsigned int             threads   = numbers::invalid_unsigned_int;
  bool                     resume    = false;
  unsigned int             max_steps = 0;
  std::string              output;
  try
    {
      const std::vector<std::string> all(argv + 1, argv + argc);
      std::set<std::string>          seen;
      for (std::size_t i = 0; i < all.size(); ++i)
        {
          const std::string &a = all[i];
          if (a.rfind("--", 0) == 0 && !seen.insert(a).second)
            throw std::invalid_argument("option " + a + " given twice");
          auto               value = [&]() -> const std::string               &{
            if (i + 1 >= all.size())
              throw std::invalid_argument("option " + a + " needs a value");
            return all[++i];
          };
          if (a == "--threads")
            threads = femxdem::apps::positive_integer_option(a, value());
          else if (a == "--max-steps")
            max_steps = femxdem::apps::positive_integer_option(a, value());
          else if (a == "--resume")
            resume = true;
          else if (a == "--output")
            {
              output = value();
              if (output.empty() || output.rfind("-", 0) == 0)
                throw std::invalid_argument(
                  "--output needs a directory, got '" + output + "'");
            }
          else if (a == "--print-parameters")
            {
              args.push_back(a);
              args.push_back(value());
              if (args.back().rfind("-", 0) == 0)
                throw std::invalid_argument(
                  "--print-parameters needs a file name, got '" + args.back() +
                  "'");
            }
          else if (a == "--help" || a == "-h" || a == "--version")
            args.push_back(a);
          else if (a.rfind("-", 0) == 0 && a.size() > 1)
            throw std::invalid_argument("unknown option '" + a + "'");
          else
            args.push_back(a);
        }
      if (args.size() >
          (!args.empty() && args[0] == "--print-parameters" ? 2u : 1u))
        {
          std::string list;
          for (const auto &x : args)
            list += " '" + x + "'";
          throw std::invalid_argument("expected one .prm file, got " +
                                      std::to_string(args.size()) +
                                      " arguments:" + list);
        }
      if (args.empty())
        throw std::invalid_argument("no .prm file given");
    }
  catch (const std::invalid_argument &e)
    {
      std::cerr << "femxdem-bvp: " << e.what() << "\n" << usage;
      return 1;
    }
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, threads);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  try
    {
      if (args[0] == "--help" || args[0] == "-h")
        {
          if (root)
            std::cout << usage;
          return 0;
        }
      if (args[0] == "--version")
        {
          if (root)
            std::cout << femxdem::apps::version_text("femxdem-bvp") << "\n";
          return 0;
        }
      if (args.size() == 2 && args[0] == "--print-parameters")
        {
          if (root)
            {
              ParameterHandler prm;
              declare_all(prm, make_registry());
              femxdem::apps::write_parameter_listing(prm, args[1]);
            }
          return 0;
        }
      return run(args[0], resume, max_steps, output);
    }
  catch (std::exception &exc)
    {
      // Rank 0 prints and aborts at once. An error that every rank throws
      // (the usual, collective case) is then printed once: the abort ends
      // the other ranks while they wait. An error of another rank alone (a
      // file only it writes, say) would be lost with the abort, with rank 0
      // waiting in a collective call: that rank waits 2 s, for rank 0 to
      // print the collective error and abort first, and then prints its
      // own, naming itself, before aborting.
      const unsigned int n = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
      if (!root)
        std::this_thread::sleep_for(std::chrono::seconds(2));
      std::cerr << "femxdem-bvp: error"
                << (root ? std::string() :
                           " on rank " +
                             std::to_string(Utilities::MPI::this_mpi_process(
                               MPI_COMM_WORLD)) +
                             " of " + std::to_string(n))
                << ": " << femxdem::apps::error_message(exc) << std::endl;
      if (n > 1)
        MPI_Abort(MPI_COMM_WORLD, 1);
      return 1;
    }
}

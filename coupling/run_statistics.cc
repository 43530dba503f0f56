#include "coupling/run_statistics.h"

#include "coupling/rve_material_point.h"
#include "fem/output_files.h"
#include "fem/tsv_series.h"

#include <deal.II/base/mpi.h>

#include <algorithm>

namespace femxdem::coupling
{
  void
  report_run_statistics(const fem::QuasiStaticSolver::Totals &t,
                        const double                          wall,
                        const double                          cpu_of_rank,
                        const std::string                    &directory,
                        const MPI_Comm                        comm,
                        std::ostream                         &log)
  {
    namespace MPI          = dealii::Utilities::MPI;
    const double cpu       = MPI::sum(cpu_of_rank, comm);
    const auto  &counters  = rve_counters();
    const double steps     = MPI::sum(double(dem_particle_steps_total()), comm);
    const double full      = MPI::sum(double(counters.full), comm);
    const double continued = MPI::sum(double(counters.continued), comm);
    const double cached    = MPI::sum(double(counters.cached), comm);
    const double predicted = MPI::sum(double(counters.predicted), comm);
    const double relaxation = MPI::sum(double(counters.relaxation_steps), comm);
    const double capped = MPI::sum(double(counters.relaxation_capped), comm);
    if (MPI::this_mpi_process(comm) != 0)
      return;
    if (steps > 0)
      log << "DEM: " << steps << " particle-steps, "
          << steps / std::max(1e-9, t.evaluate)
          << " particle-steps/s over the material evaluations (all ranks and "
             "threads); RVE evaluations: "
          << full << " from the committed state, " << continued
          << " continued, " << cached << " cached, " << predicted
          << " predicted" << std::endl;
    const std::vector<fem::SeriesColumn> columns = {
      {"wall_time", "s"},
      {"cpu_time", "s"},
      {"steps", "-"},
      {"cuts", "-"},
      {"newton_iterations", "-"},
      {"failed_iterations", "-"},
      {"line_search_steps", "-"},
      {"evaluations", "-"},
      {"dem_particle_steps", "-"},
      {"rve_full", "-"},
      {"rve_continued", "-"},
      {"rve_cached", "-"},
      {"evaluate", "s"},
      {"assemble", "s"},
      {"solve", "s"},
      {"rve_relaxation_steps", "-"},
      {"rve_relaxation_capped", "-"},
      {"rve_predicted", "-"},
      {"stagnated_steps", "-"}};
    fem::SeriesRow row(columns, 8);
    row << wall << cpu << t.steps << t.cuts << t.newton_iterations
        << t.failed_iterations << t.line_search_steps << t.evaluations << steps
        << full << continued << cached << t.evaluate << t.assemble << t.solve
        << relaxation << capped << predicted << t.stagnated_steps;
    fem::write_atomically(directory + "/run_statistics.tsv",
                          fem::series_header(columns) + "\n" + row.str() +
                            "\n");
  }
} // namespace femxdem::coupling

#include "coupling/run_statistics.h"

#include "coupling/rve_material_point.h"
#include "fem/write_atomically.h"

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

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
    std::ostringstream row;
    row << "wall_time(s)\tcpu_time(s)\tsteps\tcuts\tnewton_iterations\t"
           "failed_iterations\tline_search_steps\tevaluations\t"
           "dem_particle_steps\trve_full\trve_continued\trve_cached\t"
           "evaluate(s)\tassemble(s)\tsolve(s)\trve_relaxation_steps\t"
           "rve_relaxation_capped\trve_predicted\tstagnated_steps\n"
        << std::setprecision(8) << wall << '\t' << cpu << '\t' << t.steps
        << '\t' << t.cuts << '\t' << t.newton_iterations << '\t'
        << t.failed_iterations << '\t' << t.line_search_steps << '\t'
        << t.evaluations << '\t' << steps << '\t' << full << '\t' << continued
        << '\t' << cached << '\t' << t.evaluate << '\t' << t.assemble << '\t'
        << t.solve << '\t' << relaxation << '\t' << capped << '\t' << predicted
        << '\t' << t.stagnated_steps << '\n';
    fem::write_atomically(directory + "/run_statistics.tsv", row.str());
  }
} // namespace femxdem::coupling

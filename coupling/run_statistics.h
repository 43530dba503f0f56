#ifndef femxdem_coupling_run_statistics_h
#define femxdem_coupling_run_statistics_h

/**
 * @file
 * The cost figures of a femxdem-bvp run: the solver's totals
 * (fem::QuasiStaticSolver::Totals) joined with the DEM RVEs' counters
 * (rve_material_point.h), summed over the MPI ranks. Rank 0 prints the
 * "DEM: ..." line (when any RVE ran) and writes `run_statistics.tsv`, one
 * header and one row, for benchmarks (benchmarks/time_vs_error/README.md
 * lists its columns). The figures are this invocation's: a resumed run
 * counts from its checkpoint.
 */

#include "fem/quasi_static_solver.h"

#include <mpi.h>

#include <ostream>
#include <string>

namespace femxdem::coupling
{
  /** @p wall [s] of the run on rank 0, @p cpu [s] of this rank (summed
   *  here); the TSV goes to <@p directory>/run_statistics.tsv. */
  void
  report_run_statistics(const fem::QuasiStaticSolver::Totals &totals,
                        double                                wall,
                        double                                cpu,
                        const std::string                    &directory,
                        MPI_Comm                              comm,
                        std::ostream                         &log);
} // namespace femxdem::coupling

#endif

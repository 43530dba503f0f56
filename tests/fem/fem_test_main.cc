// GoogleTest main for deal.II tests: MPI (and deal.II's thread pool) set up
// once; run under mpirun for the multi-rank variants. Threads:
// FEMXDEM_TEST_THREADS (default 1).
#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <cstdlib>

int
main(int argc, char **argv)
{
  const char        *env     = std::getenv("FEMXDEM_TEST_THREADS");
  const unsigned int threads = env ? std::atoi(env) : 1;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, threads);
  ::testing::InitGoogleTest(&argc, argv);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    {
      auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
      delete listeners.Release(listeners.default_result_printer());
    }
  return RUN_ALL_TESTS();
}

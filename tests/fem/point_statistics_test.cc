// Statistics of point values that may be undefined (NaN) at some points:
// cell averages and the per-step summary leave those points out.
#include "fem/hdf5_io.h"
#include "fem/point_statistics.h"
#include "fem/write_atomically.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

using femxdem::fem::DefinedStatistics;

TEST(PointStatistics, UndefinedValuesAreLeftOut)
{
  const double              nan = std::nan("");
  const std::vector<double> x{0.5, nan, -2.0, INFINITY, 1.0};
  DefinedStatistics         s;
  for (std::size_t i = 0; i < x.size(); ++i)
    s.add(x[i], i);
  EXPECT_EQ(s.n_defined(), 3u);
  EXPECT_DOUBLE_EQ(s.mean(), (0.5 - 2.0 + 1.0) / 3.);
  EXPECT_DOUBLE_EQ(s.rms(), std::sqrt((0.25 + 4.0 + 1.0) / 3.));
  EXPECT_DOUBLE_EQ(s.max_abs(), 2.0);
  EXPECT_EQ(s.max_abs_index(), 2u);
}

TEST(PointStatistics, NoDefinedValueGivesNaN)
{
  DefinedStatistics s;
  s.add(std::nan(""), 0);
  EXPECT_EQ(s.n_defined(), 0u);
  EXPECT_TRUE(std::isnan(s.mean()));
  EXPECT_TRUE(std::isnan(s.rms()));
  EXPECT_TRUE(std::isnan(s.max_abs()));
}

// femxdem-bvp's tables (load_displacement.tsv, steps.tsv, summary.tsv,
// solution.pvd, RVE histories) go through write_atomically: the text is
// written to PATH.part and renamed over PATH, so PATH always holds a whole
// earlier or a whole new text. A write that cannot complete (here PATH.part
// is a directory) throws naming the file and leaves PATH as it was.
TEST(WriteAtomically, ReplacesWholeOrNotAtAll)
{
  namespace fs     = std::filesystem;
  // One folder per process: the fem tests also run on 2 MPI ranks.
  const fs::path d = fs::temp_directory_path() /
                     ("femxdem_write_atomically_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string path = (d / "table.tsv").string();
  const auto        read = [&] {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  femxdem::fem::write_atomically(path, "a\t1\n");
  EXPECT_EQ(read(), "a\t1\n");
  EXPECT_FALSE(fs::exists(path + ".part"));
  femxdem::fem::write_atomically(path, "a\t2\n");
  EXPECT_EQ(read(), "a\t2\n");
  fs::create_directory(path + ".part");
  try
    {
      femxdem::fem::write_atomically(path, "a\t3\n");
      FAIL() << "a write to a directory was accepted";
    }
  catch (const std::exception &e)
    {
      EXPECT_NE(std::string(e.what()).find("table.tsv.part"), std::string::npos)
        << e.what();
    }
  EXPECT_EQ(read(), "a\t2\n");
  fs::remove_all(d);
}

// A full disk (here a file-size limit, with SIGXFSZ ignored so that the write
// fails instead of killing the process): write_atomically and the HDF5
// writer of the Gauss-point and checkpoint files throw naming the file and
// the system's reason, the table keeps its earlier text and no temporary
// file is left (issue 13).
TEST(WriteAtomically, FullDiskNamesTheFileAndLeavesNoTemporary)
{
  namespace fs     = std::filesystem;
  const fs::path d = fs::temp_directory_path() /
                     ("femxdem_full_disk_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string path = (d / "table.tsv").string();
  femxdem::fem::write_atomically(path, "a\t1\n");

  rlimit old_limit;
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit     small       = old_limit;
  small.rlim_cur         = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string table_error, hdf5_error;
  try
    {
      femxdem::fem::write_atomically(path, std::string(100000, 'x'));
    }
  catch (const std::exception &e)
    {
      table_error = e.what();
    }
  const std::string h5 = (d / "points.h5.part").string();
  try
    {
      femxdem::fem::hdf5_io::File f(h5, true);
      femxdem::fem::hdf5_io::write(f, "x", std::vector<double>(100000, 1.));
      f.close();
    }
  catch (const std::exception &e)
    {
      hdf5_error = e.what();
    }
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_NE(table_error.find("table.tsv.part"), std::string::npos)
    << table_error;
  EXPECT_NE(table_error.find("File too large"), std::string::npos)
    << table_error;
  EXPECT_FALSE(fs::exists(path + ".part"));
  std::ifstream     in(path);
  const std::string kept((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(kept, "a\t1\n");
  EXPECT_NE(hdf5_error.find("points.h5.part"), std::string::npos) << hdf5_error;
  fs::remove_all(d);
}

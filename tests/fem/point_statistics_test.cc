// Statistics of point values that may be undefined (NaN) at some points:
// cell averages and the per-step summary leave those points out.
#include "fem/hdf5_io.h"
#include "fem/point_statistics.h"
#include "tests/file_size_limit.h"

#include <gtest/gtest.h>

#include <cmath>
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

// A full disk (here a file-size limit, with SIGXFSZ ignored so that the write
// fails instead of killing the process): the HDF5 writer of the Gauss-point
// and checkpoint files throws naming the file (issue 13). The text writers'
// full-disk case is coupling.output_files (both sides' writers).
TEST(Hdf5Io, FullDiskNamesTheFile)
{
  namespace fs     = std::filesystem;
  const fs::path d = fs::temp_directory_path() /
                     ("femxdem_full_disk_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::string       hdf5_error;
  const std::string h5 = (d / "points.h5.part").string();
  try
    {
      const femxdem::testing::FileSizeLimit limit(4096);
      femxdem::fem::hdf5_io::File           f(h5, true);
      femxdem::fem::hdf5_io::write(f, "x", std::vector<double>(100000, 1.));
      f.close();
    }
  catch (const std::exception &e)
    {
      hdf5_error = e.what();
    }
  EXPECT_NE(hdf5_error.find("points.h5.part"), std::string::npos) << hdf5_error;
  EXPECT_FALSE(fs::exists(h5));
  fs::remove_all(d);
}

// Statistics of point values that may be undefined (NaN) at some points:
// cell averages and the per-step summary leave those points out.
#include "fem/point_statistics.h"
#include "fem/write_atomically.h"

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

// femxdem-bvp's tables (load_displacement.tsv, steps.tsv, summary.tsv,
// solution.pvd, RVE histories) go through write_atomically: the text is
// written to PATH.tmp and renamed over PATH, so PATH always holds a whole
// earlier or a whole new text. A write that cannot complete (here PATH.tmp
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
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  femxdem::fem::write_atomically(path, "a\t2\n");
  EXPECT_EQ(read(), "a\t2\n");
  fs::create_directory(path + ".tmp");
  try
    {
      femxdem::fem::write_atomically(path, "a\t3\n");
      FAIL() << "a write to a directory was accepted";
    }
  catch (const std::exception &e)
    {
      EXPECT_NE(std::string(e.what()).find("table.tsv.tmp"), std::string::npos)
        << e.what();
    }
  EXPECT_EQ(read(), "a\t2\n");
  fs::remove_all(d);
}

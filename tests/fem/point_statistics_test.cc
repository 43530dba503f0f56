// Statistics of point values that may be undefined (NaN) at some points:
// cell averages and the per-step summary leave those points out.
#include "fem/point_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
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

// The one layout of femxdem's time series (fem/tsv_series.h,
// docs/outputs.md): the header row of "name (unit)" cells and rows that must
// have as many values as the header has columns.
#include "fem/tsv_series.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace femxdem::fem;

TEST(TsvSeries, HeaderRowIsNameAndUnitJoinedByTabs)
{
  const std::vector<SeriesColumn> columns = {{"step", "-"},
                                             {"time", "s"},
                                             {"F_z_5", "N"}};
  EXPECT_EQ(series_heading(columns[2]), "F_z_5 (N)");
  EXPECT_EQ(series_header(columns), "step (-)\ttime (s)\tF_z_5 (N)");
  EXPECT_EQ(series_header({}), "");
}

TEST(TsvSeries, RowFormatsAtItsPrecisionWithTabs)
{
  const std::vector<SeriesColumn> columns = {{"step", "-"},
                                             {"time", "s"},
                                             {"p", "Pa"}};
  SeriesRow                       row(columns, 4);
  row << 3u << 0.123456 << 1234567.0;
  EXPECT_EQ(row.str(), "3\t0.1235\t1.235e+06");
}

TEST(TsvSeries, RowWithTooFewOrTooManyValuesIsRefused)
{
  const std::vector<SeriesColumn> columns = {{"a", "-"}, {"b", "-"}};
  SeriesRow                       short_row(columns, 6);
  short_row << 1.0;
  EXPECT_THROW(short_row.str(), std::logic_error);
  SeriesRow long_row(columns, 6);
  long_row << 1.0 << 2.0 << 3.0;
  EXPECT_THROW(long_row.str(), std::logic_error);
}

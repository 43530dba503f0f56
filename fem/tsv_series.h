#ifndef femxdem_fem_tsv_series_h
#define femxdem_fem_tsv_series_h

/**
 * @file
 * The one layout of every time series femxdem writes (docs/outputs.md):
 * femxdem-bvp's load_displacement.tsv, steps.tsv, summary.tsv,
 * run_statistics.tsv and rve_history/rve_*.tsv, and femxdem-rve's
 * series.tsv.
 *
 *     # free comment lines (optional), each starting with '#'
 *     name (unit)<TAB>name (unit)<TAB>...        the header row
 *     value<TAB>value<TAB>...                    one row per record
 *
 * A unit is written as SI symbols ("s", "m", "N", "Pa", "J"); "-" marks a
 * pure number or a count. A column's name is the text before " (", so a
 * reader finds a column by name whatever its unit (scripts/series_io.py,
 * femxdem-rve-analyze). Rows are formatted here; where the text goes (a
 * file replaced atomically, a stream renamed at its end) is the writer's
 * business (fem/output_files.h, dem/io/write_atomically.h).
 */

#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace femxdem::fem
{
  /** A column of a series: its name and its unit ("-" for none). */
  struct SeriesColumn
  {
    std::string name;
    std::string unit;
  };

  /** "name (unit)". */
  inline std::string
  series_heading(const SeriesColumn &column)
  {
    return column.name + " (" + column.unit + ")";
  }

  /** The header row of @p columns: their headings joined by tabs, without
   *  the line's end. */
  inline std::string
  series_header(const std::vector<SeriesColumn> &columns)
  {
    std::string header;
    for (const auto &c : columns)
      header += (header.empty() ? "" : "\t") + series_heading(c);
    return header;
  }

  /**
   * One row of a series: values are appended with operator<< and separated
   * by tabs, at a fixed number of significant digits. str() checks that the
   * row has as many values as its series has columns (a writer whose
   * header and rows disagree is a bug, caught the first time it writes).
   */
  class SeriesRow
  {
  public:
    SeriesRow(const std::vector<SeriesColumn> &columns, const int precision)
      : n_columns(columns.size())
    {
      text << std::setprecision(precision);
    }

    template <typename T>
    SeriesRow &
    operator<<(const T &value)
    {
      if (n_values++ > 0)
        text << '\t';
      text << value;
      return *this;
    }

    /** The row, without the line's end. */
    std::string
    str() const
    {
      if (n_values != n_columns)
        throw std::logic_error("a series row has " + std::to_string(n_values) +
                               " values for " + std::to_string(n_columns) +
                               " columns");
      return text.str();
    }

  private:
    std::size_t        n_columns;
    std::size_t        n_values = 0;
    std::ostringstream text;
  };
} // namespace femxdem::fem

#endif

#ifndef femxdem_fem_point_statistics_h
#define femxdem_fem_point_statistics_h

/**
 * @file
 * Statistics over material points of a state variable that may be undefined
 * at some points: a material reports NaN (or inf) for a value that has no
 * meaning there (the DEM RVE's B_sigma where the mean stress is not
 * compressive, for example). Undefined values are left out; statistics of no
 * defined value are NaN. Used for the cell averages of the VTU output and the
 * per-step summary (RMS, max |x| and where).
 */

#include <cmath>
#include <cstddef>
#include <limits>

namespace femxdem::fem
{
  class DefinedStatistics
  {
  public:
    /** Adds the value @p x of point @p index (ignored if not finite). */
    void
    add(const double x, const std::size_t index = 0)
    {
      if (!std::isfinite(x))
        return;
      ++n;
      sum += x;
      sum_squares += x * x;
      if (std::abs(x) > largest)
        {
          largest = std::abs(x);
          where   = index;
        }
    }

    /** Number of defined values added. */
    std::size_t
    n_defined() const
    {
      return n;
    }

    double
    mean() const
    {
      return n ? sum / n : nan();
    }

    double
    rms() const
    {
      return n ? std::sqrt(sum_squares / n) : nan();
    }

    double
    max_abs() const
    {
      return n ? largest : nan();
    }

    /** Index of the point with the largest |x| (meaningful if n_defined()). */
    std::size_t
    max_abs_index() const
    {
      return where;
    }

  private:
    static double
    nan()
    {
      return std::numeric_limits<double>::quiet_NaN();
    }

    std::size_t n = 0, where = 0;
    double      sum = 0., sum_squares = 0., largest = -1.;
  };
} // namespace femxdem::fem

#endif

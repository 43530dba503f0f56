#ifndef femxdem_dem_assert_h
#define femxdem_dem_assert_h

/**
 * @file
 * Always-on and debug-only checks of the DEM library (which does not use
 * deal.II). The library never prints and never calls exit(): every failure is
 * a dem::Error carrying the file, line and a message that names the offending
 * value.
 */

#include <sstream>
#include <stdexcept>
#include <string>

namespace femxdem::dem
{
  /** Error thrown by DEM_REQUIRE: input errors and numerical failures. */
  class Error : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  namespace internal
  {
    [[noreturn]] inline void
    throw_error(const char *file, const int line, const std::string &message)
    {
      std::ostringstream out;
      out << message << " [" << file << ":" << line << "]";
      throw Error(out.str());
    }
  } // namespace internal
} // namespace femxdem::dem

/** Always-on check: throws dem::Error with @p message (a stream expression). */
#define DEM_REQUIRE(cond, message)                                          \
  do                                                                        \
    {                                                                       \
      if (!(cond))                                                          \
        {                                                                   \
          std::ostringstream dem_require_stream_;                           \
          dem_require_stream_ << message;                                   \
          ::femxdem::dem::internal::throw_error(__FILE__,                   \
                                                __LINE__,                   \
                                                dem_require_stream_.str()); \
        }                                                                   \
  } while (false)

/** Debug-only check of an internal invariant, compiled out with NDEBUG. */
#ifdef NDEBUG
#  define DEM_ASSERT(cond, message) \
    do                              \
      {                             \
    } while (false)
#else
#  define DEM_ASSERT(cond, message) \
    DEM_REQUIRE(cond, "internal error: " << message)
#endif

#endif

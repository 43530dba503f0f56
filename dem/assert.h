#ifndef femxdem_dem_assert_h
#define femxdem_dem_assert_h

/**
 * @file
 * Always-on and debug-only checks of the DEM library (which does not use
 * deal.II). The library never prints and never calls exit(): every failure is
 * a dem::Error carrying a message that names the offending value (and, for
 * developers, the file and line: Error::location()).
 */

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace femxdem::dem
{
  /**
   * Error thrown by DEM_REQUIRE: input errors and numerical failures. what()
   * is the message for users (it names the offending value); location() the
   * source file and line for developers ("" when not thrown by
   * DEM_REQUIRE).
   */
  class Error : public std::runtime_error
  {
  public:
    explicit Error(const std::string &message, std::string where = "")
      : std::runtime_error(message)
      , where(std::move(where))
    {}
    const std::string &
    location() const
    {
      return where;
    }

  private:
    std::string where;
  };

  namespace internal
  {
    [[noreturn]] inline void
    throw_error(const char *file, const int line, const std::string &message)
    {
      throw Error(message, std::string(file) + ":" + std::to_string(line));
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

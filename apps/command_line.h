#ifndef femxdem_apps_command_line_h
#define femxdem_apps_command_line_h

/**
 * @file
 * Command-line checks shared by the apps: a value that must be a positive
 * integer, and the one-line version text (--version).
 */

#include "femxdem_version.h"

#include <stdexcept>
#include <string>

namespace femxdem::apps
{
  /** @p value of option @p option as an integer >= 1, or std::invalid_argument
   *  naming both (no sign, no fraction, no trailing text). */
  inline unsigned int
  positive_integer_option(const std::string &option, const std::string &value)
  {
    const bool digits =
      !value.empty() && value.size() <= 9 &&
      value.find_first_not_of("0123456789") == std::string::npos;
    if (!digits || std::stoul(value) == 0)
      throw std::invalid_argument("option " + option + ": '" + value +
                                  "' is not a positive integer");
    return static_cast<unsigned int>(std::stoul(value));
  }

  inline std::string
  version_text(const std::string &app)
  {
    return app + " (femxdem) revision " FEMXDEM_REVISION
                 ", build type " FEMXDEM_BUILD_TYPE;
  }
} // namespace femxdem::apps

#endif

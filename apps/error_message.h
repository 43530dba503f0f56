#ifndef femxdem_apps_error_message_h
#define femxdem_apps_error_message_h

/**
 * @file
 * The message of an exception as the apps print it: for a deal.II exception
 * (AssertThrow/ExcMessage on bad input) only its "Additional information",
 * without the file/line/condition banner meant for developers; for any other
 * exception (dem::Error, std::...) its what().
 */

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <exception>
#include <sstream>
#include <string>

namespace femxdem::apps
{
  inline std::string
  error_message(const std::exception &exc)
  {
    std::ostringstream message;
    if (const auto *e = dynamic_cast<const dealii::ExceptionBase *>(&exc))
      e->print_info(message);
    else
      message << exc.what();
    return dealii::Utilities::trim(message.str());
  }
} // namespace femxdem::apps

#endif

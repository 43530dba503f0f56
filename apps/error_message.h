#ifndef femxdem_apps_error_message_h
#define femxdem_apps_error_message_h

/**
 * @file
 * The message of an exception as the apps print it: for a deal.II exception
 * (AssertThrow/ExcMessage on bad input) only its "Additional information",
 * without the file/line/condition banner meant for developers; for any other
 * exception (dem::Error, std::...) its what(). With the environment
 * variable FEMXDEM_DEBUG set (to anything but "" or "0"), the developers'
 * part is added: deal.II's whole report (file, line, condition) and a
 * dem::Error's source location ("[dem/rve.cc:123]").
 */

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include "dem/assert.h"
#include "fem/exception_text.h"

#include <cstdlib>
#include <cstring>
#include <exception>
#include <sstream>
#include <string>

namespace femxdem::apps
{
  /** FEMXDEM_DEBUG is set (see the file comment). */
  inline bool
  debug_messages()
  {
    const char *v = std::getenv("FEMXDEM_DEBUG");
    return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
  }

  inline std::string
  error_message(const std::exception &exc)
  {
    std::ostringstream message;
    const bool         debug = debug_messages();
    if (const auto *e = dynamic_cast<const dealii::ExceptionBase *>(&exc))
      {
        if (debug)
          message << e->what();
        else
          message << fem::exception_text(exc);
      }
    else
      {
        message << exc.what();
        if (const auto *d = dynamic_cast<const dem::Error *>(&exc);
            debug && d != nullptr && !d->location().empty())
          message << " [" << d->location() << "]";
      }
    return dealii::Utilities::trim(message.str());
  }
} // namespace femxdem::apps

#endif

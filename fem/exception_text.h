#ifndef femxdem_fem_exception_text_h
#define femxdem_fem_exception_text_h

/**
 * @file
 * The text of an exception for users: for a deal.II exception
 * (AssertThrow/ExcMessage) only its "Additional information", without the
 * file/line/condition banner and stack trace meant for developers; for any
 * other exception its what(). Trimmed.
 */

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <exception>
#include <sstream>
#include <string>

namespace femxdem::fem
{
  inline std::string
  exception_text(const std::exception &e)
  {
    std::ostringstream s;
    if (const auto *d = dynamic_cast<const dealii::ExceptionBase *>(&e))
      d->print_info(s);
    else
      s << e.what();
    return dealii::Utilities::trim(s.str());
  }
} // namespace femxdem::fem

#endif

#ifndef femxdem_apps_parameter_listing_h
#define femxdem_apps_parameter_listing_h

/**
 * @file
 * `--print-parameters <file>` of the apps: writes every entry of @p prm with
 * its default and documentation to a NEW file. An existing file is refused,
 * never overwritten: the natural slip `--print-parameters case.prm` would
 * otherwise replace a user's input with the default listing.
 */

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace femxdem::apps
{
  inline void
  write_parameter_listing(const dealii::ParameterHandler &prm,
                          const std::string              &path)
  {
    AssertThrow(!std::filesystem::exists(path),
                dealii::ExcMessage(
                  "--print-parameters: '" + path +
                  "' exists; the listing goes to a new file and never "
                  "overwrites one (remove it or give another name)"));
    std::ofstream out(path);
    AssertThrow(out, dealii::ExcMessage("cannot write '" + path + "'"));
    prm.print_parameters(out, dealii::ParameterHandler::PRM);
    AssertThrow(out, dealii::ExcMessage("writing '" + path + "' failed"));
  }
} // namespace femxdem::apps

#endif

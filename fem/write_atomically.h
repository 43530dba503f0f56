#ifndef femxdem_fem_write_atomically_h
#define femxdem_fem_write_atomically_h

/**
 * @file
 * Output files replaced atomically: the text goes to PATH.tmp, which is then
 * renamed over PATH, so a reader (or a killed run) never sees a half-written
 * file in place of a complete one.
 */

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace femxdem::fem
{
  /** Writes @p text to @p path through a temporary file and a rename. */
  inline void
  write_atomically(const std::string &path, const std::string &text)
  {
    const std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp);
      AssertThrow(out, dealii::ExcMessage("cannot write '" + tmp + "'"));
      out << text;
      out.close();
      AssertThrow(out, dealii::ExcMessage("writing '" + tmp + "' failed"));
    }
    std::filesystem::rename(tmp, path);
  }
} // namespace femxdem::fem

#endif

#ifndef femxdem_fem_write_atomically_h
#define femxdem_fem_write_atomically_h

/**
 * @file
 * Output files replaced atomically: the text goes to PATH.tmp, which is then
 * renamed over PATH, so a reader (or a killed run) never sees a half-written
 * file in place of a complete one.
 */

#include <deal.II/base/exceptions.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace femxdem::fem
{
  /**
   * Writes @p text to @p path through a temporary file and a rename. If the
   * write cannot complete (a full disk, a file-size limit, no permission),
   * the temporary file is removed, @p path is left as it was, and the error
   * names both files and the system's reason.
   */
  inline void
  write_atomically(const std::string &path, const std::string &text)
  {
    namespace fs           = std::filesystem;
    const std::string tmp = path + ".tmp";
    const auto        fail = [&](const std::string &what) {
      const std::string reason =
        errno != 0 ? std::string(std::strerror(errno)) : "unknown reason";
      std::error_code ignored;
      if (fs::is_regular_file(tmp, ignored))
        fs::remove(tmp, ignored);
      AssertThrow(false,
                  dealii::ExcMessage(what + " '" + tmp + "' (for '" + path +
                                     "'): " + reason + "; '" + path +
                                     "' was left as it was"));
    };
    errno = 0;
    std::ofstream out(tmp);
    if (!out)
      fail("cannot create");
    out << text;
    out.close();
    if (!out)
      fail("cannot write");
    std::error_code renamed;
    fs::rename(tmp, path, renamed);
    if (renamed)
      {
        errno = renamed.value();
        fail("cannot rename");
      }
  }
} // namespace femxdem::fem

#endif

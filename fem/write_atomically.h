#ifndef femxdem_fem_write_atomically_h
#define femxdem_fem_write_atomically_h

/**
 * @file
 * Output files replaced atomically: the bytes go to PATH.part, which is then
 * renamed over PATH, so a reader (or a killed run) never sees a half-written
 * file in place of a complete one. The same temporary name and contract as
 * the DEM library's own writer (dem/io/write_atomically.h; dem/ and fem/ do
 * not include each other, docs/outputs.md).
 */

#include <deal.II/base/exceptions.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace femxdem::fem
{
  /** The name PATH.part under which an output is written before it is
   *  renamed over PATH. */
  inline std::string
  partial_path(const std::string &path)
  {
    return path + ".part";
  }

  namespace internal
  {
    /** Throws "WHAT 'PATH.part' (for 'PATH'): reason; 'PATH' was left as it
     *  was", the reason from errno. */
    [[noreturn]] inline void
    output_failed(const std::string &what, const std::string &path)
    {
      const std::string reason =
        errno != 0 ? std::string(std::strerror(errno)) : "unknown reason";
      AssertThrow(false,
                  dealii::ExcMessage(what + " '" + partial_path(path) +
                                     "' (for '" + path + "'): " + reason +
                                     "; '" + path + "' was left as it was"));
      std::abort(); // not reached
    }
  } // namespace internal

  /**
   * Makes the file @p path atomically: @p write(PATH.part) writes it under
   * the temporary name (through any library: a stream, HDF5), then PATH.part
   * is renamed over PATH. If @p write throws or the rename fails, PATH.part
   * is removed (a regular file only, never a directory of that name), @p path
   * is left as it was, and the error propagates (a failed rename names both
   * files and the system's reason).
   */
  template <class Writer>
  void
  replace_atomically(const std::string &path, Writer &&write)
  {
    namespace fs                  = std::filesystem;
    const std::string part        = partial_path(path);
    const auto        remove_part = [&]() {
      std::error_code ignored;
      if (fs::is_regular_file(part, ignored))
        fs::remove(part, ignored);
    };
    try
      {
        write(part);
      }
    catch (...)
      {
        remove_part();
        throw;
      }
    std::error_code renamed;
    fs::rename(part, path, renamed);
    if (renamed)
      {
        remove_part();
        errno = renamed.value();
        internal::output_failed("cannot rename", path);
      }
  }

  /**
   * Writes @p text to @p path through replace_atomically(). If the write
   * cannot complete (a full disk, a file-size limit, no permission), the
   * temporary file is removed, @p path is left as it was, and the error
   * names both files and the system's reason.
   */
  inline void
  write_atomically(const std::string &path, const std::string &text)
  {
    replace_atomically(path, [&](const std::string &part) {
      errno = 0;
      std::ofstream out(part);
      if (!out)
        internal::output_failed("cannot create", path);
      out << text;
      out.close();
      if (!out)
        internal::output_failed("cannot write", path);
    });
  }
} // namespace femxdem::fem

#endif

#ifndef femxdem_fem_output_files_h
#define femxdem_fem_output_files_h

/**
 * @file
 * The output toolkit of the FEM side, deal.II's exceptions on failure:
 * - files replaced atomically: the bytes go to PATH.part, which is then
 *   renamed over PATH, so a reader (or a killed run) never sees a
 *   half-written file in place of a complete one (replace_atomically(),
 *   write_atomically()): what fem/ and the material point write whole
 *   (femxdem-bvp's load, step, summary and run-statistics tables,
 *   solution.pvd, the Gauss-point HDF5 files, parameters.prm, the first
 *   text, trims and snapshots of the RVE histories, whose later rows are
 *   appended in place);
 * - output folders made, and checked to take files, with an error that
 *   names the entry that gave them (make_output_directory(),
 *   ensure_writable_directory(), ensure_writable_parent()): for every
 *   program linked to deal.II (femxdem-bvp, femxdem-rve).
 * What the DEM side writes (dem/, the RVE mode's series and checkpoint, the
 * DEM-only programs femxdem-rve-demo and femxdem-rve-analyze, which do not
 * link deal.II) goes through dem/io/write_atomically.h: the same temporary
 * name and contract, the DEM library's error on failure. dem/ and fem/ do not
 * include each other, so the two sides keep one writer each (docs/outputs.md);
 * a test runs both through the same cases
 * (tests/coupling/output_files_test.cc).
 */

#include <deal.II/base/exceptions.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <system_error>

namespace femxdem::fem
{
  /** The suffix of the name under which an output is written before it is
   *  renamed. */
  inline constexpr const char *partial_suffix = ".part";

  /** The name PATH.part under which an output is written before it is
   *  renamed over PATH. */
  inline std::string
  partial_path(const std::string &path)
  {
    return path + partial_suffix;
  }

  /** Removes @p path if it is a regular file (a partial output), never a
   *  directory of that name; whether it removed one. */
  inline bool
  remove_partial_file(const std::string &path)
  {
    std::error_code ignored;
    return std::filesystem::is_regular_file(path, ignored) &&
           std::filesystem::remove(path, ignored);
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
    const std::string part = partial_path(path);
    try
      {
        write(part);
      }
    catch (...)
      {
        remove_partial_file(part);
        throw;
      }
    std::error_code renamed;
    std::filesystem::rename(part, path, renamed);
    if (renamed)
      {
        remove_partial_file(part);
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

  /** Creates @p directory and its parents (nothing if it exists); throws
   *  "WHAT = 'DIRECTORY': cannot create the directory (reason)" naming @p
   *  what, the entry or option that gave it. */
  inline void
  make_output_directory(const std::string &directory, const std::string &what)
  {
    namespace fs          = std::filesystem;
    const std::string dir = directory.empty() ? "." : directory;
    std::error_code   ec;
    fs::create_directories(dir, ec);
    AssertThrow(!ec && fs::is_directory(dir),
                dealii::ExcMessage(
                  what + " = '" + dir + "': cannot create the directory (" +
                  (ec ? ec.message() : "not a directory") + ")"));
  }

  /** make_output_directory(), then writes, flushes and removes a probe file
   *  in it; throws naming @p what and the cause. Called at the start of a
   *  run, so that an unwritable folder or a full disk is reported before
   *  hours of preparation, not after. */
  inline void
  ensure_writable_directory(const std::string &directory,
                            const std::string &what)
  {
    const std::string dir = directory.empty() ? "." : directory;
    make_output_directory(dir, what);
    const std::string probe = dir + "/.femxdem_write_probe";
    bool              ok    = false;
    errno                   = 0;
    {
      std::ofstream out(probe);
      out << "probe\n";
      out.close();
      ok = !out.fail();
    }
    const int error = errno;
    remove_partial_file(probe);
    AssertThrow(ok,
                dealii::ExcMessage(
                  what + " = '" + dir + "': cannot write files there (" +
                  (error != 0 ? std::strerror(error) : "unknown reason") +
                  ")"));
  }

  /** ensure_writable_directory() for the folder of the file @p path. */
  inline void
  ensure_writable_parent(const std::string &path, const std::string &what)
  {
    AssertThrow(!path.empty() && path.back() != '/' &&
                  !std::filesystem::is_directory(path),
                dealii::ExcMessage(what + " = '" + path +
                                   "' is a folder; give a file name"));
    const std::string parent =
      std::filesystem::path(path).parent_path().string();
    ensure_writable_directory(parent.empty() ? "." : parent,
                              what + " (the folder of '" + path + "')");
  }
} // namespace femxdem::fem

#endif

#ifndef femxdem_apps_output_directory_h
#define femxdem_apps_output_directory_h

/**
 * @file
 * Checks at the start of a run that the places it will write to exist and
 * take files, so that an unwritable directory or a full disk is reported
 * before hours of preparation, not after.
 */

#include <deal.II/base/exceptions.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace femxdem::apps
{
  /** Creates @p directory (and its parents) and writes, flushes and removes
   *  a probe file in it; throws naming @p what (the entry) and the cause. */
  inline void
  ensure_writable_directory(const std::string &directory,
                            const std::string &what)
  {
    namespace fs          = std::filesystem;
    const std::string dir = directory.empty() ? "." : directory;
    std::error_code   ec;
    fs::create_directories(dir, ec);
    AssertThrow(!ec && fs::is_directory(dir),
                dealii::ExcMessage(
                  what + " = '" + dir + "': cannot create the directory (" +
                  (ec ? ec.message() : "not a directory") + ")"));
    const std::string probe = dir + "/.femxdem_write_probe";
    bool              ok    = false;
    {
      std::ofstream out(probe);
      out << "probe\n";
      out.close();
      ok = !out.fail();
    }
    const int error = errno;
    fs::remove(probe, ec);
    AssertThrow(ok,
                dealii::ExcMessage(what + " = '" + dir +
                                   "': cannot write files there (" +
                                   std::strerror(error) + ")"));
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
} // namespace femxdem::apps

#endif

#ifndef femxdem_dem_io_write_atomically_h
#define femxdem_dem_io_write_atomically_h

/**
 * @file
 * Files of the DEM library (and of the apps that use it without deal.II)
 * replaced atomically: the bytes go to PATH.part, which is then renamed
 * over PATH, so a reader or a killed run never sees a half-written file. A
 * failed write (a full disk, a file-size limit) removes the partial file
 * and throws a dem::Error naming it and the system's reason. A file that is
 * written row by row over a run (a time series) is an AtomicOutputFile: the
 * same .part file and rename, at commit(). The FEM side's writer
 * (fem/output_files.h, deal.II's exceptions) keeps the same temporary name and
 * contract: dem/ and fem/ do not include each other, so each side has one
 * (docs/outputs.md); tests/coupling/output_files_test.cc runs both through the
 * same cases.
 */

#include "dem/assert.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

namespace femxdem::dem
{
  /** Renames the complete file @p temporary over @p path; if that fails,
   *  removes @p temporary and throws naming both and the system's reason
   *  (and "; the partial file was removed" where the removal succeeded). */
  inline void
  rename_over(const std::string &temporary, const std::string &path)
  {
    errno               = 0;
    const int  renamed  = std::rename(temporary.c_str(), path.c_str());
    const int  rename_e = errno;
    const bool removed  = renamed != 0 && std::remove(temporary.c_str()) == 0;
    DEM_REQUIRE(renamed == 0,
                "cannot rename '"
                  << temporary << "' to '" << path << "' ("
                  << std::strerror(rename_e) << ")"
                  << (removed ? "; the partial file was removed" : ""));
  }

  inline void
  write_file_atomically(const std::string &path,
                        const char        *data,
                        const std::size_t  size)
  {
    const std::string temporary = path + ".part";
    errno                       = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(data, static_cast<std::streamsize>(size));
    out.close();
    if (!out)
      {
        const std::string reason = errno != 0 ? std::strerror(errno) : "";
        // A partial file only (never a directory of that name).
        std::error_code ignored;
        const bool      partial =
          std::filesystem::is_regular_file(temporary, ignored) &&
          std::filesystem::remove(temporary, ignored);
        DEM_REQUIRE(false,
                    "cannot write '"
                      << temporary << "'"
                      << (reason.empty() ? "" : " (" + reason + ")")
                      << (partial ? "; the partial file was removed" : ""));
      }
    rename_over(temporary, path);
  }

  inline void
  write_file_atomically(const std::string &path, const std::string &text)
  {
    write_file_atomically(path, text.data(), text.size());
  }

  /**
   * A text file written as a stream over a run and replaced atomically when
   * complete: the text goes to PATH.part, commit() renames it over PATH. A
   * failed write (check() after writing, or commit()) closes and removes the
   * partial file and throws a dem::Error "error while writing 'PATH.part'
   * (reason); the partial file was removed". A file never committed stays
   * PATH.part (a run that stopped: its readers see no PATH).
   */
  class AtomicOutputFile
  {
  public:
    explicit AtomicOutputFile(const std::string &path)
      : path(path)
      , partial(path + ".part")
      , out(partial)
    {
      DEM_REQUIRE(out, "cannot write '" << partial << "'");
    }

    /** The stream to write to; call check() after a write. */
    std::ostream &
    stream()
    {
      return out;
    }

    /** Throws (removing the partial file) if a write failed; errno is the
     *  failed write's if it was cleared before it. */
    void
    check()
    {
      if (!out)
        fail();
    }

    /** Flushes the stream to PATH.part (for a reader of the partial file,
     *  e.g. a checkpoint), then check(). A write that failed before keeps
     *  its errno. */
    void
    flush()
    {
      check();
      errno = 0;
      out.flush();
      check();
    }

    /** Closes PATH.part and renames it over PATH. A failed rename (PATH a
     *  directory, say) removes PATH.part and throws naming both and the
     *  system's reason, as write_file_atomically(). */
    void
    commit()
    {
      check();
      errno = 0;
      out.close();
      check();
      rename_over(partial, path);
    }

    const std::string &
    partial_path() const
    {
      return partial;
    }

  private:
    [[noreturn]] void
    fail()
    {
      const std::string reason =
        errno != 0 ? " (" + std::string(std::strerror(errno)) + ")" : "";
      out.close();
      std::remove(partial.c_str());
      DEM_REQUIRE(false,
                  "error while writing '" << partial << "'" << reason
                                          << "; the partial file was removed");
      std::abort(); // not reached
    }

    std::string   path;
    std::string   partial;
    std::ofstream out;
  };
} // namespace femxdem::dem

#endif

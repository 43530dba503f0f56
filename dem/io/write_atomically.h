#ifndef femxdem_dem_io_write_atomically_h
#define femxdem_dem_io_write_atomically_h

/**
 * @file
 * Files of the DEM library (and of the apps that use it without deal.II)
 * replaced atomically: the bytes go to PATH.part, which is then renamed
 * over PATH, so a reader or a killed run never sees a half-written file. A
 * failed write (a full disk, a file-size limit) removes the partial file
 * and throws a dem::Error naming it and the system's reason. (fem/ has its
 * own, fem::write_atomically, with deal.II's exceptions: dem/ and fem/ do
 * not include each other.)
 */

#include "dem/assert.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace femxdem::dem
{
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
    errno              = 0;
    const int renamed  = std::rename(temporary.c_str(), path.c_str());
    const int rename_e = errno;
    if (renamed != 0)
      std::remove(temporary.c_str());
    DEM_REQUIRE(renamed == 0,
                "cannot rename '" << temporary << "' to '" << path << "' ("
                                  << std::strerror(rename_e) << ")");
  }

  inline void
  write_file_atomically(const std::string &path, const std::string &text)
  {
    write_file_atomically(path, text.data(), text.size());
  }
} // namespace femxdem::dem

#endif

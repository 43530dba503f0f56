#ifndef femxdem_fem_paths_h
#define femxdem_fem_paths_h

/**
 * @file
 * The one rule for paths named in a .prm (README, "Paths"): a relative path
 * is relative to the folder of the .prm that names it, whatever the working
 * directory; an absolute one is kept. Used by the mesh reader, the RVE
 * material's sample files and the apps' output entries.
 */
#include <filesystem>
#include <string>

namespace femxdem::fem
{
  /** @p path joined to @p base (the .prm's folder, absolute where the apps
   *  call it) when it is relative, lexically normalised ("a/../b" is "b",
   *  also when a is a symbolic link); an absolute @p path is returned as
   *  given, and an empty one stays empty. */
  inline std::string
  resolve_path(const std::string &base, const std::string &path)
  {
    if (path.empty() || std::filesystem::path(path).is_absolute())
      return path;
    return (std::filesystem::path(base) / path).lexically_normal().string();
  }
} // namespace femxdem::fem

#endif

#ifndef femxdem_fem_paths_h
#define femxdem_fem_paths_h

/**
 * @file
 * The one rule for paths named in a .prm (README, "Paths"): a relative path
 * is relative to the folder of the .prm that names it, whatever the working
 * directory; an absolute one is kept. Used by the mesh reader, the RVE
 * material's sample files and the apps' output entries.
 */
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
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

  /** The index of a numbered output file: @p name is @p prefix, 4 or more
   *  digits (the index), an optional ".<rank>", then one of @p extensions
   *  (solution_0003.0.vtu, gauss_points_0003.h5, rve_…_2_0005.vtu);
   *  nothing if it is not such a name. */
  inline std::optional<std::uint64_t>
  numbered_file_index(const std::string           &name,
                      const std::string           &prefix,
                      const std::set<std::string> &extensions)
  {
    if (name.rfind(prefix, 0) != 0)
      return std::nullopt;
    const auto digit = [&](const std::size_t k) {
      return k < name.size() &&
             std::isdigit(static_cast<unsigned char>(name[k]));
    };
    std::size_t i = prefix.size();
    while (digit(i))
      ++i;
    const std::size_t digits = i - prefix.size();
    if (digits < 4 || digits > 18 || i >= name.size() || name[i] != '.')
      return std::nullopt;
    const std::uint64_t index = std::stoull(name.substr(prefix.size(), digits));
    std::size_t         j     = i + 1;
    if (digit(j))
      {
        while (digit(j))
          ++j;
        if (j >= name.size() || name[j] != '.')
          return std::nullopt;
        i = j;
      }
    if (extensions.count(name.substr(i + 1)) == 0)
      return std::nullopt;
    return index;
  }
} // namespace femxdem::fem

#endif

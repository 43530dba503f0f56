#ifndef femxdem_apps_parameter_file_h
#define femxdem_apps_parameter_file_h

/**
 * @file
 * Reading a user's .prm file, for every app: the checks deal.II's
 * ParameterHandler::parse_input() does not make, each refusal naming the
 * file (and the line):
 *  - the path exists and is a regular file (not a directory);
 *  - the file sets at least one entry: an empty file (or one of comments
 *    only) would silently run every default;
 *  - no entry is set twice in the same subsection (deal.II keeps the last
 *    value without a word): both line numbers are named;
 *  - a UTF-8 byte-order mark (written by some Windows editors) is skipped.
 * Keywords are matched case-insensitively and trimmed lines ending in a
 * backslash continue on the next line, as in deal.II. A file with `include`
 * lines is not checked for duplicates across the included files (an
 * include counts as setting entries).
 */

#include "fem/parameters.h"
#include "fem/paths.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace femxdem::apps
{
  /** The text of @p file after the checks above (BOM removed). */
  inline std::string
  checked_parameter_text(const std::string &file)
  {
    using dealii::ExcMessage;
    namespace fs = std::filesystem;
    AssertThrow(fs::exists(file),
                ExcMessage("parameter file '" + file + "' does not exist"));
    AssertThrow(!fs::is_directory(file),
                ExcMessage("parameter file '" + file +
                           "' is a directory; give a .prm file"));
    AssertThrow(fs::is_regular_file(file),
                ExcMessage("parameter file '" + file +
                           "' is not a regular file; give a .prm file"));
    std::ifstream in(file, std::ios::binary);
    AssertThrow(in, ExcMessage("cannot read parameter file '" + file + "'"));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    if (text.rfind("\xEF\xBB\xBF", 0) == 0)
      text.erase(0, 3);

    std::map<std::string, unsigned int> first_line; // "a/b/key" -> line
    unsigned int                        n_set = 0;
    for (const auto &st : femxdem::fem::prm_statements(text))
      {
        ++n_set; // an include sets the entries of another file
        if (st.include)
          continue; // (not checked for duplicates across files here)
        // Entries replaced by another are named with their replacement
        // rather than refused as unknown.
        const std::string key = st.name.substr(st.name.rfind('/') + 1);
        for (const char *old :
             {"Envelope M", "Envelope p_t", "Envelope p_c", "Envelope n"})
          AssertThrow(key != old,
                      ExcMessage("parameter file '" + file + "', line " +
                                 std::to_string(st.line) + ": '" + st.name +
                                 "' is no longer an entry: the eq-27 "
                                 "envelope is one entry, 'Strength envelope "
                                 "= M, p_t, p_c, n' (since 2026-12-17)"));
        const auto [it, inserted] = first_line.emplace(st.name, st.line);
        AssertThrow(inserted,
                    ExcMessage("parameter file '" + file + "', line " +
                               std::to_string(st.line) + ": '" + st.name +
                               "' is already set on line " +
                               std::to_string(it->second) +
                               "; set each entry once"));
      }
    AssertThrow(n_set > 0,
                ExcMessage("parameter file '" + file +
                           "' sets no entry (empty?); a run of every default "
                           "is refused: set at least one entry"));
    return text;
  }

  /** Parses @p file into @p prm after checked_parameter_text(). */
  inline void
  read_parameter_file(dealii::ParameterHandler &prm, const std::string &file)
  {
    std::istringstream in(checked_parameter_text(file));
    prm.parse_input(in, file);
  }

  /** The folder of @p file, absolute (relative paths in it start there). */
  inline std::string
  folder_of(const std::string &file)
  {
    return std::filesystem::absolute(file).parent_path().lexically_normal();
  }

  /** Every path a .prm names, input or output, is relative to the .prm's
   *  folder, whatever the working directory (README, "Paths"): the entries
   *  @p entries ("Subsection/Key"; a single path each) of @p prm, read from
   *  @p file, that hold a relative path are made absolute against that
   *  folder. Empty values stay empty. */
  inline void
  resolve_relative_paths(dealii::ParameterHandler       &prm,
                         const std::string              &file,
                         const std::vector<std::string> &entries)
  {
    const std::string base = folder_of(file);
    for (const std::string &entry : entries)
      {
        const std::vector<std::string> parts =
          dealii::Utilities::split_string_list(entry, '/');
        for (std::size_t i = 0; i + 1 < parts.size(); ++i)
          prm.enter_subsection(parts[i]);
        const std::string value = prm.get(parts.back());
        if (value != fem::resolve_path(base, value))
          prm.set(parts.back(), fem::resolve_path(base, value));
        for (std::size_t i = 0; i + 1 < parts.size(); ++i)
          prm.leave_subsection();
      }
  }

  /** Sets Output/Directory of @p prm to @p directory (a command-line
   *  --output, relative to the working directory as command-line paths
   *  are), made absolute. */
  inline void
  set_output_directory(dealii::ParameterHandler &prm,
                       const std::string        &directory)
  {
    prm.enter_subsection("Output");
    prm.set("Directory",
            std::filesystem::absolute(directory).lexically_normal().string());
    prm.leave_subsection();
  }
} // namespace femxdem::apps

#endif

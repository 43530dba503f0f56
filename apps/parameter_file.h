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

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <cctype>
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

    std::vector<std::string>            path;       // open subsections
    std::map<std::string, unsigned int> first_line; // "a/b/key" -> line
    std::istringstream                  lines(text);
    std::string                         line, logical;
    unsigned int                        number = 0, start = 0, n_set = 0;
    while (std::getline(lines, line))
      {
        ++number;
        if (logical.empty())
          start = number;
        line = dealii::Utilities::trim(line);
        if (!line.empty() && line.back() == '\\')
          {
            logical += line.substr(0, line.size() - 1);
            continue;
          }
        logical += line;
        std::string l = logical.substr(0, logical.find('#'));
        logical.clear();
        l = dealii::Utilities::trim(l);
        std::string lower = l;
        for (char &c : lower)
          c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        auto keyword = [&](const std::string &k) {
          return lower.size() > k.size() &&
                 lower.compare(0, k.size(), k) == 0 &&
                 (lower[k.size()] == ' ' || lower[k.size()] == '\t');
        };
        if (keyword("subsection"))
          path.push_back(dealii::Utilities::trim(l.substr(10)));
        else if (lower == "end" && !path.empty())
          path.pop_back();
        else if (keyword("include"))
          ++n_set; // entries of another file: counted, not checked here
        else if (keyword("set"))
          {
            const auto  eq  = l.find('=');
            std::string key = dealii::Utilities::trim(
              l.substr(3,
                       eq == std::string::npos ? std::string::npos : eq - 3));
            std::string name;
            for (const auto &s : path)
              name += s + "/";
            name += key;
            const auto [it, inserted] = first_line.emplace(name, start);
            AssertThrow(inserted,
                        ExcMessage("parameter file '" + file + "', line " +
                                   std::to_string(start) + ": '" + name +
                                   "' is already set on line " +
                                   std::to_string(it->second) +
                                   "; set each entry once"));
            ++n_set;
          }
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
} // namespace femxdem::apps

#endif

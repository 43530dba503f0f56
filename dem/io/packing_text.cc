#include "dem/io/packing_text.h"

#include "dem/assert.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace femxdem::dem
{
  Packing
  read_packing_text(const std::string &file_name)
  {
    std::ifstream in(file_name);
    DEM_REQUIRE(in, "cannot open packing file '" << file_name << "'");
    Packing     packing;
    bool        have_cell = false;
    std::string line;
    std::size_t line_number = 0;
    while (std::getline(in, line))
      {
        ++line_number;
        const std::size_t hash = line.find('#');
        if (hash != std::string::npos)
          line.erase(hash);
        std::istringstream words(line);
        std::string        first;
        if (!(words >> first))
          continue;
        std::vector<double> values;
        auto parse = [&](const std::string &word) {
          char        *end = nullptr;
          const double x   = std::strtod(word.c_str(), &end);
          DEM_REQUIRE(end != word.c_str() && *end == '\0',
                      "packing file '" << file_name << "', line " << line_number
                                       << ": '" << word << "' is not a number");
          DEM_REQUIRE(std::isfinite(x),
                      "packing file '" << file_name << "', line " << line_number
                                       << ": value '" << word
                                       << "' is not finite");
          values.push_back(x);
        };
        const bool is_cell = first == "cell";
        if (!is_cell)
          parse(first);
        std::string word;
        while (words >> word)
          parse(word);
        if (is_cell)
          {
            DEM_REQUIRE(!have_cell, "packing file '" << file_name << "', line "
                                                     << line_number
                                                     << ": second 'cell' line");
            DEM_REQUIRE(values.size() == 9,
                        "packing file '" << file_name << "', line "
                                         << line_number << ": 'cell' needs 9 "
                                         << "numbers, found " << values.size());
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c)
                packing.h(r, c) = values[3 * r + c];
            DEM_REQUIRE(packing.h.determinant() > 0.,
                        "packing file '" << file_name << "', line "
                                         << line_number << ": cell volume "
                                         << packing.h.determinant()
                                         << " m^3 is not positive");
            have_cell = true;
            continue;
          }
        DEM_REQUIRE(values.size() == 4,
                    "packing file '" << file_name << "', line " << line_number
                                     << ": expected 'x y z radius', found "
                                     << values.size() << " numbers");
        DEM_REQUIRE(values[3] > 0.,
                    "packing file '" << file_name << "', line " << line_number
                                     << ": radius " << values[3]
                                     << " is not positive");
        packing.positions.emplace_back(values[0], values[1], values[2]);
        packing.radii.push_back(values[3]);
      }
    DEM_REQUIRE(have_cell,
                "packing file '" << file_name << "' has no 'cell' line");
    DEM_REQUIRE(!packing.radii.empty(),
                "packing file '" << file_name << "' has no particles");
    return packing;
  }

  void
  write_packing_text(const std::string &file_name, const Packing &packing)
  {
    const std::string temporary = file_name + ".part";
    {
      std::ofstream out(temporary);
      DEM_REQUIRE(out, "cannot write '" << temporary << "'");
      out << "# femxdem packing 1\n# cell: H row by row [m]; then x y z "
             "radius [m]\ncell";
      out << std::setprecision(17);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          out << ' ' << packing.h(r, c);
      out << '\n';
      for (std::size_t i = 0; i < packing.radii.size(); ++i)
        out << packing.positions[i][0] << ' ' << packing.positions[i][1] << ' '
            << packing.positions[i][2] << ' ' << packing.radii[i] << '\n';
      out.close();
      DEM_REQUIRE(out, "error while writing '" << temporary << "'");
    }
    DEM_REQUIRE(std::rename(temporary.c_str(), file_name.c_str()) == 0,
                "cannot rename '" << temporary << "' to '" << file_name << "'");
  }

  Packing
  packing_of(const RveState &state)
  {
    Packing packing;
    packing.h = state.cell.h;
    for (std::size_t i = 0; i < state.particles.size(); ++i)
      {
        packing.positions.push_back(state.cell.h
                                    * state.particles.reduced_position[i]);
        packing.radii.push_back(state.particles.radius[i]);
      }
    return packing;
  }
} // namespace femxdem::dem

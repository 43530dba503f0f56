#include "dem/io/packing_text.h"

#include "dem/assert.h"
#include "dem/io/write_atomically.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <utility>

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
    std::vector<std::size_t> sphere_lines;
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
        auto                parse = [&](const std::string &word) {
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
            DEM_REQUIRE(!have_cell,
                        "packing file '" << file_name << "', line "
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
        sphere_lines.push_back(line_number);
      }
    DEM_REQUIRE(have_cell,
                "packing file '" << file_name << "' has no 'cell' line");
    DEM_REQUIRE(!packing.radii.empty(),
                "packing file '" << file_name << "' has no particles");
    // Spheres more than half a cell outside it (a unit or sign slip), and
    // spheres at the position of another (a duplicated line: the pair would
    // overlap completely and blow the RVE up at step 0).
    const Eigen::Matrix3d h_inverse = packing.h.inverse();
    std::map<std::array<long long, 3>, std::size_t> seen;
    for (std::size_t i = 0; i < packing.positions.size(); ++i)
      {
        const Eigen::Vector3d s = h_inverse * packing.positions[i];
        DEM_REQUIRE(s.minCoeff() >= -0.5 && s.maxCoeff() < 1.5,
                    "packing file '"
                      << file_name << "', line " << sphere_lines[i]
                      << ": sphere at (" << packing.positions[i][0] << ", "
                      << packing.positions[i][1] << ", "
                      << packing.positions[i][2]
                      << ") m lies outside its cell (reduced coordinates "
                      << s[0] << ", " << s[1] << ", " << s[2]
                      << "; a periodic packing has them in [0, 1))");
        std::array<long long, 3> key;
        for (int d = 0; d < 3; ++d)
          key[d] = std::llround((s[d] - std::floor(s[d])) * 1e9) % 1000000000;
        const auto [it, fresh] = seen.emplace(key, i);
        DEM_REQUIRE(fresh,
                    "packing file '"
                      << file_name << "', line " << sphere_lines[i]
                      << ": sphere at the position of the one "
                         "on line "
                      << sphere_lines[it->second] << " (a duplicated line?)");
      }
    return packing;
  }

  void
  write_packing_text(const std::string &file_name, const Packing &packing)
  {
    std::ostringstream out;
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
    write_file_atomically(file_name, out.str());
  }

  void
  sort_packing_spatially(Packing &packing, const double bin_size)
  {
    DEM_REQUIRE(bin_size > 0., "bin size " << bin_size << " must be positive");
    const Eigen::Matrix3d h_inverse = packing.h.inverse();
    const Eigen::Vector3d widths(packing.h.col(0).norm(),
                                 packing.h.col(1).norm(),
                                 packing.h.col(2).norm());
    const std::size_t     n = packing.radii.size();
    std::vector<std::pair<std::uint64_t, std::size_t>> order(n);
    for (std::size_t i = 0; i < n; ++i)
      {
        Eigen::Vector3d s = h_inverse * packing.positions[i];
        s -= s.array().floor().matrix();
        std::uint64_t key = 0;
        for (int d = 2; d >= 0; --d)
          {
            const auto bins = static_cast<std::uint64_t>(
              std::max(1.0, std::floor(widths[d] / bin_size)));
            key =
              key * bins +
              std::min<std::uint64_t>(static_cast<std::uint64_t>(s[d] * bins),
                                      bins - 1);
          }
        order[i] = {key, i};
      }
    std::sort(order.begin(), order.end());
    Packing sorted;
    sorted.h = packing.h;
    for (const auto &entry : order)
      {
        sorted.positions.push_back(packing.positions[entry.second]);
        sorted.radii.push_back(packing.radii[entry.second]);
      }
    packing = std::move(sorted);
  }

  Packing
  tile_packing(const Packing &packing, const unsigned int copies)
  {
    DEM_REQUIRE(copies >= 1, "tile copies must be >= 1");
    Packing tiled;
    tiled.h = copies * packing.h;
    for (unsigned int k = 0; k < copies; ++k)
      for (unsigned int j = 0; j < copies; ++j)
        for (unsigned int i = 0; i < copies; ++i)
          for (std::size_t p = 0; p < packing.radii.size(); ++p)
            {
              tiled.positions.push_back(packing.positions[p] +
                                        packing.h * Eigen::Vector3d(i, j, k));
              tiled.radii.push_back(packing.radii[p]);
            }
    return tiled;
  }

  Packing
  packing_of(const RveState &state)
  {
    Packing packing;
    packing.h = state.cell.h;
    for (std::size_t i = 0; i < state.particles.size(); ++i)
      {
        packing.positions.push_back(state.cell.h *
                                    state.particles.reduced_position[i]);
        packing.radii.push_back(state.particles.radius[i]);
      }
    return packing;
  }
} // namespace femxdem::dem

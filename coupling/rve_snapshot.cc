#include "coupling/rve_snapshot.h"

#include <iomanip>
#include <sstream>
#include <vector>

namespace femxdem::coupling
{
  std::string
  rve_snapshot_vtu(const dem::RveState &state)
  {
    // Particles as vertices (radius, force) and intact bonds as lines
    // (bonds across the periodic boundary are left out of the picture).
    const auto              &pa = state.particles;
    const auto              &st = state;
    std::vector<std::size_t> bond_pairs;
    std::vector<double>      bond_force;
    for (std::size_t k = 0; k < st.pairs.size(); ++k)
      {
        const std::int32_t b = st.pairs.bond[k];
        if (b == dem::no_bond || !st.bonds.intact[b] ||
            st.pairs.image_shift[k].squaredNorm() != 0)
          continue;
        bond_pairs.push_back(dem::key_first(st.pairs.keys[k]));
        bond_pairs.push_back(dem::key_second(st.pairs.keys[k]));
        bond_force.push_back(st.bonds.history[b].normal_force);
      }
    const std::size_t  n_p = pa.size(), n_b = bond_force.size();
    std::ostringstream vtu;
    vtu
      << std::setprecision(10)
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << n_p
      << "\" NumberOfCells=\"" << n_p + n_b
      << "\">\n<Points>\n<DataArray type=\"Float64\" "
      << "NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n_p; ++i)
      vtu << pa.position[i](0) << ' ' << pa.position[i](1) << ' '
          << pa.position[i](2) << '\n';
    vtu << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" "
        << "Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n_p; ++i)
      vtu << i << '\n';
    for (std::size_t b = 0; b < n_b; ++b)
      vtu << bond_pairs[2 * b] << ' ' << bond_pairs[2 * b + 1] << '\n';
    vtu
      << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n_p; ++i)
      vtu << i + 1 << '\n';
    for (std::size_t b = 0; b < n_b; ++b)
      vtu << n_p + 2 * (b + 1) << '\n';
    vtu
      << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n_p; ++i)
      vtu << "1\n";
    for (std::size_t b = 0; b < n_b; ++b)
      vtu << "3\n";
    vtu << "</DataArray>\n</Cells>\n<PointData Scalars=\"radius\">\n<DataArray "
        << "type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n_p; ++i)
      vtu << pa.radius[i] << '\n';
    vtu << "</DataArray>\n<DataArray type=\"Float64\" Name=\"force\" "
        << "NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n_p; ++i)
      vtu << pa.force[i](0) << ' ' << pa.force[i](1) << ' ' << pa.force[i](2)
          << '\n';
    vtu
      << "</DataArray>\n</PointData>\n<CellData Scalars=\"bond_normal_force\">\n"
      << "<DataArray type=\"Float64\" Name=\"bond_normal_force\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n_p; ++i)
      vtu << "0\n";
    for (std::size_t b = 0; b < n_b; ++b)
      vtu << bond_force[b] << '\n';
    vtu
      << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    return vtu.str();
  }
} // namespace femxdem::coupling

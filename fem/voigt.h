#ifndef femxdem_fem_voigt_h
#define femxdem_fem_voigt_h

/**
 * @file
 * The one Voigt order of femxdem's outputs, in fem/: xx, yy, zz, yz, xz, xy
 * (components 0..5), the order of the DEM engine's conventions header
 * (fem/ does not include it; coupling/ checks that the two agree). Used for
 * the cell fields of the VTU
 * output (stress_<c>, strain_<c>), the stress columns of the Gauss-point
 * HDF5 files (datasets stress_<c>, written in this order) and the RVE probe
 * tangent.
 */

#include <array>

namespace femxdem::fem
{
  /** Index pairs (i, j) of the six Voigt components. */
  inline constexpr std::array<std::array<unsigned int, 2>, 6> voigt_pairs = {
    {{{0, 0}}, {{1, 1}}, {{2, 2}}, {{1, 2}}, {{0, 2}}, {{0, 1}}}};

  /** Their names: "xx", "yy", "zz", "yz", "xz", "xy". */
  inline constexpr std::array<const char *, 6> voigt_names = {
    {"xx", "yy", "zz", "yz", "xz", "xy"}};
} // namespace femxdem::fem

#endif

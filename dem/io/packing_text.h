#ifndef femxdem_dem_io_packing_text_h
#define femxdem_dem_io_packing_text_h

/**
 * @file
 * Plain-text sphere packings, so users can bring their own (issue: samples
 * importable from "x y z radius, plus the cell"). Format (SI units, '#'
 * starts a comment):
 * @code
 * # femxdem packing 1
 * cell  h00 h01 h02  h10 h11 h12  h20 h21 h22   # H row by row, columns = base
 * vectors [m] x y z radius                                  # one sphere per
 * line [m]
 * @endcode
 */

#include "dem/rve.h"

#include <string>
#include <vector>

namespace femxdem::dem
{
  /** A packing as read from or written to a text file. */
  struct Packing
  {
    Eigen::Matrix3d              h = Eigen::Matrix3d::Identity();
    std::vector<Eigen::Vector3d> positions;
    std::vector<double>          radii;
  };

  /**
   * Read @p file_name. Throws dem::Error naming the file, the line and the
   * offending value for a missing cell, a malformed line, a non-finite
   * number or a non-positive radius.
   */
  Packing
  read_packing_text(const std::string &file_name);

  /**
   * Write @p packing to @p file_name with full precision, through a
   * temporary file renamed at the end (never a half-written file).
   */
  void
  write_packing_text(const std::string &file_name, const Packing &packing);

  /**
   * Renumber the spheres of @p packing in the order of bins of side about
   * @p bin_size (z, then y, then x; positions wrapped into the cell), so that
   * spatial neighbours are close in memory (faster contact loops).
   */
  void
  sort_packing_spatially(Packing &packing, const double bin_size);

  /** @p packing repeated @p copies times along each base vector. */
  Packing
  tile_packing(const Packing &packing, const unsigned int copies);

  /** Packing (Cartesian positions, radii, cell) of an RVE state. */
  Packing
  packing_of(const RveState &state);
} // namespace femxdem::dem

#endif

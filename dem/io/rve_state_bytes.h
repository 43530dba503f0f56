#ifndef femxdem_dem_io_rve_state_bytes_h
#define femxdem_dem_io_rve_state_bytes_h
/**
 * @file
 * Exact binary image of an RveState as a byte buffer (checkpoints of the
 * FEM x DEM coupling: thousands of RVEs per file, so one blob each rather
 * than an HDF5 group each). Every field is copied bit for bit; a state read
 * back compares equal and continues identically. Layout: magic
 * "FXDRVE03", then each array as (uint64 count, raw elements) in a fixed
 * order, then the scalars, the measurements and the energy accounts
 * ("FXDRVE01" images, without the accounts, are still read). A state whose
 * law keeps its own pair history (PairList::law_history) is "FXDRVE04":
 * the same, then that array. Machine-endian
 * (checkpoints are for restarts on the same kind of machine). No HDF5, no
 * allocation beyond the buffer.
 */
#include "dem/rve_state.h"

#include <cstddef>
#include <vector>

namespace femxdem::dem
{
  /** Append the image of @p state to @p bytes. */
  void
  append_rve_state_bytes(const RveState &state, std::vector<char> &bytes);

  /** Bytes the energy accounts take at the end of an image (what a
   *  version-01 image lacks). */
  std::size_t
  energy_accounts_image_size();

  /** Read an image starting at @p position (advanced past it). Throws
   *  dem::Error if the buffer is too short or the magic is wrong. */
  RveState
  read_rve_state_bytes(const std::vector<char> &bytes, std::size_t &position);
} // namespace femxdem::dem
#endif

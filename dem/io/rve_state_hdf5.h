#ifndef femxdem_dem_io_rve_state_hdf5_h
#define femxdem_dem_io_rve_state_hdf5_h

/**
 * @file
 * Exact HDF5 storage of a whole RVE state (target femxdem_dem_io, the only
 * part of dem/ that links HDF5). Every field of dem::RveState is written
 * bit for bit, so a state read back compares equal to the one written and
 * continues identically (samples of the RVE mode, checkpoints of the
 * FEM x DEM coupling). The contact parameters and free-form metadata
 * (seed, preparation, ...) are stored as attributes.
 *
 * Layout (format "femxdem-rve-state", version 1): groups /particles, /cell,
 * /pairs, /bonds, /bookkeeping, /measurements, /parameters; N x 3 arrays for
 * vectors, 3 x 3 for matrices, row-major.
 */

#include "dem/contact_parameters.h"
#include "dem/rve_state.h"

#include <map>
#include <string>

namespace femxdem::dem
{
  /** Version written by write_rve_state_hdf5 and accepted on reading. 2:
   *  the contact law and its grain elasticity are stored (parameters
   *  contact_law, young_modulus, poisson_ratio); version 1 files (without
   *  them, written before there was a choice of law) are read as the bonded
   *  law. */
  inline constexpr int rve_state_format_version = 2;
  /** The oldest version still read. */
  inline constexpr int rve_state_oldest_format_version = 1;

  /** What is stored besides the state. */
  struct RveStateFileContents
  {
    RveState                           state;
    ContactParameters                  parameters;
    std::map<std::string, std::string> metadata;
  };

  /**
   * Write @p state, @p parameters and @p metadata to @p file_name through
   * `<file_name>.part`, renamed when complete: a crash never leaves a
   * half-written file under the final name.
   */
  void
  write_rve_state_hdf5(const std::string                        &file_name,
                       const RveState                           &state,
                       const ContactParameters                  &parameters,
                       const std::map<std::string, std::string> &metadata = {});

  /**
   * Read a file written by write_rve_state_hdf5. Throws dem::Error naming
   * the file and the dataset for a missing file, a file of another format or
   * version, a missing dataset, inconsistent array sizes or non-finite
   * particle data.
   */
  RveStateFileContents
  read_rve_state_hdf5(const std::string &file_name);
} // namespace femxdem::dem

#endif

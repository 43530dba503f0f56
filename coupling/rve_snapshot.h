#ifndef femxdem_coupling_rve_snapshot_h
#define femxdem_coupling_rve_snapshot_h

/**
 * @file
 * The particle snapshot of an RVE state as a VTK XML unstructured grid
 * (ParaView-readable text): particles as vertices with their radius [m]
 * and force [N], intact bonds as lines with their normal force [N]
 * (compression positive, the bond law's sign; bonds across the periodic
 * boundary are left out of the picture). The RVE history points of a
 * FEM x DEM run write one every Snapshot every commits
 * (rve_history/rve_<cell>_<q>_NNNN.vtu).
 */

#include "dem/rve_state.h"

#include <string>

namespace femxdem::coupling
{
  /** The VTU text of @p state. */
  std::string
  rve_snapshot_vtu(const dem::RveState &state);
} // namespace femxdem::coupling

#endif

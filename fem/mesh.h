/**
 * @file fem/mesh.h
 * Creates the coarse mesh of a boundary-value problem (box, cylinder or a
 * Gmsh file), applies material/boundary id regions and the optional random
 * distortion on the coarse mesh (so that refinement and repartitioning keep
 * them), then refines globally. Lengths in m.
 */
#ifndef FEMXDEM_FEM_MESH_H
#define FEMXDEM_FEM_MESH_H

#include "fem/parameters.h"

#include <deal.II/distributed/tria.h>

namespace femxdem::fem
{
  /** @p input_directory resolves a relative Mesh/File. */
  void
  create_mesh(const MeshParameters                    &parameters,
              const std::string                       &input_directory,
              parallel::distributed::Triangulation<3> &triangulation);

  /** Stable 64-bit key of a cell (FNV-1a of its CellId): the same on every
   *  partition, used to seed per-point data. */
  std::uint64_t
  stable_cell_key(const CellId &id);
} // namespace femxdem::fem

#endif

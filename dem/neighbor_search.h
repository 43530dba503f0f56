#ifndef femxdem_dem_neighbor_search_h
#define femxdem_dem_neighbor_search_h

/**
 * @file
 * Periodic linked-cell neighbour search in reduced coordinates (STYLE 4).
 * Bins of size >= the largest interaction range in the perpendicular width
 * of the (possibly sheared) cell, so that the 27-bin stencil finds every
 * pair; at least 3 bins per direction, else an O(N^2) minimum-image search;
 * at most max(27, 8 N) bins (a cell stretched far beyond its particles gets
 * larger bins, not more of them).
 */

#include "dem/particles.h"
#include "dem/periodic_cell.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace femxdem::dem
{
  /** A pair found by the search: key (i < j) and image shift of j. */
  struct PairCandidate
  {
    std::uint64_t   key;
    Eigen::Vector3d image_shift;
  };

  /**
   * Linked-cell search with reusable buffers (no allocation once the buffers
   * have grown to the size of the system).
   */
  class NeighborSearch
  {
  public:
    /**
     * All pairs with |x_j + H k - x_i| < R_i + R_j + @p skin, sorted by key.
     * @pre reduced positions are wrapped into [0, 1).
     */
    void
    find_pairs(const ParticleArrays       &particles,
               const PeriodicCell         &cell,
               const double                skin,
               std::vector<PairCandidate> &pairs);

    /** True if the last find_pairs used linked cells (not O(N^2)). */
    bool
    used_cells() const
    {
      return cells_used;
    }

    /** The number of bins of the last linked-cell search (at most
     *  max(27, 8 N)). */
    std::size_t
    bin_count() const
    {
      return head.size();
    }

  private:
    std::vector<std::int32_t> head;
    std::vector<std::int32_t> next;
    std::vector<std::int32_t> bin_of;
    bool                      cells_used = false;
  };

  /** O(N^2) minimum-image reference search (tests, tiny systems). */
  void
  find_pairs_brute_force(const ParticleArrays       &particles,
                         const PeriodicCell         &cell,
                         const double                skin,
                         std::vector<PairCandidate> &pairs);
} // namespace femxdem::dem

#endif

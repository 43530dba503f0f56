#ifndef femxdem_dem_contact_list_h
#define femxdem_dem_contact_list_h

/**
 * @file
 * Persistent interaction lists.
 *
 * PairList: the Verlet list, i.e. every pair closer than R1 + R2 + skin at
 * the last neighbour rebuild PLUS every pair with an intact bond, sorted by
 * pair_key(i, j) (i < j), each with its periodic image shift, the contact
 * normal of the previous step and the particle-interaction history. After a
 * rebuild the old and new lists are merged in linear time, keeping history.
 *
 * BondList: bonds, created once at installation (spec 1.8) and only ever
 * broken, never re-formed, so a neighbour rebuild cannot lose one (LAMMPS BPM
 * with fix bond/history). Sorted by key as well.
 */

#include "dem/laws/bonded_rolling_twisting.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace femxdem::dem
{
  /** Key of the pair (i, j), i < j; sorting keys sorts by i, then j. */
  inline std::uint64_t
  pair_key(const std::uint32_t i, const std::uint32_t j)
  {
    return (static_cast<std::uint64_t>(i) << 32) | j;
  }
  inline std::uint32_t
  key_first(const std::uint64_t key)
  {
    return static_cast<std::uint32_t>(key >> 32);
  }
  inline std::uint32_t
  key_second(const std::uint64_t key)
  {
    return static_cast<std::uint32_t>(key & 0xffffffffu);
  }

  /** No bond: value of PairList::bond for an unbonded pair. */
  inline constexpr std::int32_t no_bond = -1;

  /** The Verlet pair list with per-pair history (structure of arrays). */
  struct PairList
  {
    std::vector<std::uint64_t> keys;
    /** Periodic image of particle 2: x2 + H shift, integer-valued [-]. */
    std::vector<Eigen::Vector3d> image_shift;
    /** Contact normal of the previous step. */
    std::vector<Eigen::Vector3d>        normal;
    std::vector<ParticleContactHistory> history;
    /** Index into BondList of the intact bond of this pair, or no_bond. */
    std::vector<std::int32_t> bond;
    /** Total force on particle 2 in the last step (0 if inactive) [N]. */
    std::vector<Eigen::Vector3d> force;
    /** The law's own history (lanes::LawHistorySize; empty for a law that
     *  keeps only the sliders' history): law_history_size(law) values per
     *  pair, pair k's from k x that size, in the order of the law's
     *  law_history_names [their units]. */
    std::vector<double> law_history;

    std::size_t
    size() const
    {
      return keys.size();
    }

    void
    clear()
    {
      keys.clear();
      image_shift.clear();
      normal.clear();
      history.clear();
      bond.clear();
      force.clear();
      law_history.clear();
    }

    bool
    operator==(const PairList &other) const
    {
      return keys == other.keys && image_shift == other.image_shift &&
             normal == other.normal && history == other.history &&
             bond == other.bond && force == other.force &&
             law_history == other.law_history;
    }
  };

  /** Persistent bonds (structure of arrays). */
  struct BondList
  {
    std::vector<std::uint64_t>  keys;
    std::vector<BondProperties> properties;
    std::vector<BondHistory>    history;
    /** 1 while intact, 0 once broken (never re-formed). */
    std::vector<std::uint8_t> intact;
    std::size_t               n_intact = 0;

    std::size_t
    size() const
    {
      return keys.size();
    }

    std::size_t
    n_broken() const
    {
      return keys.size() - n_intact;
    }

    bool
    operator==(const BondList &other) const
    {
      if (!(keys == other.keys && history == other.history &&
            intact == other.intact && n_intact == other.n_intact &&
            properties.size() == other.properties.size()))
        return false;
      for (std::size_t b = 0; b < properties.size(); ++b)
        if (!fields_equal(properties[b], other.properties[b]))
          return false;
      return true;
    }
  };
} // namespace femxdem::dem

#endif

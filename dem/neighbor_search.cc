#include "dem/neighbor_search.h"

#include "dem/assert.h"
#include "dem/contact_list.h"

#include <algorithm>
#include <cmath>

namespace femxdem::dem
{
  namespace
  {
    double
    max_radius(const ParticleArrays &particles)
    {
      double r = 0.;
      for (const double ri : particles.radius)
        r = std::max(r, ri);
      return r;
    }

    void
    sort_segment(std::vector<PairCandidate> &pairs, const std::size_t begin)
    {
      std::sort(pairs.begin() + begin,
                pairs.end(),
                [](const PairCandidate &a, const PairCandidate &b) {
                  return a.key < b.key;
                });
    }
  } // namespace

  void
  find_pairs_brute_force(const ParticleArrays       &particles,
                         const PeriodicCell         &cell,
                         const double                skin,
                         std::vector<PairCandidate> &pairs)
  {
    pairs.clear();
    const std::size_t     n      = particles.size();
    const double          range  = 2. * max_radius(particles) + skin;
    const Eigen::Vector3d widths = cell.perpendicular_widths();
    DEM_REQUIRE(widths.minCoeff() > 2. * range,
                "periodic cell too small: perpendicular width "
                  << widths.minCoeff() << " m is below twice the interaction "
                  << "range " << range << " m");
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        {
          Eigen::Vector3d ds =
            particles.reduced_position[j] - particles.reduced_position[i];
          const Eigen::Vector3d shift = -ds.array().round().matrix();
          ds += shift;
          const double reach = particles.radius[i] + particles.radius[j] + skin;
          if ((cell.h * ds).squaredNorm() < reach * reach)
            pairs.push_back({pair_key(i, j), shift});
        }
  }

  void
  NeighborSearch::find_pairs(const ParticleArrays       &particles,
                             const PeriodicCell         &cell,
                             const double                skin,
                             std::vector<PairCandidate> &pairs)
  {
    const std::size_t     n      = particles.size();
    const double          range  = 2. * max_radius(particles) + skin;
    const Eigen::Vector3d widths = cell.perpendicular_widths();
    // At most max(27, 8 N) bins: a cell stretched far beyond its particles
    // (an RVE asked for a huge strain) would otherwise allocate bins for
    // its empty volume (a reference run was killed at 24 GB) and overflow
    // the bin index. Larger bins find the same pairs (any bin >= range
    // does), so the largest count is halved, never below 3, until the
    // total fits. Packings denser than a solid fraction of about 0.03 stay
    // below the cap, and the pairs found do not depend on the bins.
    double count[3];
    for (int d = 0; d < 3; ++d)
      count[d] = std::min(std::floor(widths[d] / range), 1e6);
    const double cap = std::max(27., 8. * static_cast<double>(n));
    while (count[0] * count[1] * count[2] > cap)
      {
        const int d =
          static_cast<int>(std::max_element(count, count + 3) - count);
        if (count[d] <= 3.)
          break;
        count[d] = std::max(3., std::floor(count[d] / 2.));
      }
    int bins[3];
    for (int d = 0; d < 3; ++d)
      bins[d] = static_cast<int>(count[d]);
    cells_used = bins[0] >= 3 && bins[1] >= 3 && bins[2] >= 3;
    if (!cells_used)
      {
        find_pairs_brute_force(particles, cell, skin, pairs);
        return;
      }

    const std::size_t n_bins =
      static_cast<std::size_t>(bins[0]) * bins[1] * bins[2];
    head.assign(n_bins, -1);
    next.resize(n);
    bin_of.resize(n);
    for (std::size_t i = n; i-- > 0;)
      {
        const Eigen::Vector3d &s = particles.reduced_position[i];
        int                    b[3];
        for (int d = 0; d < 3; ++d)
          {
            DEM_ASSERT(s[d] >= 0. && s[d] < 1., "position not wrapped");
            b[d] = std::min(static_cast<int>(s[d] * bins[d]), bins[d] - 1);
          }
        const int bin = (b[2] * bins[1] + b[1]) * bins[0] + b[0];
        bin_of[i]     = bin;
        next[i]       = head[bin];
        head[bin]     = static_cast<std::int32_t>(i);
      }

    pairs.clear();
    // Room for about 8 neighbours per particle before the first growth.
    if (pairs.capacity() < 8 * n)
      pairs.reserve(8 * n);
    for (std::size_t i = 0; i < n; ++i)
      {
        const std::size_t      segment = pairs.size();
        const Eigen::Vector3d &si      = particles.reduced_position[i];
        const int              bin     = bin_of[i];
        const int              b[3]    = {bin % bins[0],
                                          (bin / bins[0]) % bins[1],
                                          bin / (bins[0] * bins[1])};
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              {
                const int       d[3] = {dx, dy, dz};
                int             nb[3];
                Eigen::Vector3d shift;
                for (int k = 0; k < 3; ++k)
                  {
                    nb[k]    = b[k] + d[k];
                    shift[k] = 0.;
                    if (nb[k] < 0)
                      {
                        nb[k] += bins[k];
                        shift[k] = -1.;
                      }
                    else if (nb[k] >= bins[k])
                      {
                        nb[k] -= bins[k];
                        shift[k] = 1.;
                      }
                  }
                const int neighbor_bin =
                  (nb[2] * bins[1] + nb[1]) * bins[0] + nb[0];
                for (std::int32_t j = head[neighbor_bin]; j >= 0; j = next[j])
                  {
                    if (static_cast<std::size_t>(j) <= i)
                      continue;
                    const Eigen::Vector3d branch =
                      cell.h * (particles.reduced_position[j] + shift - si);
                    const double reach =
                      particles.radius[i] + particles.radius[j] + skin;
                    if (branch.squaredNorm() < reach * reach)
                      pairs.push_back({pair_key(i, j), shift});
                  }
              }
        sort_segment(pairs, segment);
      }
  }
} // namespace femxdem::dem

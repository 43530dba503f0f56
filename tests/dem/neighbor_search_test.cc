// The linked-cell search must find exactly the pairs (and periodic images) of
// the O(N^2) minimum-image search, for cubic and sheared cells.
#include "dem/assert.h"
#include "dem/contact_list.h"
#include "dem/neighbor_search.h"
#include "dem/rve.h"
#include "dem/sample_generation.h"

#include "expect_error.h"

#include <gtest/gtest.h>

using namespace femxdem::dem;

namespace
{
  ParticleArrays
  random_particles(const std::size_t      n,
                   const Eigen::Matrix3d &h,
                   const std::uint64_t    seed)
  {
    RandomStream   random(seed);
    ParticleArrays p;
    for (std::size_t i = 0; i < n; ++i)
      {
        const Eigen::Vector3d s(random.uniform(),
                                random.uniform(),
                                random.uniform());
        const double          r =
          0.5 * mass_uniform_diameter(random.uniform(), 15e-6, 25e-6);
        p.add(s, r, 1.);
        p.position.back() = h * s;
      }
    return p;
  }

  std::size_t
  pairs_across_images(const std::vector<PairCandidate> &pairs)
  {
    std::size_t across = 0;
    for (const PairCandidate &c : pairs)
      across += c.image_shift.squaredNorm() > 0.;
    return across;
  }

  void
  expect_same_pairs(const std::vector<PairCandidate> &a,
                    const std::vector<PairCandidate> &b)
  {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      {
        EXPECT_EQ(a[k].key, b[k].key);
        EXPECT_EQ(a[k].image_shift, b[k].image_shift) << "pair " << k;
      }
  }
} // namespace

TEST(NeighborSearch, LinkedCellsEqualBruteForceInCubicCell)
{
  const Eigen::Matrix3d h = 200e-6 * Eigen::Matrix3d::Identity();
  PeriodicCell          cell;
  cell.set_matrix(h);
  for (const std::uint64_t seed : {1u, 2u, 3u})
    {
      const ParticleArrays       p = random_particles(600, h, seed);
      NeighborSearch             search;
      std::vector<PairCandidate> cells, brute;
      search.find_pairs(p, cell, 3e-6, cells);
      EXPECT_TRUE(search.used_cells());
      find_pairs_brute_force(p, cell, 3e-6, brute);
      EXPECT_GT(brute.size(), 100u);
      expect_same_pairs(cells, brute);
      EXPECT_GT(pairs_across_images(brute), 10u)
        << "test must include pairs across images";
    }
}

TEST(NeighborSearch, LinkedCellsEqualBruteForceInShearedCell)
{
  Eigen::Matrix3d h;
  h << 220e-6, 40e-6, -25e-6, 0., 200e-6, 30e-6, 0., 0., 210e-6;
  PeriodicCell cell;
  cell.set_matrix(h);
  const ParticleArrays       p = random_particles(700, h, 7);
  NeighborSearch             search;
  std::vector<PairCandidate> cells, brute;
  search.find_pairs(p, cell, 2e-6, cells);
  EXPECT_TRUE(search.used_cells());
  find_pairs_brute_force(p, cell, 2e-6, brute);
  EXPECT_GT(brute.size(), 100u);
  expect_same_pairs(cells, brute);
}

TEST(NeighborSearch, StretchedCellKeepsItsBinsBoundedAndFindsEveryPair)
{
  // A cell stretched 3000 times along z and 40 times along x (as an RVE
  // asked for a strain of thousands): without the cap it would take
  // 10^8 bins for 300 particles (gigabytes); with it at most 8 N, and the
  // pairs are still those of the brute-force search.
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  h(0, 0)           = 40 * 200e-6;
  h(1, 1)           = 200e-6;
  h(2, 2)           = 3000 * 200e-6;
  h(0, 2)           = 30e-6;
  PeriodicCell cell;
  cell.set_matrix(h);
  ParticleArrays p = random_particles(300, Eigen::Matrix3d::Identity(), 5);
  // Clustered so that pairs exist: within 0.1 % of the cell's x and
  // 0.003 % of its z, some at the near faces and some at the far ones, so
  // that pairs across the periodic images exist too.
  for (std::size_t i = 0; i < p.size(); ++i)
    {
      Eigen::Vector3d &s = p.reduced_position[i];
      s[0]               = (i % 2 ? 0.999 : 0.) + 0.001 * s[0];
      s[2]               = (i % 3 ? 0.99997 : 0.) + 3.3e-5 * s[2];
      s[0] -= std::floor(s[0]);
      s[2] -= std::floor(s[2]);
      p.position[i] = h * s;
    }
  NeighborSearch             search;
  std::vector<PairCandidate> cells, brute;
  search.find_pairs(p, cell, 3e-6, cells);
  EXPECT_TRUE(search.used_cells());
  EXPECT_LE(search.bin_count(), 8u * p.size());
  EXPECT_GE(search.bin_count(), 27u);
  find_pairs_brute_force(p, cell, 3e-6, brute);
  EXPECT_GT(brute.size(), 100u);
  expect_same_pairs(cells, brute);
  EXPECT_GT(pairs_across_images(brute), 10u)
    << "test must include pairs across images";
}

TEST(NeighborSearch, SmallCellFallsBackToMinimumImage)
{
  const Eigen::Matrix3d h = 70e-6 * Eigen::Matrix3d::Identity();
  PeriodicCell          cell;
  cell.set_matrix(h);
  const ParticleArrays       p = random_particles(20, h, 11);
  NeighborSearch             search;
  std::vector<PairCandidate> found, brute;
  search.find_pairs(p, cell, 1e-6, found);
  EXPECT_FALSE(search.used_cells());
  find_pairs_brute_force(p, cell, 1e-6, brute);
  expect_same_pairs(found, brute);
}

TEST(NeighborSearch, TooSmallCellIsRejected)
{
  const Eigen::Matrix3d h = 45e-6 * Eigen::Matrix3d::Identity();
  PeriodicCell          cell;
  cell.set_matrix(h);
  const ParticleArrays       p = random_particles(5, h, 1);
  std::vector<PairCandidate> found;
  EXPECT_THROW(find_pairs_brute_force(p, cell, 1e-6, found), Error);
}

// The cell refuses a step that inverts or collapses it (the stress would
// change sign silently), also one that inverts two directions at once, and
// keeps its matrix; a large but admissible step (|dt L_ij| < 0.5) is taken.
TEST(PeriodicCell, StepThatInvertsTheCellIsRefused)
{
  PeriodicCell cell;
  cell.set_matrix(1e-4 * Eigen::Matrix3d::Identity());
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(2, 2)           = -1.5;
  femxdem::testing::expect_error([&] { cell.advance(L, 1.); },
                                 "inverts or collapses it in one step");
  EXPECT_EQ(cell.h, 1e-4 * Eigen::Matrix3d::Identity());
  L(2, 2) = -1.;
  femxdem::testing::expect_error([&] { cell.advance(L, 1.); }, "volume 0 m^3");
  L(2, 2) = -0.4;
  cell.advance(L, 1.);
  EXPECT_NEAR(cell.h(2, 2), 0.6e-4, 1e-18);
  // Two directions inverted: a positive determinant, still refused.
  L       = Eigen::Matrix3d::Zero();
  L(0, 0) = L(1, 1) = -1.5;
  femxdem::testing::expect_error([&] { cell.advance(L, 1.); },
                                 "inverts or collapses it in one step");
}

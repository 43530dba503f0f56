// Plain-text packings: round trip and clear errors on bad files.
#include "dem/assert.h"
#include "dem/io/packing_text.h"
#include "dem/sample_generation.h"
#include "expect_error.h"

#include <array>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

using namespace femxdem::dem;

namespace
{
  std::string
  write_file(const std::string &name, const std::string &text)
  {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
  }

  void
  expect_error(const std::string &path, const std::string &needle)
  {
    femxdem::testing::expect_error([&] { read_packing_text(path); }, needle);
  }
} // namespace

TEST(PackingText, RoundTripIsExact)
{
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles         = 50;
  const RveState    state = generate_periodic_gas(gas, parameters);
  const Packing     out   = packing_of(state);
  const std::string path  = ::testing::TempDir() + "round_trip.txt";
  write_packing_text(path, out);
  const Packing in = read_packing_text(path);
  EXPECT_EQ(in.h, out.h);
  EXPECT_EQ(in.positions, out.positions);
  EXPECT_EQ(in.radii, out.radii);
  EXPECT_FALSE(std::ifstream(path + ".part").good())
    << "temporary file left behind";
}

TEST(PackingText, BadFilesAreRejectedWithLineAndValue)
{
  const std::string cell = "cell 1e-4 0 0 0 1e-4 0 0 0 1e-4\n";
  expect_error(write_file("nan.txt", cell + "1e-5 2e-5 nan 5e-6\n"),
               "line 2: value 'nan' is not finite");
  expect_error(write_file("neg.txt", cell + "1e-5 2e-5 3e-5 -5e-6\n"),
               "line 2: radius -5e-06 is not positive");
  expect_error(write_file("short.txt", cell + "1e-5 2e-5 3e-5\n"),
               "line 2: expected 'x y z radius', found 3");
  expect_error(write_file("word.txt", cell + "1e-5 abc 3e-5 1e-6\n"),
               "'abc' is not a number");
  expect_error(write_file("nocell.txt", "1e-5 2e-5 3e-5 1e-6\n"),
               "has no 'cell' line");
  expect_error(
    write_file("flat.txt",
               "cell 1e-4 0 0 0 0 0 0 0 1e-4\n1e-5 2e-5 3e-5 1e-6\n"),
    "is not positive");
  expect_error(::testing::TempDir() + "does_not_exist.txt",
               "cannot open packing file");
  expect_error(
    write_file("outside.txt",
               cell + "1e-5 2e-5 3e-5 5e-6\n1e-5 2e-3 3e-5 5e-6\n"),
    "line 3: sphere at (1e-05, 0.002, 3e-05) m lies outside its cell");
  expect_error(write_file("duplicate.txt",
                          cell + "1e-5 2e-5 3e-5 5e-6\n5e-5 5e-5 5e-5 5e-6\n"
                                 "1e-5 2e-5 3e-5 5e-6\n"),
               "line 4: sphere at the position of the one on line 2");
  // Periodic images: a position one cell away is the same sphere.
  expect_error(write_file("image.txt",
                          cell +
                            "1e-5 2e-5 3e-5 5e-6\n1.1e-4 2e-5 3e-5 5e-6\n"),
               "line 3: sphere at the position of the one on line 2");
}

// The spatial sort is a permutation of the (position, radius) pairs, into
// the lexicographic (z, y, x) order of the bins, and not the identity on a
// random gas; tiling gives every sphere at every offset a h0 + b h1 + c h2,
// a, b, c in {0, 1}, with its radius.
TEST(PackingText, SpatialSortAndTilingKeepTheSpheres)
{
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles      = 64;
  const double bin     = 30e-6;
  Packing      packing = packing_of(generate_periodic_gas(gas, parameters));
  Packing      sorted  = packing;
  sort_packing_spatially(sorted, bin);
  ASSERT_EQ(sorted.radii.size(), packing.radii.size());
  using Sphere = std::array<double, 4>;
  auto spheres = [](const Packing &q) {
    std::vector<Sphere> v;
    for (std::size_t i = 0; i < q.radii.size(); ++i)
      v.push_back(
        {q.positions[i][0], q.positions[i][1], q.positions[i][2], q.radii[i]});
    return v;
  };
  std::vector<Sphere> a = spheres(packing), b = spheres(sorted);
  EXPECT_NE(a, b) << "the sort left a random gas in its order";
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b) << "the sort lost, duplicated or re-paired spheres";
  const Eigen::Matrix3d h_inverse = sorted.h.inverse();
  std::array<long, 3>   previous{-1, -1, -1};
  for (std::size_t i = 0; i < sorted.radii.size(); ++i)
    {
      Eigen::Vector3d s = h_inverse * sorted.positions[i];
      s -= s.array().floor().matrix();
      std::array<long, 3> bins;
      for (int d = 0; d < 3; ++d)
        {
          const long n = std::max(1L, long(sorted.h.col(2 - d).norm() / bin));
          bins[d]      = std::min(long(s[2 - d] * n), n - 1); // z, y, x
        }
      EXPECT_LE(previous, bins) << "sphere " << i << " out of bin order";
      previous = bins;
    }

  const Packing     tiled = tile_packing(packing, 2);
  const std::size_t n     = packing.radii.size();
  ASSERT_EQ(tiled.radii.size(), 8 * n);
  EXPECT_DOUBLE_EQ(tiled.h.determinant(), 8. * packing.h.determinant());
  std::vector<Sphere> expected;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (std::size_t p = 0; p < n; ++p)
          {
            const Eigen::Vector3d x =
              packing.positions[p] + i * packing.h.col(0) +
              j * packing.h.col(1) + k * packing.h.col(2);
            expected.push_back({x[0], x[1], x[2], packing.radii[p]});
          }
  std::vector<Sphere> got = spheres(tiled);
  std::sort(expected.begin(), expected.end());
  std::sort(got.begin(), got.end());
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t p = 0; p < got.size(); ++p)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(got[p][c], expected[p][c], 1e-18) << "tiled sphere " << p;
}

// Plain-text packings: round trip and clear errors on bad files.
#include "dem/assert.h"
#include "dem/io/packing_text.h"
#include "dem/sample_generation.h"
#include "expect_error.h"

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

TEST(PackingText, SpatialSortAndTilingKeepTheSpheres)
{
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles = 64;
  Packing packing = packing_of(generate_periodic_gas(gas, parameters));
  Packing sorted  = packing;
  sort_packing_spatially(sorted, 30e-6);
  ASSERT_EQ(sorted.radii.size(), packing.radii.size());
  std::vector<double> a = packing.radii, b = sorted.radii;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  const Packing tiled = tile_packing(packing, 2);
  EXPECT_EQ(tiled.radii.size(), 8 * packing.radii.size());
  EXPECT_DOUBLE_EQ(tiled.h.determinant(), 8. * packing.h.determinant());
  EXPECT_EQ(tiled.positions[packing.radii.size()],
            packing.positions[0] + packing.h.col(0));
}

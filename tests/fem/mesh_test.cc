// Shipped meshes (meshes/*.msh) and the generators: boundary ids sit where
// meshes/README.md says (face centres and areas per id), volumes are right.
#include "fem/mesh.h"

#include <deal.II/grid/grid_tools.h>

#include <gtest/gtest.h>

#include <map>

using namespace femxdem::fem;

namespace
{
  struct IdStats
  {
    double   area = 0;
    Point<3> lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  };

  std::map<unsigned int, IdStats>
  boundary_stats(const MeshParameters &p, double &volume)
  {
    parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    create_mesh(p, FEMXDEM_MESH_DIR, tria);
    std::map<unsigned int, IdStats> stats;
    volume = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          volume += cell->measure();
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              {
                auto &s = stats[face->boundary_id()];
                s.area += face->measure();
                for (unsigned int v = 0; v < face->n_vertices(); ++v)
                  for (unsigned int d = 0; d < 3; ++d)
                    {
                      s.lo[d] = std::min(s.lo[d], face->vertex(v)[d]);
                      s.hi[d] = std::max(s.hi[d], face->vertex(v)[d]);
                    }
              }
        }
    volume = Utilities::MPI::sum(volume, MPI_COMM_WORLD);
    // Collectives over a fixed id range: ranks may see different ids.
    std::map<unsigned int, IdStats> all;
    for (unsigned int id = 0; id < 16; ++id)
      {
        IdStats s = stats.count(id) ? stats[id] : IdStats();
        s.area    = Utilities::MPI::sum(s.area, MPI_COMM_WORLD);
        for (unsigned int d = 0; d < 3; ++d)
          {
            s.lo[d] = Utilities::MPI::min(s.lo[d], MPI_COMM_WORLD);
            s.hi[d] = Utilities::MPI::max(s.hi[d], MPI_COMM_WORLD);
          }
        if (s.area > 0)
          all[id] = s;
      }
    return all;
  }

  MeshParameters
  file_mesh(const std::string &name)
  {
    MeshParameters p;
    p.type = "file";
    p.file = name;
    return p;
  }

  /** Face id @p id lies on the plane x_d = value. */
  void
  expect_plane(const std::map<unsigned int, IdStats> &s,
               unsigned int                           id,
               unsigned int                           d,
               double                                 value)
  {
    ASSERT_TRUE(s.count(id)) << "no boundary id " << id;
    EXPECT_NEAR(s.at(id).lo[d], value, 1e-12) << "id " << id;
    EXPECT_NEAR(s.at(id).hi[d], value, 1e-12) << "id " << id;
  }
} // namespace

TEST(Meshes, BoxGeneratorAndCubeElementHaveColorizedIds)
{
  for (const bool from_file : {false, true})
    {
      MeshParameters p =
        from_file ? file_mesh("cube_element.msh") : MeshParameters();
      double     volume;
      const auto s = boundary_stats(p, volume);
      EXPECT_NEAR(volume, 1.0, 1e-12);
      ASSERT_EQ(s.size(), 6u);
      for (unsigned int id = 0; id < 6; ++id)
        {
          expect_plane(s, id, id / 2, id % 2);
          EXPECT_NEAR(s.at(id).area, 1.0, 1e-12);
        }
    }
}

// Both cylinders have 16 straight segments around (cell->measure() uses
// the vertices): areas of the 16-gon, perimeter of the 16-gon.
TEST(Meshes, CylinderGeneratorAndTriaxialSpecimen)
{
  const double pi = numbers::PI;
  const double polygon =
    16 * 0.5 * std::sin(2 * pi / 16) / pi; // area / (pi R^2)
  const double outline =
    16 * 2 * std::sin(pi / 16) / (2 * pi); // perimeter / (2 pi R)
  {
    MeshParameters p;
    p.type               = "cylinder";
    p.radius             = 0.5;
    p.height             = 2.0;
    p.cylinder_layers    = 2;
    p.global_refinements = 2;
    double     volume;
    const auto s = boundary_stats(p, volume);
    ASSERT_EQ(s.size(), 3u);
    expect_plane(s, 1, 2, 0.0);
    expect_plane(s, 2, 2, 2.0);
    EXPECT_NEAR(volume, polygon * pi * 0.25 * 2.0, 1e-3 * volume);
    EXPECT_NEAR(s.at(0).area,
                outline * 2 * pi * 0.5 * 2.0,
                1e-3 * s.at(0).area);
  }
  {
    double     volume;
    const auto s = boundary_stats(file_mesh("triaxial_specimen.msh"), volume);
    ASSERT_EQ(s.size(), 3u);
    const double R = 0.019, H = 0.076;
    expect_plane(s, 1, 2, 0.0);
    expect_plane(s, 2, 2, H);
    EXPECT_NEAR(s.at(1).area, polygon * pi * R * R, 1e-3 * pi * R * R);
    EXPECT_NEAR(s.at(0).area, outline * 2 * pi * R * H, 1e-3 * 2 * pi * R * H);
    EXPECT_NEAR(s.at(0).lo[2], 0.0, 1e-12);
    EXPECT_NEAR(s.at(0).hi[2], H, 1e-12);
    EXPECT_NEAR(volume, polygon * pi * R * R * H, 1e-3 * volume);
  }
}

TEST(Meshes, PlaneStrainSlabAndStripFooting)
{
  {
    double     volume;
    const auto s = boundary_stats(file_mesh("plane_strain_slab.msh"), volume);
    ASSERT_EQ(s.size(), 6u);
    const double ext[3] = {0.05, 0.005, 0.1};
    for (unsigned int id = 0; id < 6; ++id)
      expect_plane(s, id, id / 2, (id % 2) * ext[id / 2]);
    EXPECT_NEAR(volume, 0.05 * 0.005 * 0.1, 1e-15);
  }
  {
    double     volume;
    const auto s = boundary_stats(file_mesh("strip_footing.msh"), volume);
    ASSERT_EQ(s.size(), 7u);
    expect_plane(s, 0, 0, 0.0);
    expect_plane(s, 1, 0, 1.0);
    expect_plane(s, 2, 1, 0.0);
    expect_plane(s, 3, 1, 0.05);
    expect_plane(s, 4, 2, 0.0);
    expect_plane(s, 5, 2, 0.5);
    expect_plane(s, 6, 2, 0.5);
    EXPECT_NEAR(s.at(6).area, 0.1 * 0.05, 1e-12);
    EXPECT_NEAR(s.at(6).hi[0], 0.1, 1e-12);
    EXPECT_NEAR(s.at(5).lo[0], 0.1, 1e-12);
    EXPECT_NEAR(volume, 1.0 * 0.5 * 0.05, 1e-12);
  }
}

TEST(Meshes, RegionsAndMissingFile)
{
  MeshParameters p;
  p.subdivisions     = {4, 1, 1};
  p.boundary_regions = "7: 0, 0, 1, 0.5, 1, 1";
  double     volume;
  const auto s = boundary_stats(p, volume);
  ASSERT_TRUE(s.count(7));
  EXPECT_NEAR(s.at(7).area, 0.5, 1e-12);
  EXPECT_NEAR(s.at(5).area, 0.5, 1e-12);
  try
    {
      boundary_stats(file_mesh("no_such_mesh.msh"), volume);
      FAIL();
    }
  catch (const std::exception &e)
    {
      EXPECT_NE(std::string(e.what()).find("no_such_mesh.msh"),
                std::string::npos);
    }
}

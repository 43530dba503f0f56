#include "fem/mesh.h"
#include "fem/exception_text.h"
#include "fem/paths.h"

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <fstream>
#include <sstream>

namespace femxdem::fem
{
  namespace
  {
    struct Region
    {
      types::material_id id;
      Point<3>           lo, hi;
      bool
      contains(const Point<3> &p) const
      {
        for (unsigned int d = 0; d < 3; ++d)
          if (p[d] < lo[d] || p[d] > hi[d])
            return false;
        return true;
      }
    };

    std::vector<Region>
    parse_regions(const std::string &text)
    {
      std::vector<Region> regions;
      for (const auto &entry : split_outside_parentheses(text, ';'))
        {
          const auto parts = Utilities::split_string_list(entry, ':');
          const auto v     = Utilities::string_to_double(
            Utilities::split_string_list(parts[1], ','));
          Region r;
          r.id = Utilities::string_to_int(parts[0]);
          for (unsigned int d = 0; d < 3; ++d)
            {
              r.lo[d] = std::min(v[d], v[d + 3]);
              r.hi[d] = std::max(v[d], v[d + 3]);
            }
          regions.push_back(r);
        }
      return regions;
    }
  } // namespace

  void
  create_mesh(const MeshParameters                    &p,
              const std::string                       &input_directory,
              parallel::distributed::Triangulation<3> &tria)
  {
    if (p.type == "box")
      {
        GridGenerator::subdivided_hyper_rectangle(tria,
                                                  p.subdivisions,
                                                  p.lower,
                                                  p.upper,
                                                  true);
        // colorize also sets material ids by octant: reset them.
        for (const auto &cell : tria.active_cell_iterators())
          cell->set_material_id(0);
      }
    else if (p.type == "cylinder")
      {
        // deal.II's cylinder has its axis along x; rotate it onto z and put
        // the base at z = 0 (ids: 0 hull, 1 bottom, 2 top).
        Triangulation<3> serial;
        GridGenerator::subdivided_cylinder(serial,
                                           p.cylinder_layers,
                                           p.radius,
                                           0.5 * p.height);
        GridTools::rotate(Tensor<1, 3>({0., 1., 0.}),
                          -0.5 * numbers::PI,
                          serial);
        GridTools::shift(Tensor<1, 3>({0., 0., 0.5 * p.height}), serial);
        tria.copy_triangulation(serial);
        tria.set_manifold(0,
                          CylindricalManifold<3>(Tensor<1, 3>({0., 0., 1.}),
                                                 Point<3>()));
      }
    else
      {
        const std::string path = resolve_path(input_directory, p.file);
        std::ifstream in(path);
        AssertThrow(in, ExcMessage("Mesh: cannot open File = '" + path + "'"));
        GridIn<3> grid_in;
        grid_in.attach_triangulation(tria);
        try
          {
            grid_in.read_msh(in);
          }
        catch (const std::exception &e)
          {
            // deal.II's reason only (its "Additional information"), on one
            // line: not the developer banner and stack trace.
            std::string reason;
            for (const auto &w :
                 Utilities::split_string_list(exception_text(e), '\n'))
              reason += (reason.empty() ? "" : " ") + Utilities::trim(w);
            AssertThrow(false,
                        ExcMessage("Mesh: File = '" + path +
                                   "' is not a readable Gmsh mesh: " + reason));
          }
      }

    for (const auto &r : parse_regions(p.material_regions))
      for (const auto &cell : tria.active_cell_iterators())
        if (r.contains(cell->center()))
          cell->set_material_id(r.id);
    for (const auto &r : parse_regions(p.boundary_regions))
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && r.contains(face->center()))
            face->set_boundary_id(r.id);
    if (p.distortion > 0)
      GridTools::distort_random(p.distortion, tria, true, p.distortion_seed);
    tria.refine_global(p.global_refinements);
  }

  std::uint64_t
  stable_cell_key(const CellId &id)
  {
    std::uint64_t     h = 1469598103934665603ull;
    const std::string s = id.to_string();
    for (const unsigned char c : s)
      {
        h ^= c;
        h *= 1099511628211ull;
      }
    return h;
  }
} // namespace femxdem::fem

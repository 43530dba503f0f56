#include "fem/parameters.h"

#include "fem/parameter_table.h"

#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace femxdem::fem
{
  std::vector<std::string>
  split_outside_parentheses(const std::string &text, const char separator)
  {
    std::vector<std::string> pieces;
    std::string              current;
    int                      depth = 0;
    for (const char c : text)
      {
        if (c == '(')
          ++depth;
        if (c == ')')
          --depth;
        if (c == separator && depth == 0)
          {
            pieces.push_back(Utilities::trim(current));
            current.clear();
          }
        else
          current += c;
      }
    pieces.push_back(Utilities::trim(current));
    pieces.erase(std::remove(pieces.begin(), pieces.end(), std::string()),
                 pieces.end());
    return pieces;
  }

  namespace
  {
    [[noreturn]] void
    bad_entry(const std::string &key,
              const std::string &entry,
              const std::string &why)
    {
      AssertThrow(false,
                  ExcMessage("parameter '" + key + "': entry '" + entry +
                             "': " + why));
      std::abort();
    }

    types::boundary_id
    parse_id(const std::string &key,
             const std::string &entry,
             const std::string &text)
    {
      try
        {
          const int id = Utilities::string_to_int(Utilities::trim(text));
          if (id < 0 || static_cast<types::boundary_id>(id) >=
                          numbers::internal_face_boundary_id)
            bad_entry(key, entry, "boundary id out of range");
          return static_cast<types::boundary_id>(id);
        }
      catch (const ExcMessage &)
        {
          throw;
        }
      catch (...)
        {
          bad_entry(key, entry, "'" + text + "' is not a boundary id");
        }
    }

    std::shared_ptr<Function<3>>
    make_function(const std::string              &key,
                  const std::string              &entry,
                  const std::vector<std::string> &expressions)
    {
      auto f = std::make_shared<FunctionParser<3>>(expressions.size());
      try
        {
          f->initialize("x,y,z,t",
                        expressions,
                        std::map<std::string, double>(),
                        true);
          // Evaluate once: catches unknown symbols that initialize() lets
          // through.
          Vector<double> v(expressions.size());
          f->vector_value(Point<3>(), v);
        }
      catch (...)
        {
          bad_entry(
            key,
            entry,
            "cannot parse the expression(s) (variables are x, y, z, t)");
        }
      return f;
    }

    /** Parses "x0,y0,z0,x1,y1,z1" of a region entry. */
    void
    check_region_list(const std::string &key, const std::string &text)
    {
      for (const auto &entry : split_outside_parentheses(text, ';'))
        {
          const auto parts = Utilities::split_string_list(entry, ':');
          if (parts.size() != 2)
            bad_entry(key, entry, "expected 'id: x0, y0, z0, x1, y1, z1'");
          parse_id(key, entry, parts[0]);
          try
            {
              if (Utilities::string_to_double(
                    Utilities::split_string_list(parts[1], ','))
                    .size() != 6)
                bad_entry(key, entry, "a region needs 6 numbers");
            }
          catch (const ExcMessage &)
            {
              throw;
            }
          catch (...)
            {
              bad_entry(key, entry, "region corners must be numbers");
            }
        }
    }
  } // namespace

  template <class Table>
  void
  MeshParameters::entries(Table &t)
  {
    t.text("Type",
           type,
           Patterns::Selection("box|cylinder|file"),
           "box: boundary ids 0..5 = x-, x+, y-, y+, z-, z+; cylinder (axis z, "
           "base at z = 0): 0 = hull, 1 = bottom, 2 = top; file: Gmsh .msh "
           "with physical ids");
    t.point("Lower corner",
            lower,
            Patterns::List(Patterns::Double(), 3, 3),
            "[m]");
    t.point("Upper corner",
            upper,
            Patterns::List(Patterns::Double(), 3, 3),
            "[m]");
    t.counts("Subdivisions",
             subdivisions,
             Patterns::List(Patterns::Integer(1), 3, 3),
             "Coarse cells per direction of a box");
    t.number("Radius", radius, Patterns::Double(0), "Cylinder radius [m]");
    t.number("Height", height, Patterns::Double(0), "Cylinder height [m]");
    t.count("Cylinder layers",
            cylinder_layers,
            Patterns::Integer(1),
            "Coarse cells along the axis");
    t.text("File",
           file,
           Patterns::Anything(),
           "Gmsh .msh file (relative to the .prm)");
    t.count("Global refinements",
            global_refinements,
            Patterns::Integer(0, 8),
            "");
    t.number("Distortion",
             distortion,
             Patterns::Double(0, 0.4),
             "Random interior vertex shift, fraction of the local cell size");
    t.count("Distortion seed", distortion_seed, Patterns::Integer(0), "");
    t.text("Material regions",
           material_regions,
           Patterns::Anything(),
           "id: x0, y0, z0, x1, y1, z1; ...  coarse cells whose centre lies in "
           "the box get material id 'id' (applied before refinement)");
    t.text(
      "Boundary regions",
      boundary_regions,
      Patterns::Anything(),
      "id: x0, y0, z0, x1, y1, z1; ...  coarse boundary faces whose centre "
      "lies in the box get boundary id 'id' (applied before refinement)");
  }

  void
  MeshParameters::declare_parameters(ParameterHandler &prm)
  {
    declare_section<MeshParameters>(prm, "Mesh");
  }

  void
  MeshParameters::parse_parameters(ParameterHandler &prm)
  {
    parse_section(prm, "Mesh", *this);
    for (unsigned int d = 0; d < 3; ++d)
      AssertThrow(
        upper[d] > lower[d],
        ExcMessage(
          "Mesh: Upper corner must exceed Lower corner in every direction"));
    check_region_list("Material regions", material_regions);
    check_region_list("Boundary regions", boundary_regions);
    AssertThrow(type != "file" || !file.empty(),
                ExcMessage(
                  "Mesh: Type = file needs 'File' (a Gmsh .msh file)"));
  }

  template <class Table>
  void
  DiscretisationParameters::entries(Table &t)
  {
    t.count("Polynomial degree",
            degree,
            Patterns::Integer(1, 2),
            "FE_Q degree: 1 or 2");
    t.count("Quadrature order",
            quadrature_order,
            Patterns::Integer(1, 4),
            "Gauss points per direction (each costs one material point; Q1 "
            "with 1 point has hourglass modes)");
  }

  void
  DiscretisationParameters::declare_parameters(ParameterHandler &prm)
  {
    declare_section<DiscretisationParameters>(prm, "Discretisation");
  }

  void
  DiscretisationParameters::parse_parameters(ParameterHandler &prm)
  {
    parse_section(prm, "Discretisation", *this);
  }

  template <class Table>
  void
  TimeSteppingParameters::entries(Table &t)
  {
    t.number("End time",
             end_time,
             Patterns::Double(0),
             "Pseudo-time at the end [s]");
    t.number("Initial step", initial_step, Patterns::Double(0), "");
    t.number("Minimum step",
             minimum_step,
             Patterns::Double(0),
             "Cutting below this aborts");
    t.number("Maximum step", maximum_step, Patterns::Double(0), "");
    t.number("Growth factor",
             growth_factor,
             Patterns::Double(1),
             "After an easy step");
    t.number("Cut factor",
             cut_factor,
             Patterns::Double(0, 1),
             "After a failed step");
    t.count("Easy iterations",
            easy_iterations,
            Patterns::Integer(1),
            "A step converged in at most this many Newton iterations is easy");
  }

  void
  TimeSteppingParameters::declare_parameters(ParameterHandler &prm)
  {
    declare_section<TimeSteppingParameters>(prm, "Time stepping");
  }

  void
  TimeSteppingParameters::parse_parameters(ParameterHandler &prm)
  {
    parse_section(prm, "Time stepping", *this);
    AssertThrow(end_time > 0,
                ExcMessage("Time stepping: End time must be positive"));
    AssertThrow(
      initial_step > 0 && minimum_step > 0 && minimum_step <= initial_step &&
        initial_step <= maximum_step,
      ExcMessage(
        "Time stepping: need 0 < Minimum step <= Initial step <= Maximum step"));
    AssertThrow(cut_factor > 0 && cut_factor < 1,
                ExcMessage("Time stepping: Cut factor must lie in (0, 1)"));
  }

  template <class Table>
  void
  NewtonParameters::entries(Table &t)
  {
    t.count("Maximum iterations", max_iterations, Patterns::Integer(1), "");
    t.number("Residual tolerance",
             residual_tolerance,
             Patterns::Double(0),
             "|R_free| <= tol * |f_int| (all dofs) ends the iteration");
    t.number("Absolute tolerance",
             absolute_tolerance,
             Patterns::Double(0),
             "[N]");
    t.flag("Line search", line_search, "Backtracking on |R|");
    t.count("Maximum line search steps",
            max_line_search,
            Patterns::Integer(0),
            "");
    t.text("Variant",
           variant,
           Patterns::Selection("full|modified|BFGS"),
           "full: tangent every iteration; modified: tangent once per step; "
           "BFGS: tangent once per step, its inverse improved by a BFGS update "
           "after every iteration (Matthies & Strang 1979, docs/newton.md)");
    t.number(
      "BFGS minimum curvature",
      bfgs_minimum_curvature,
      Patterns::Double(0),
      "BFGS keeps a pair (s, y) of its iterations only if y.s >= this * "
      "s.K_0 s, i.e. the secant stiffness it learns along s is at least this "
      "fraction of the step's matrix K_0; a pair below it says more of the "
      "material's noise than of its stiffness and would blow the update up "
      "(docs/newton.md) [-]",
      "1e-2");
    t.text(
      "Convergence criterion",
      criterion,
      Patterns::Selection("residual|displacement"),
      "residual: |R_free| <= max(Residual tolerance * |f|, Absolute "
      "tolerance); displacement: |du| <= Displacement tolerance * |u - u_n| "
      "for the last correction du and the step's increment u - u_n, after at "
      "least one correction (the criterion of YADE's FEMxDEM msFEM3D.solve, "
      "with dof-vector norms)");
    t.number("Displacement tolerance",
             displacement_tolerance,
             Patterns::Double(0),
             "For Convergence criterion = displacement [-]",
             "1e-2");
    t.count(
      "Stagnation iterations",
      stagnation_iterations,
      Patterns::Integer(0),
      "Acceptance at the noise floor of a material with a noisy response "
      "(DEM RVEs; docs/newton.md), residual criterion only: m > 0 accepts a "
      "step whose smallest |R| over its last m evaluations (corrections and "
      "line-search tries) is above 0.9 times the smallest before them (they "
      "no longer reduce the residual), if |R| <= Stagnation tolerance * |f|. "
      "0 = off");
    t.number("Stagnation tolerance",
             stagnation_tolerance,
             Patterns::Double(0),
             "Largest |R| / |f| a stagnated step is accepted at "
             "(Stagnation iterations > 0) [-]");
  }

  void
  NewtonParameters::declare_parameters(ParameterHandler &prm)
  {
    declare_section<NewtonParameters>(prm, "Newton");
  }

  void
  NewtonParameters::parse_parameters(ParameterHandler &prm)
  {
    parse_section(prm, "Newton", *this);
    AssertThrow(stagnation_iterations == 0 || criterion == "residual",
                ExcMessage("Newton: 'Stagnation iterations' = " +
                           std::to_string(stagnation_iterations) +
                           " needs 'Convergence criterion = residual' (it "
                           "watches the residual), not '" +
                           criterion + "'"));
  }

  template <class Table>
  void
  LinearSolverParameters::entries(Table &t)
  {
    t.text(
      "Type",
      type,
      Patterns::Selection("CG|GMRES|direct"),
      "CG or GMRES with hypre BoomerAMG, or direct (MUMPS) for small meshes");
    t.number("Tolerance", tolerance, Patterns::Double(0), "Relative to |rhs|");
    t.count("Maximum iterations", max_iterations, Patterns::Integer(1), "");
    t.number("AMG strong threshold", amg_threshold, Patterns::Double(0, 1), "");
  }

  void
  LinearSolverParameters::declare_parameters(ParameterHandler &prm)
  {
    declare_section<LinearSolverParameters>(prm, "Linear solver");
  }

  void
  LinearSolverParameters::parse_parameters(ParameterHandler &prm)
  {
    parse_section(prm, "Linear solver", *this);
  }

  template <class Table>
  void
  OutputParameters::entries(Table &t)
  {
    t.text("Directory", directory, Patterns::Anything(), "");
    t.count("Every",
            every,
            Patterns::Integer(0),
            "Field output every N steps (0: last)");
    t.flag("VTU", vtu, "VTU/PVTU + solution.pvd");
    t.flag("HDF5", hdf5, "HDF5 + solution.xdmf (nodal fields)");
    t.count("Verbosity",
            verbosity,
            Patterns::Integer(0, 2),
            "2: Newton iterations too");
    t.flag("Gauss point data",
           gauss_point_data,
           "gauss_points_NNNN.h5 with every Gauss point's position, "
           "stress and state variables at each field output");
    t.words("Summary variables",
            summary_variables,
            Patterns::Anything(),
            "State variables (comma separated) whose RMS, max |.| "
            "and its location go to summary.tsv every step");
    t.count("Checkpoint every",
            checkpoint_every,
            Patterns::Integer(0),
            "Write <Directory>/checkpoint every N steps (HDF5, "
            "atomic; femxdem-bvp --resume continues from it); 0: "
            "never (a --max-steps stop always writes one)");
  }

  void
  OutputParameters::declare_parameters(ParameterHandler &prm)
  {
    declare_section<OutputParameters>(prm, "Output");
  }

  void
  OutputParameters::parse_parameters(ParameterHandler &prm)
  {
    parse_section(prm, "Output", *this);
    AssertThrow(!directory.empty(),
                ExcMessage("Output: Directory must not be empty"));
  }

  void
  BoundaryParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    prm.declare_entry(
      "Dirichlet boundaries",
      "",
      Patterns::Anything(),
      "id: components [: displacement expression(s) in x,y,z,t]; ...  e.g. "
      "'4: xyz; 5: z: -1e-3*t; 1: xyz: 1e-3*y, 0, 0' (one expression for all "
      "listed components, or three for x, y, z) [m]");
    prm.declare_entry("Tractions",
                      "",
                      Patterns::Anything(),
                      "id: t_x, t_y, t_z; ...  [Pa]");
    prm.declare_entry(
      "Pressures",
      "",
      Patterns::Anything(),
      "id: p; ...  normal pressure (compression positive) [Pa]");
    prm.declare_entry("Body force",
                      "0, 0, 0",
                      Patterns::Anything(),
                      "b_x, b_y, b_z [N/m^3]");
    prm.leave_subsection();
  }

  void
  BoundaryParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    dirichlet.clear();
    neumann.clear();
    const std::string dkey = "Dirichlet boundaries";
    for (const auto &entry : split_outside_parentheses(prm.get(dkey), ';'))
      {
        const auto parts = split_outside_parentheses(entry, ':');
        if (parts.size() < 2 || parts.size() > 3)
          bad_entry(dkey, entry, "expected 'id: components[: expression]'");
        DirichletCondition c;
        c.text        = entry;
        c.boundary_id = parse_id(dkey, entry, parts[0]);
        c.components  = {{false, false, false}};
        for (const char ch : parts[1])
          {
            if (ch < 'x' || ch > 'z')
              bad_entry(dkey,
                        entry,
                        "components must be letters among x, y, z");
            c.components[ch - 'x'] = true;
          }
        // One expression for all listed components, or one per component x, y,
        // z.
        std::vector<std::string> exprs = {"0"};
        if (parts.size() == 3)
          exprs = split_outside_parentheses(parts[2], ',');
        if (exprs.size() == 1)
          exprs = {exprs[0], exprs[0], exprs[0]};
        if (exprs.size() != 3)
          bad_entry(dkey,
                    entry,
                    "give one displacement expression or three (x, y, z)");
        c.displacement = make_function(dkey, entry, exprs);
        dirichlet.push_back(c);
      }
    const std::string tkey = "Tractions";
    for (const auto &entry : split_outside_parentheses(prm.get(tkey), ';'))
      {
        const auto parts = split_outside_parentheses(entry, ':');
        if (parts.size() != 2)
          bad_entry(tkey, entry, "expected 'id: t_x, t_y, t_z'");
        const auto comps = split_outside_parentheses(parts[1], ',');
        if (comps.size() != 3)
          bad_entry(tkey, entry, "a traction needs 3 components");
        neumann.push_back({parse_id(tkey, entry, parts[0]),
                           false,
                           make_function(tkey, entry, comps),
                           entry});
      }
    const std::string pkey = "Pressures";
    for (const auto &entry : split_outside_parentheses(prm.get(pkey), ';'))
      {
        const auto parts = split_outside_parentheses(entry, ':');
        if (parts.size() != 2)
          bad_entry(pkey, entry, "expected 'id: p'");
        neumann.push_back({parse_id(pkey, entry, parts[0]),
                           true,
                           make_function(pkey, entry, {parts[1]}),
                           entry});
      }
    const std::string bkey  = "Body force";
    const auto        comps = split_outside_parentheses(prm.get(bkey), ',');
    if (comps.size() != 3)
      bad_entry(bkey, prm.get(bkey), "a body force needs 3 components");
    body_force = make_function(bkey, prm.get(bkey), comps);
    prm.leave_subsection();
  }

  std::vector<types::boundary_id>
  BoundaryParameters::loaded_boundaries() const
  {
    std::vector<types::boundary_id> ids;
    for (const auto &c : dirichlet)
      ids.push_back(c.boundary_id);
    for (const auto &c : neumann)
      ids.push_back(c.boundary_id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
  }

  std::string
  BoundaryParameters::describe() const
  {
    std::string out;
    const auto  add = [&out](const std::string &key, const std::string &text) {
      out += (out.empty() ? "" : "; ") + key + " '" + text + "'";
    };
    for (const auto &c : dirichlet)
      add("Dirichlet boundaries", c.text);
    for (const auto &c : neumann)
      add(c.is_pressure ? "Pressures" : "Tractions", c.text);
    return out;
  }

  std::vector<std::string>
  BoundaryParameters::time_independent_loads(const double t1,
                                             const double t2) const
  {
    const auto constant = [t1, t2](Function<3> &f) {
      const Point<3> origin;
      bool           nonzero = false, same = true;
      for (unsigned int c = 0; c < f.n_components; ++c)
        {
          f.set_time(t1);
          const double a = f.value(origin, c);
          f.set_time(t2);
          const double b = f.value(origin, c);
          same           = same && a == b;
          nonzero        = nonzero || a != 0.;
        }
      return same && nonzero;
    };
    std::vector<std::string> loads;
    for (const auto &c : neumann)
      if (constant(*c.value))
        loads.push_back(std::string(c.is_pressure ? "Pressures" : "Tractions") +
                        " '" + c.text + "'");
    if (body_force && constant(*body_force))
      loads.emplace_back("Body force");
    return loads;
  }

  std::vector<PrmStatement>
  prm_statements(const std::string &text)
  {
    std::vector<PrmStatement> statements;
    std::vector<std::string>  path; // open subsections
    std::istringstream        lines(text);
    std::string               line, logical;
    unsigned int              number = 0, start = 0;
    while (std::getline(lines, line))
      {
        ++number;
        if (logical.empty())
          start = number;
        line = Utilities::trim(line);
        if (!line.empty() && line.back() == '\\')
          {
            logical += line.substr(0, line.size() - 1);
            continue;
          }
        logical += line;
        std::string l = Utilities::trim(logical.substr(0, logical.find('#')));
        logical.clear();
        std::string lower = l;
        for (char &c : lower)
          c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        auto keyword = [&](const std::string &k) {
          return lower.size() > k.size() &&
                 lower.compare(0, k.size(), k) == 0 &&
                 (lower[k.size()] == ' ' || lower[k.size()] == '\t');
        };
        if (keyword("subsection"))
          path.push_back(Utilities::trim(l.substr(10)));
        else if (lower == "end" && !path.empty())
          path.pop_back();
        else if (keyword("include"))
          statements.push_back({Utilities::trim(l.substr(7)), "", start, true});
        else if (keyword("set"))
          {
            const auto  eq = l.find('=');
            std::string name;
            for (const auto &s : path)
              name += s + "/";
            name += Utilities::trim(
              l.substr(3,
                       eq == std::string::npos ? std::string::npos : eq - 3));
            statements.push_back(
              {name,
               eq == std::string::npos ? "" : Utilities::trim(l.substr(eq + 1)),
               start,
               false});
          }
      }
    return statements;
  }

  void
  BoundaryParameters::check_against_mesh(
    const std::vector<types::boundary_id> &mesh_ids) const
  {
    std::string existing;
    for (const auto id : mesh_ids)
      existing += (existing.empty() ? "" : ", ") + std::to_string(id);
    auto in_mesh = [&](const types::boundary_id id) {
      return std::find(mesh_ids.begin(), mesh_ids.end(), id) != mesh_ids.end();
    };
    const std::string where = "Boundary conditions/";
    for (const auto &c : dirichlet)
      AssertThrow(in_mesh(c.boundary_id),
                  ExcMessage(where + "Dirichlet boundaries: '" + c.text +
                             "': the mesh has no boundary id " +
                             std::to_string(c.boundary_id) +
                             " (its boundary ids: " + existing + ")"));
    for (const auto &c : neumann)
      AssertThrow(in_mesh(c.boundary_id),
                  ExcMessage(
                    where + (c.is_pressure ? "Pressures" : "Tractions") +
                    ": '" + c.text + "': the mesh has no boundary id " +
                    std::to_string(c.boundary_id) +
                    " (its boundary ids: " + existing + ")"));
    AssertThrow(!dirichlet.empty(),
                ExcMessage(where +
                           "Dirichlet boundaries is empty: without a "
                           "prescribed displacement the body can move as a "
                           "rigid body and the problem has no unique solution "
                           "(the mesh's boundary ids: " +
                           existing + ")"));
    for (std::size_t i = 0; i < dirichlet.size(); ++i)
      for (std::size_t j = i + 1; j < dirichlet.size(); ++j)
        if (dirichlet[i].boundary_id == dirichlet[j].boundary_id)
          for (unsigned int d = 0; d < 3; ++d)
            AssertThrow(
              !(dirichlet[i].components[d] && dirichlet[j].components[d]),
              ExcMessage(where + "Dirichlet boundaries: '" + dirichlet[i].text +
                         "' and '" + dirichlet[j].text +
                         "' both prescribe component " +
                         std::string(1, char('x' + d)) + " of boundary id " +
                         std::to_string(dirichlet[i].boundary_id) +
                         "; give each component once"));
    for (const auto &n : neumann)
      {
        std::array<bool, 3> fixed = {{false, false, false}};
        for (const auto &c : dirichlet)
          if (c.boundary_id == n.boundary_id)
            for (unsigned int d = 0; d < 3; ++d)
              fixed[d] = fixed[d] || c.components[d];
        AssertThrow(!(fixed[0] && fixed[1] && fixed[2]),
                    ExcMessage(where +
                               (n.is_pressure ? "Pressures" : "Tractions") +
                               ": '" + n.text + "': boundary id " +
                               std::to_string(n.boundary_id) +
                               " has all three displacement components "
                               "prescribed (Dirichlet boundaries), so this "
                               "load would do nothing; remove one of the two"));
      }
  }

  void
  ProblemParameters::declare_parameters(ParameterHandler &prm)
  {
    MeshParameters::declare_parameters(prm);
    DiscretisationParameters::declare_parameters(prm);
    TimeSteppingParameters::declare_parameters(prm);
    NewtonParameters::declare_parameters(prm);
    LinearSolverParameters::declare_parameters(prm);
    OutputParameters::declare_parameters(prm);
    BoundaryParameters::declare_parameters(prm);
  }

  void
  ProblemParameters::parse_parameters(ParameterHandler &prm)
  {
    mesh.parse_parameters(prm);
    discretisation.parse_parameters(prm);
    time.parse_parameters(prm);
    newton.parse_parameters(prm);
    linear_solver.parse_parameters(prm);
    output.parse_parameters(prm);
    boundary.parse_parameters(prm);
  }
} // namespace femxdem::fem

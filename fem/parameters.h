/**
 * @file fem/parameters.h
 * Parameter groups of a boundary-value problem (deal.II ParameterHandler),
 * and the parsed problem description (boundary conditions as Function
 * objects) that the solver works with. Units: SI (m, Pa, N, s).
 *
 * Boundary conditions are lists of entries separated by ';':
 *   Dirichlet boundaries = 0: x; 2: y; 4: z; 5: z: -1e-3*t
 *       boundary id : components (any of x, y, z) [: displacement expression]
 *       (no expression: fixed, 0; one expression for all listed components
 *       or three, for x, y, z); expressions in x, y, z, t [m]
 *   Tractions = 3: 0, 0, -1e5*t          boundary id : t_x, t_y, t_z [Pa]
 *   Pressures = 1: 1e5                   boundary id : p [Pa] (t = -p n)
 *   Body force = 0, 0, -9.81*2000        b_x, b_y, b_z [N/m^3]
 * Components inside an entry are separated by ',' outside parentheses, so
 * if(t<1, t, 1) is one expression.
 */
#ifndef FEMXDEM_FEM_PARAMETERS_H
#define FEMXDEM_FEM_PARAMETERS_H

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/fe/component_mask.h>

#include <memory>
#include <string>
#include <vector>

namespace femxdem::fem
{
  using namespace dealii;

  struct MeshParameters
  {
    /** box | cylinder | file */
    std::string               type = "box";
    Point<3>                  lower{0, 0, 0}, upper{1, 1, 1};
    std::vector<unsigned int> subdivisions{1, 1, 1};
    double                    radius = 0.5, height = 1.0;
    unsigned int              cylinder_layers = 1;
    std::string               file;
    unsigned int              global_refinements = 0;
    double                    distortion         = 0;
    unsigned int              distortion_seed    = 1;
    /** id: x0,y0,z0,x1,y1,z1 entries: coarse cells with centre inside get the
     * id */
    std::string material_regions;
    /** id: x0,y0,z0,x1,y1,z1 entries: coarse boundary faces with centre inside
     * get the id */
    std::string boundary_regions;

    /** The section's entries, one table (fem/parameter_table.h): declared
     *  with the member defaults above, parsed into the members. */
    template <class Table>
    void
    entries(Table &t);

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  struct DiscretisationParameters
  {
    unsigned int degree           = 1;
    unsigned int quadrature_order = 2;

    /** The section's entries, one table (fem/parameter_table.h): declared
     *  with the member defaults above, parsed into the members. */
    template <class Table>
    void
    entries(Table &t);

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  struct TimeSteppingParameters
  {
    double end_time = 1, initial_step = 0.1, minimum_step = 1e-6,
           maximum_step        = 1;
    double       growth_factor = 1.5, cut_factor = 0.5;
    unsigned int easy_iterations = 4;

    /** The section's entries, one table (fem/parameter_table.h): declared
     *  with the member defaults above, parsed into the members. */
    template <class Table>
    void
    entries(Table &t);

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  struct NewtonParameters
  {
    unsigned int max_iterations = 15;
    double residual_tolerance   = 1e-8; ///< relative to the internal force norm
    double absolute_tolerance   = 1e-10; ///< [N]
    bool   line_search          = true;
    unsigned int max_line_search = 5;
    /** full (tangent every iteration) | modified (tangent once per step) |
     *  BFGS (tangent once per step, quasi-Newton updates of its inverse) */
    std::string variant = "full";
    /** BFGS: a pair (s, y) is kept only if its secant stiffness relative to
     *  K_0, y.s / (s.K_0 s), is at least this (docs/newton.md). */
    double bfgs_minimum_curvature = 1e-2;
    /** residual: |R_free| <= max(rtol |f|, atol); displacement: the
     *  correction |du| <= Displacement tolerance * |u - u_n| (YADE's FEMxDEM
     *  criterion, u - u_n the step's increment) */
    std::string criterion              = "residual";
    double      displacement_tolerance = 1e-2;
    /** Acceptance at the noise floor (residual criterion; docs/newton.md):
     *  with m = stagnation_iterations > 0, a step whose smallest |R| of its
     *  last m evaluations (corrections and line-search tries) is above 0.9
     *  times the smallest before them is accepted if |R| <=
     *  stagnation_tolerance * |f|. 0 = off. */
    unsigned int stagnation_iterations = 0;
    double       stagnation_tolerance  = 0.1;

    /** The section's entries, one table (fem/parameter_table.h): declared
     *  with the member defaults above, parsed into the members. */
    template <class Table>
    void
    entries(Table &t);

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  struct LinearSolverParameters
  {
    /** CG | GMRES | direct */
    std::string  type      = "CG";
    double       tolerance = 1e-10; ///< relative to the right-hand side norm
    unsigned int max_iterations = 2000;
    double       amg_threshold  = 0.5;

    /** The section's entries, one table (fem/parameter_table.h): declared
     *  with the member defaults above, parsed into the members. */
    template <class Table>
    void
    entries(Table &t);

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  struct OutputParameters
  {
    std::string  directory = "output";
    unsigned int every     = 1;
    bool         vtu = true, hdf5 = false;
    unsigned int verbosity = 1;
    /** Checkpoint every N steps into <directory>/checkpoint; 0: never. */
    unsigned int checkpoint_every = 0;
    /** Write every Gauss point's position, stress and state variables to
     *  <directory>/gauss_points_NNNN.h5 with the field output. */
    bool gauss_point_data = false;
    /** State variables whose RMS, max |.| and location are written per step
     *  to <directory>/summary.tsv. */
    std::vector<std::string> summary_variables;

    /** The section's entries, one table (fem/parameter_table.h): declared
     *  with the member defaults above, parsed into the members. */
    template <class Table>
    void
    entries(Table &t);

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  struct DirichletCondition
  {
    types::boundary_id           boundary_id;
    std::array<bool, 3>          components;
    std::shared_ptr<Function<3>> displacement; ///< 3 components [m]
    std::string                  text;
  };

  struct NeumannCondition
  {
    types::boundary_id boundary_id;
    bool               is_pressure; ///< true: value(0) = p, t = -p n
    std::shared_ptr<Function<3>>
                value; ///< 3 components (traction) or 1 (pressure) [Pa]
    std::string text;
  };

  struct BoundaryParameters
  {
    std::vector<DirichletCondition> dirichlet;
    std::vector<NeumannCondition>   neumann;
    std::shared_ptr<Function<3>> body_force; ///< 3 components [N/m^3] or null

    static void
    declare_parameters(ParameterHandler &prm);
    /** Parses the lists; throws naming the key and the entry that is wrong. */
    void
    parse_parameters(ParameterHandler &prm);

    /** Boundary ids that carry a condition, sorted, unique. */
    std::vector<types::boundary_id>
    loaded_boundaries() const;

    /** The conditions as written, for messages: "Dirichlet boundaries
     *  '5: xyz: 0, 0, -1e-3*t'; Pressures '0: 1e12'". */
    std::string
    describe() const;

    /**
     * The tractions and pressures (and a body force) whose values at the
     * origin are the same at times @p t1 and @p t2 and not zero, as written:
     * loads applied in full whatever the step size, which cutting a load
     * step cannot reduce. Sets the functions' time (callers set it again
     * before they use them).
     */
    std::vector<std::string>
    time_independent_loads(const double t1, const double t2) const;

    /**
     * Checks the conditions against the boundary ids @p mesh_ids of the mesh
     * (before the first step), throwing a message that names the entry and
     * the ids that exist: every condition's id is in the mesh; at least one
     * Dirichlet condition (without any, rigid-body modes make K singular;
     * one that leaves some rigid-body mode free is not detected); no
     * displacement component of a face is prescribed twice; no traction or
     * pressure on a face whose three components are all prescribed (the load
     * would be lost without a word).
     */
    void
    check_against_mesh(const std::vector<types::boundary_id> &mesh_ids) const;
  };

  /** One 'set' (or 'include') statement of a .prm text. */
  struct PrmStatement
  {
    /** "Subsection/Sub/key" as written (for include: the file name). */
    std::string  name;
    std::string  value;       ///< after '=', trimmed ('' for include)
    unsigned int line    = 0; ///< first line of the statement (1-based)
    bool         include = false;
  };

  /**
   * The set and include statements of a .prm text, in order, with their
   * subsection paths, read as deal.II reads them: keywords case-insensitive,
   * '#' starts a comment, a trimmed line ending in a backslash continues on
   * the next line. Used by the apps' input checks (apps/parameter_file.h)
   * and the checkpoint's parameter digest (fem/checkpoint.cc).
   */
  std::vector<PrmStatement>
  prm_statements(const std::string &text);

  struct ProblemParameters
  {
    MeshParameters           mesh;
    DiscretisationParameters discretisation;
    TimeSteppingParameters   time;
    NewtonParameters         newton;
    LinearSolverParameters   linear_solver;
    OutputParameters         output;
    BoundaryParameters       boundary;

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);
  };

  /** Splits @p text at @p separator outside parentheses; trims each piece;
   *  drops empty pieces. */
  std::vector<std::string>
  split_outside_parentheses(const std::string &text, const char separator);
} // namespace femxdem::fem

#endif

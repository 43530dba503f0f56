#ifndef femxdem_dem_rve_h
#define femxdem_dem_rve_h

/**
 * @file
 * Periodic bonded DEM RVE: the PFC3D-equivalent cycle of spec 2.1 in a
 * periodic cell driven by mixed strain-rate/stress control (spec 2.8-2.9).
 *
 * Per step: (i) neighbour rebuild if a particle moved more than half the
 * skin (fluctuating displacement plus the affine change of the cell since
 * the last rebuild); (ii) contact law (dem/laws/bonded_rolling_twisting.h)
 * for every pair, forces scattered, Love-Weber stress accumulated; (iii) cell
 * velocity gradient from the control; (iv) leapfrog (spec N1-N2) with
 * Cundall local damping of the fluctuating motion (spec N3, YADE's
 * mid-step-velocity form); (v) positions and cell.
 *
 * The contact loop is instantiated for each ContactFeatures combination and
 * the one matching the scene is chosen once per rebuild (no bonds left,
 * beta = 0, F_v = 0 each remove their work at compile time).
 */

#include "dem/contact_parameters.h"
#include "dem/neighbor_search.h"
#include "dem/rve_state.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace femxdem::dem
{
  namespace lanes
  {
    struct BlockView;
    struct ContactResults;
  } // namespace lanes

  /** Numerical parameters of an RVE run, with the contact model. */
  struct RveParameters
  {
    ContactParameters contact;
    /** Verlet skin as a fraction of the smallest radius [-]. */
    double skin_factor = 0.3;
    /** Fixed time step [s]; 0 = automatic (spec 2.4, at each rebuild). */
    double time_step = 0.;
    /** Safety factor f_s of the automatic time step (spec N4) [-]. */
    double time_step_safety = 0.5;
    /** Multiplier of the inertial masses (density scaling, spec 2.5) [-]. */
    double density_scaling = 1.;
    /** A step moving a particle more than this fraction of its radius is a
     * blow-up [-]. */
    double max_step_displacement = 0.1;
    /** Keep the energy balance (RveState::energy, docs/energy_balance.md):
     *  contacts then go through the kernel one at a time with its energy
     *  terms (the same forces, bitwise), and the integrator counts damping
     *  and FIRE losses. Off: none of that work is done. */
    bool track_energy = false;

    void
    validate() const;
  };

  /**
   * Build an RVE state from Cartesian positions @p positions [m] and radii
   * @p radii [m] in the cell with base vectors (columns of) @p h [m].
   * Checks every value (finite, positive radius, proper cell) and throws
   * dem::Error naming the particle and value otherwise.
   */
  RveState
  make_rve_state(const Eigen::Matrix3d              &h,
                 const std::vector<Eigen::Vector3d> &positions,
                 const std::vector<double>          &radii,
                 const RveParameters                &parameters);

  /**
   * FIRE relaxation (fast inertial relaxation engine: Bitzek et al., PRL 97,
   * 170201, 2006; the semi-implicit-Euler form of Guenole et al., Comput.
   * Mater. Sci. 175, 109584, 2020; spec N5): while active, each
   * step mixes the velocities towards the force direction, v <- (1 - a) v +
   * a |v| F / |F| (rotations likewise with the torques), grows the time step
   * by `increase` (at most max_time_step_factor x the engine's step) and
   * shrinks a by alpha_shrink after `delay` steps of positive power P = F.v
   * + T.omega, and at P <= 0 stops every particle, halves the step (never
   * below the engine's) and resets a. Meant for steps at a fixed cell
   * (L = 0): the static state it reaches is the same, only the path there is
   * faster. Dimensionless parameters.
   */
  struct FireRelaxation
  {
    double       max_time_step_factor = 2.;
    unsigned int delay                = 5;
    double       increase             = 1.1;
    double       decrease             = 0.5;
    double       alpha_start          = 0.1;
    double       alpha_shrink         = 0.99;
    /** Keep Cundall local damping on during FIRE steps. */
    bool local_damping = false;
  };

  /** A periodic RVE: state + parameters + control + reusable workspace. */
  class PeriodicRve
  {
  public:
    PeriodicRve(const RveParameters &parameters, const RveState &state);

    /** Set the control applied from the next step on. */
    void
    set_control(const CellControl &control);

    const CellControl &
    control() const
    {
      return cell_control;
    }

    /** Advance @p n_steps steps. Throws dem::Error on a blow-up. */
    void
    run(const std::uint64_t n_steps);

    /**
     * Install bonds between every pair whose surface gap is below g_c R_b
     * (spec 1.8), stress-free, then refresh the measurements. Returns the
     * number of bonds installed. Replaces any earlier bonds.
     */
    std::size_t
    install_bonds();

    /**
     * Recompute forces and measurements of the current configuration
     * without moving anything (used after loading a state or installing
     * bonds). Contact histories advance by a zero increment only.
     */
    void
    refresh_measurements();

    /**
     * Contacts evaluated per SIMD group: 4 (AVX2, the default where the
     * processor has it), 2 (SSE2, the default elsewhere) or 1 (the scalar
     * law only). All give bitwise the same state (in FEMXDEM_NATIVE builds
     * only up to round-off); the switch exists so that tests can assert it
     * and benchmarks can measure it.
     */
    void
    set_contact_lanes(int lanes);

    /** Current contacts per SIMD group (set_contact_lanes()). */
    int
    contact_lanes_in_use() const
    {
      return contact_lanes;
    }

    const RveState &
    state() const
    {
      return current;
    }

    /** Replace the state (copy into the existing buffers). */
    void
    set_state(const RveState &state);

    /**
     * Replace the state by one that an engine with these parameters saved
     * during a run (a checkpoint), so that the run continues exactly: as
     * set_state, but the state's time step is kept. set_state recomputes it
     * from the current pair list, which differs from the time step the
     * running engine uses (set at its last rebuild) once bonds have broken
     * since that rebuild.
     */
    void
    continue_state(const RveState &state);

    const RveParameters &
    parameters() const
    {
      return rve_parameters;
    }

    /** Start (or stop) keeping the energy balance from the next step on
     *  (RveParameters::track_energy; a restart begins a new balance). */
    void
    set_energy_tracking(bool on);

    /** Change the contact parameters (e.g. preparation friction). */
    void
    set_contact_parameters(const ContactParameters &contact);

    const Measurements &
    measurements() const
    {
      return current.measurements;
    }

    /** Mean particle diameter d_mean [m] (of the inertial number). */
    double
    mean_particle_diameter() const
    {
      return mean_diameter;
    }

    /** Verlet skin [m]. */
    double
    skin() const
    {
      return skin_distance;
    }

    /** Run FIRE steps (FireRelaxation) from now on, starting at the
     *  engine's time step with a = alpha_start. */
    void
    start_fire(const FireRelaxation &fire);

    /** Back to the damped steps at the engine's time step. */
    void
    stop_fire();

    /** Critical time step of the current network (spec N4), unscaled by safety
     * [s]. */
    double
    critical_time_step() const;

    /** Overlap of pair @p k at which critical_time_step() evaluates a law
     *  whose stiffness grows with the overlap: the current one, at least
     *  1e-3 of the common radius [m]. */
    double
    time_step_overlap(std::size_t k) const;

  private:
    template <class Features>
    void
    run_steps(const std::uint64_t n_steps);

    /** What one force evaluation sums over its contacts. */
    struct ForceSums
    {
      /** sum f2 branch^T over bonded and unbonded contacts [N m]. */
      Eigen::Matrix3d bonded   = Eigen::Matrix3d::Zero();
      Eigen::Matrix3d unbonded = Eigen::Matrix3d::Zero();
      double          force    = 0.; ///< sum |f| [N]
      std::uint64_t   active = 0, n_bonded = 0, touching = 0;
      /** Energy terms (track_energy only) [J]: stored, and dissipated by
       *  the sliders and bond breakage in this evaluation. */
      double elastic = 0., sliding = 0., rolling = 0., twisting = 0.,
             breakage = 0.;
    };

    /** The forces of the current state over the step @p dt, in named
     *  steps: block_view(), then per block of pairs
     *  gather_block_geometry(), select_near_pairs(), run_contact_groups()
     *  (the kernel, and finish_contact() for each contact), then
     *  store_measurements() and add_energy_terms(). */
    template <class Features>
    void
    compute_forces(const double dt);
    /** The kernel's view of the block scratch, pairs, bonds and particles. */
    lanes::BlockView
    block_view(double dt);
    /** Branch vectors and squared distances of pairs [k0, k0 + m). */
    void
    gather_block_geometry(std::size_t k0, std::size_t m);
    /** The block positions of the pairs of [k0, k0 + m) that are bonded or
     *  touching (into block.near); the others are reset if they were
     *  active (their springs' energy released into @p sums). Returns how
     *  many are near. */
    template <class Features>
    std::size_t
    select_near_pairs(std::size_t k0, std::size_t m, ForceSums &sums);
    /** The kernel on the near pairs of the block at @p k0, in groups of 4
     *  (AVX2), 2 and 1, each contact finished in order. */
    template <class Features>
    void
    run_contact_groups(lanes::BlockView &view,
                       std::size_t       k0,
                       std::size_t       m_near,
                       ForceSums        &sums);
    /** Contact @p k (block position @p l) from lane @p s of the kernel's
     *  results: bond removal, forces and torques on the particles, stress
     *  sums and counts, servo stiffness. */
    template <class Features>
    void
    finish_contact(std::size_t                  k,
                   std::size_t                  l,
                   const lanes::ContactResults &r,
                   int                          s,
                   ForceSums                   &sums);
    /** The servo's stiffness share of the active pair @p k (block position
     *  @p l, particles @p i, @p j, bond @p b): its particle stiffnesses at
     *  the current overlap where it touches, plus its bond's. */
    template <class Features>
    void
    add_contact_servo_stiffness(std::size_t            k,
                                std::size_t            l,
                                std::uint32_t          i,
                                std::uint32_t          j,
                                std::int32_t           b,
                                bool                   touching,
                                bool                   bonded,
                                const Eigen::Vector3d &branch);
    /** The energy terms of one evaluation into the accounts. */
    void
    add_energy_terms(const ForceSums &sums, double dt);
    /** The measurements of the state from compute_forces' sums (Love-Weber
     *  stress, bonded and unbonded, counts, e, B_N, B_0) and the servo
     *  stiffness divided by the volume. */
    void
    store_measurements(const Eigen::Matrix3d &sum_bonded,
                       const Eigen::Matrix3d &sum_unbonded,
                       double                 sum_force,
                       std::uint64_t          n_active,
                       std::uint64_t          n_bonded,
                       std::uint64_t          n_touching);

    /** Throw dem::Error unless every perpendicular width of the cell
     *  exceeds twice the interaction range (largest diameter + skin). */
    void
    require_cell_wide_enough() const;

    /** Wrap reduced positions into [0, 1) and refresh the Cartesian ones. */
    void
    wrap_positions();
    void
    rebuild_neighbor_list();
    void
    update_velocity_gradient(const double dt);
    void
    integrate(const double dt);
    /** Sum of 1/2 m v^2 + 1/2 I w^2 over the particles [J]. */
    double
    kinetic_energy_of_fluctuations() const;
    /** Sum of F . v + T . w over the particles, for the current forces and
     *  velocities [W]. */
    double
    contact_power() const;
    bool
    rebuild_needed() const;
    void
    select_features();
    /** Sizes current.pairs.law_history for the law
     *  (law_history_values per pair): zeros where it held another count, or
     *  always where @p reset (the law changed: another law's own history
     *  does not carry over). */
    void
    fit_law_history(bool reset);

    /** 4 where lanes::avx2_available(), else 2. */
    static int
    default_contact_lanes();

    RveParameters rve_parameters;
    RveState      current;
    CellControl   cell_control;
    double        skin_distance = 0.;
    double        solid_volume  = 0.;
    double        mean_diameter = 0.;
    double        min_radius    = 0.;

    /** Which instantiation of run_steps the scene uses. */
    int feature_index = 0;
    /** law_history_size() of the law: values of its own history per pair. */
    std::size_t law_history_values = 0;
    /** The given time step was checked against the critical one (once per
     *  engine, at its first neighbour-list build). */
    bool time_step_checked = false;
    /** current.time_step from the parameters: the given Time step (checked
     *  against the critical one once per engine) or safety x critical. */
    void
    update_time_step();

    // Workspace: not part of the state, reused to avoid allocation.
    NeighborSearch             search;
    std::vector<PairCandidate> candidates;
    RveState                   scratch;
    /** Particle-interaction stiffnesses of each pair (derived from the
     *  radii and the contact parameters; refreshed with the pair list). */
    std::vector<PairStiffness> pair_stiffnesses;
    /** Scratch of one block of pairs in compute_forces (indexed by the
     *  block position): branch, normal and squared distance of the current
     *  step, and the positions of the pairs that are bonded or touching
     *  (the only ones the contact law visits). */
    struct BlockScratch
    {
      std::vector<double>        bx, by, bz;       ///< branch [m]
      std::vector<double>        nx, ny, nz;       ///< normal [-]
      std::vector<double>        squared_distance; ///< |branch|^2 [m^2]
      std::vector<std::uint32_t> near;
      /** Sizes every array to @p n (allocates only the first time). */
      void
      resize(const std::size_t n)
      {
        for (std::vector<double> *a : {&bx, &by, &bz, &nx, &ny, &nz})
          a->resize(n);
        squared_distance.resize(n);
        near.resize(n);
      }
    };
    BlockScratch block;
    /** Pairs per block of compute_forces (scratch 7 x 8 x 64 B = 3.5 KiB). */
    static constexpr std::size_t pair_block = 64;
    void
                                update_pair_stiffnesses();
    mutable std::vector<double> stiffness_translational;
    mutable std::vector<double> stiffness_rotational;
    Eigen::Matrix<double, 6, 1> servo_stiffness =
      Eigen::Matrix<double, 6, 1>::Zero();
    bool servo_active = false;
    /** Contacts per SIMD group, see set_contact_lanes(). */
    int             contact_lanes            = default_contact_lanes();
    Eigen::Matrix3d next_velocity_gradient   = Eigen::Matrix3d::Zero();
    double          interaction_range        = 0.;
    double          max_displacement_squared = 0.;
    std::uint64_t   remaining_steps          = 0;
    /** FIRE state (start_fire()): parameters, its time step, mixing factor
     *  and steps of positive power in a row. */
    bool           fire_active = false;
    FireRelaxation fire;
    double         fire_time_step = 0.;
    double         fire_alpha     = 0.;
    unsigned int   fire_positive  = 0;
    /** The step of the last position update if it was a FIRE step (the
     *  contact-history increments of the next force evaluation use it), 0
     *  otherwise. */
    double fire_moved_dt = 0.;
    /** FIRE's update of the step (before the velocities move), from the
     *  power @p power = contact_power() of the step's forces. */
    void
    fire_power_check(double power);
  };
} // namespace femxdem::dem

#endif

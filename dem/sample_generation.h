#ifndef femxdem_dem_sample_generation_h
#  define femxdem_dem_sample_generation_h

/**
 * @file
 * Periodic sample preparation (spec 4.3): a loose "gas" of spheres with the
 * paper's grain-size distribution, then isotropic compaction by the stress
 * servo of the periodic cell. Reproducible from a seed: the generator is a
 * SplitMix64 stream (Steele, Lea & Flood 2014) with a fixed mapping to
 * doubles, so samples are identical across compilers and standard libraries.
 */

#  include "dem/rve.h"

#  include <cstdint>
#  include <functional>
#  include <string>

namespace femxdem::dem
{
  /** SplitMix64 pseudo-random stream with uniform doubles in [0, 1). */
  class RandomStream
  {
  public:
    explicit RandomStream(const std::uint64_t seed)
      : state(seed)
    {}

    std::uint64_t
    next()
    {
      std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
      z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z               = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      return z ^ (z >> 31);
    }

    double
    uniform()
    {
      return static_cast<double>(next() >> 11) * 0x1.0p-53;
    }

  private:
    std::uint64_t state;
  };

  /**
   * Diameter drawn from the mass-uniform distribution on [@p d_min, @p d_max]
   * (mass fraction linear in d, spec 4.2: number density ~ d^-3) for a
   * uniform variate @p u in [0, 1) [m].
   */
  double
  mass_uniform_diameter(const double u, const double d_min, const double d_max);

  /** Parameters of a loose periodic gas. */
  struct GasParameters
  {
    std::uint64_t n_particles    = 400;
    double        min_diameter   = 15e-6; ///< [m]
    double        max_diameter   = 25e-6; ///< [m]
    double        solid_fraction = 0.2;   ///< of the initial gas [-]
    std::uint64_t seed           = 1;
  };

  /**
   * Non-overlapping spheres in a cubic periodic cell: a jittered simple-cubic
   * lattice of spacing (V/N)^{1/3} with randomly drawn, randomly placed
   * diameters. Where the lattice cannot hold the largest sphere at the
   * requested solid fraction (N not a cube), the cell is enlarged so that the
   * lattice spacing is 1.1 times the largest diameter.
   */
  RveState
  generate_periodic_gas(const GasParameters &gas,
                        const RveParameters &parameters);

  /**
   * An FCC lattice of @p cells^3 cubic cells (4 cells^3 equal spheres of
   * radius @p radius [m]) in a cubic periodic cell, every nearest-neighbour
   * pair overlapping by @p overlap [m] (12 contacts per sphere), at rest: a
   * contact set that small motions do not change (the energy-conservation
   * test and benchmark, docs/energy_balance.md).
   */
  RveState
  fcc_lattice(int                  cells,
              double               radius,
              double               overlap,
              const RveParameters &parameters);

  /** Steps between the equilibrium checks of a compaction. */
  inline constexpr std::uint64_t compaction_check_interval = 200;

  /**
   * Progress of a long preparation: called at every check of a compaction
   * (every compaction_check_interval steps) with the stage name, the steps done
   * in that stage and the current measurements. It only reads; an empty
   * function is silent.
   */
  using PreparationProgress = std::function<
    void(const std::string &stage, std::uint64_t steps, const Measurements &)>;

  /** Outcome of a compaction or equilibration run. */
  struct EquilibriumResult
  {
    bool          converged = false;
    std::uint64_t steps     = 0;
  };

  /**
   * Compact isotropically to mean stress @p pressure (compression positive)
   * [Pa] with the stress servo, until |p - p*| <= @p tolerance p*, the
   * unbalanced-force ratio is <= @p unbalanced_tolerance and the servo is at
   * rest (|L_ij| <= 1 % of @p max_strain_rate), checking every
   * @p check_interval steps, at most @p max_steps steps.
   */
  EquilibriumResult
  compact_isotropically(
    PeriodicRve               &rve,
    const double               pressure,
    const double               max_strain_rate,
    const double               tolerance,
    const double               unbalanced_tolerance,
    const std::uint64_t        max_steps,
    const std::uint64_t        check_interval = compaction_check_interval,
    const PreparationProgress &progress       = {},
    const std::string         &stage          = "compaction");
} // namespace femxdem::dem

#endif

namespace femxdem::dem
{
  /** Preparation of a periodic sample from a gas (spec 4.3). */
  struct PreparationSettings
  {
    /** Isotropic compaction stress with the preparation friction [Pa]. */
    double preparation_pressure = 10e3;
    /** K0 preconsolidation sigma_zz after the friction reset [Pa]; 0 = skip. */
    double        k0_vertical_stress   = 12.5e3;
    double        max_strain_rate      = 1000.;
    double        unbalanced_tolerance = 1e-4;
    std::uint64_t max_steps            = 5000000;
    /** Progress reports of the compactions (see PreparationProgress). */
    PreparationProgress progress;
    /**
     * Called after every preparation of a target-void-ratio search with its
     * friction, void ratio (HUGE_VAL if it did not converge) and steps: a
     * search at the paper's size takes ~25 min of CPU per preparation.
     */
    std::function<void(double friction, double void_ratio, std::uint64_t steps)>
      preparation_done;
  };

  /** Outcome of a preparation. */
  struct PreparationResult
  {
    RveState state;
    double   preparation_friction = 0.;
    double   void_ratio           = 0.;
    /** sigma_xx / sigma_zz after K0 preconsolidation (0 if skipped). */
    double        k0         = 0.;
    std::uint64_t steps      = 0;
    int           iterations = 1;
    bool          converged  = false;
  };

  /**
   * Refuses (dem::Error naming the particle count and the smallest count
   * that could work) a gas too small to become a periodic RVE: even in a
   * loose packing (solid fraction 0.5; compaction makes it denser and its
   * cell narrower) its cell would be narrower than twice the interaction
   * range (largest diameter + skin) that the engine needs. Called by the
   * preparations below before any step, so that a too small sample fails at
   * once rather than after its compaction. Passing it is necessary, not
   * sufficient: a denser or sheared cell is narrower still, and the engine
   * checks the cell at every step.
   */
  void
  require_enough_particles(const RveState      &gas,
                           const RveParameters &parameters);

  /**
   * Compact @p gas isotropically with friction @p preparation_friction,
   * reset the friction to that of @p parameters, re-equilibrate, then
   * K0-preconsolidate (spec 4.3). No bonds are installed.
   */
  PreparationResult
  prepare_sample(const RveState            &gas,
                 const RveParameters       &parameters,
                 const PreparationSettings &settings,
                 const double               preparation_friction);

  /** Result of bracketed_search. */
  struct SearchResult
  {
    double x = 0., value = 0.;
    int    evaluations = 0;
    bool   converged   = false;
  };

  /**
   * Find x in [@p low, @p high] with |f(x) - @p target| <= @p tolerance for
   * an increasing f, by regula falsi kept 10 % away from the bracket ends
   * (robust when f is noisy, as e(mu_prep) of a small RVE is). f(low) and
   * f(high) must bracket the target (else dem::Error naming both values).
   * Returns the best point found if @p max_evaluations do not suffice.
   */
  SearchResult
  bracketed_search(const std::function<double(double)> &f,
                   const double                         low,
                   const double                         high,
                   const double                         target,
                   const double                         tolerance,
                   const int                            max_evaluations);

  /**
   * prepare_sample with the preparation friction found by bisection on
   * [@p friction_low, @p friction_high] so that the void ratio after K0
   * preconsolidation is @p target_void_ratio +- @p tolerance (spec 4.3:
   * higher friction gives a looser sample). Throws if the target is outside
   * the range reached at the two ends; returns the closest sample with
   * converged = false if @p max_iterations do not suffice.
   */
  PreparationResult
  prepare_sample_to_void_ratio(const RveState            &gas,
                               const RveParameters       &parameters,
                               const PreparationSettings &settings,
                               const double               target_void_ratio,
                               const double               tolerance     = 0.005,
                               const double               friction_low  = 0.,
                               const double               friction_high = 1.,
                               const int                  max_iterations = 12);
} // namespace femxdem::dem

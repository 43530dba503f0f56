/**
 * @file coupling/rve_material_point.h
 * The FEM x DEM material point: fem::MaterialPoint implemented with a
 * periodic bonded DEM RVE (dem::PeriodicRve), and its model "dem rve".
 *
 * Strain increment (spec PC4, Guo & Zhao 2014): for a trial displacement
 * gradient grad_u, the increment from the committed one, D = grad_u -
 * grad_u_n, is imposed as the velocity gradient L = D / (n dt) for
 *   n = max(Minimum steps, ceil(max_ij |D_ij| / Maximum strain per step))
 * DEM steps of the fixed time step dt, optionally followed by Relaxation
 * steps at L = 0; the Love-Weber stress (eq. 23) is returned. Two adaptive
 * criteria of the RVE's own quasi-static state (docs/quasi_static_rve.md)
 * may add steps: Maximum inertial number raises n until the inertial number
 * I = |sym D| d_mean sqrt(rho / p_n) / (n dt) (GDR MiDi 2004) is below it,
 * and Relaxation tolerance adds steps at L = 0 until the unbalanced-force
 * ratio (spec 2.5) is below it (or, Relaxation stress tolerance, until the
 * stress is steady to a tolerance over Relaxation check steps). Each trial
 * starts from a copy of the committed RVE state, so rejected iterations and
 * cut steps leave no trace; a trial equal to the committed gradient (or to
 * the last trial) returns the stored response without running the DEM.
 * With Continue trials below = r > 0, a trial whose gradient differs from
 * the last trial's by at most r times its increment (max |D_ij|) instead
 * runs only that correction from the last trial state: a Newton iteration
 * then costs the DEM steps of its correction, at the price of a path
 * dependence whose error benchmarks/time_vs_error measures. A failed step
 * (the solver evaluates the committed gradient) drops the trial states.
 * With Elastic prediction, a point whose last DEM increment was elastic (no
 * bond broke, no contact opened or closed, its stress change as predicted
 * within a tolerance) predicts its stress linearly from its last DEM state
 * (docs/elastic_prediction.md).
 *
 * Tangent: "relaxed network" (default; elastic stiffness of the current
 * contact network with the particles relaxed to equilibrium,
 * dem/contact_network.h), "contact stiffness" (its affine/Voigt bound),
 * "sample moduli" (isotropic K, G of the sample), "sample secant" (those
 * moduli scaled by the work secant of the point's increment from its
 * committed state, docs/newton.md) or "probe" (six strain probes of the
 * trial state, central differences of the stress, symmetrised).
 *
 * State variables of a point (committed): B_N (eq. 24), B_0 (eq. 25),
 * B_sigma (eq. 26 with the envelope eq. 27 of the parameters), eps_d_p
 * (AMBIG-8 with the sample's probed K, G), void ratio, coordination number,
 * intact-bond fraction, fabric anisotropy, B_sigma_law (eq. 28 or 29 on
 * eps_d_p), B_sigma_error = B_sigma_law - B_sigma, dem_steps.
 * Units SI, tension positive inside; soil quantities (p, q, eta, eps_d_p)
 * compression positive.
 */
#ifndef FEMXDEM_COUPLING_RVE_MATERIAL_POINT_H
#define FEMXDEM_COUPLING_RVE_MATERIAL_POINT_H

#include "dem/degradation_fits.h"
#include "dem/elastic_probe.h"
#include "dem/rve.h"
#include "fem/model_factory.h"

#include <atomic>
#include <limits>
#include <memory>

namespace femxdem::coupling
{
  struct RveModelParameters
  {
    /** Prepared samples (femxdem-rve HDF5 files), absolute paths. */
    std::vector<std::string> sample_files;
    double                   max_strain_per_step = 1e-5; ///< spec PC4 [-]
    unsigned int             min_steps           = 2;
    unsigned int             relaxation_steps    = 0;
    /** Relaxation tolerance: after an increment (and its Relaxation steps),
     *  steps at L = 0 until the unbalanced-force ratio is <= this, checked
     *  every relaxation_check steps, at most max_relaxation_steps (0: off). */
    double relaxation_tolerance = 0.;
    /** Relaxation stress tolerance: also stop (or, alone, run the steps at
     *  L = 0 until) the stress moved by at most this times |sigma| over one
     *  relaxation_check window (0: off). */
    double relaxation_stress_tolerance = 0.;
    /** Relaxation method = FIRE: the steps at L = 0 are FIRE steps
     *  (dem::FireRelaxation) with time steps up to fire_time_step_factor x
     *  the engine's; else the engine's damped steps. */
    bool         relaxation_fire       = false;
    double       fire_time_step_factor = 2.;
    unsigned int max_relaxation_steps  = 1000;
    unsigned int relaxation_check      = 10;
    /** Maximum inertial number: n is also at least the number of steps that
     *  keeps I = |sym D| d_mean sqrt(rho / p_n) / (n dt) <= this, with p_n
     *  the committed mean pressure, at least a tenth of the sample's (0: off;
     *  the strain criterion only). */
    double max_inertial_number = 0.;
    /** The tangent returned with the stress (entry Tangent). */
    enum class Tangent
    {
      relaxed_network,
      contact_stiffness,
      sample_moduli,
      sample_secant,
      probe
    };
    Tangent tangent = Tangent::relaxed_network;
    /** Tangent = sample secant: the least factor on the sample moduli
     *  (softening and noise are clamped to it). */
    double secant_minimum = 0.05;
    /** Tangent update = step: network tangents from the committed state,
     *  kept through a step (default: evaluation, recomputed per trial). */
    bool tangent_per_step = false;
    /** Continue trials below: a trial within this fraction of its
     *  increment from the last trial continues from that trial's state
     *  (0: every trial re-runs the increment from the committed state). */
    double continue_below = 0.;
    /** DEM steps per trial = fixed per load step: the n of a step's first
     *  trial serves all its Newton trials. */
    bool steps_per_step = false;
    /** Elastic prediction (docs/elastic_prediction.md): a point whose last
     *  DEM increment was elastic (network unchanged, stress change within
     *  elastic_prediction_tolerance of its prediction) answers from its last
     *  DEM state, sigma = sigma_d + predicted_change(sym(grad_u - grad_u_d))
     *  (secant of the last DEM increment along its strain, tangent across),
     *  while the step keeps the last step's direction (cosine >= 0.9), q/p
     *  stays within elastic_prediction_stress_ratio of the DEM state's, and
     *  at most elastic_prediction_every steps in a row; the pending strain
     *  is applied by the point's next DEM run. */
    bool         elastic_prediction              = false;
    double       elastic_prediction_tolerance    = 0.05;
    double       elastic_prediction_stress_ratio = 0.1;
    unsigned int elastic_prediction_every        = 5;
    double       probe_strain                    = 1e-6;
    unsigned int probe_steps                     = 20;
    /** Numerics of the RVEs (the contact model comes from the samples). */
    dem::RveParameters numerics;
    /** Eq. 27; the defaults are placeholders (placeholder_entries). */
    dem::StrengthEnvelope envelope{1.2, 1e5, 1e7, 2.};
    /** The fitted evolution law of B_sigma(eps_d^p) (Evolution law, parsed
     *  once): eq. 28 (parameters c_a, c_b) or eq. 29 (h_a, h_b). */
    enum class EvolutionLaw
    {
      exponential,
      hyperbolic
    };
    EvolutionLaw law   = EvolutionLaw::exponential;
    double       law_a = 30., law_b = 1.;
    /** The Strength envelope and Law parameter entries whose value equals
     *  (as numbers) its declared default, a placeholder not fitted to the
     *  samples: "Strength envelope = 1.2, 1e5, 1e7, 2", ... (a warning
     *  names them). */
    std::vector<std::string> placeholder_entries;
    /** Gauss points within history_radius of one of these locations [m]
     *  write their RVE history (series) and particle snapshots. */
    std::vector<dealii::Point<3>> history_points;
    double                        history_radius = 0.005;
    unsigned int                  snapshot_every = 5;
    std::string                   history_directory;
    /** Moduli for the plastic strains; 0: probe each sample once. */
    double bulk_modulus = 0., shear_modulus = 0.;

    /** The .prm entries with a fixed type, one table for declaration and
     *  parsing (fem/parameter_table.h): the defaults above are the
     *  only defaults. Sample files and History points are read by
     *  parse_parameters. */
    template <class Table>
    void
    entries(Table &table);

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    /** @p input_directory resolves relative sample file names. */
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const std::string        &input_directory,
                     const std::string        &output_directory = "output");
  };

  /** A loaded sample shared by the points that start from it. */
  struct RveSample
  {
    std::string   file;
    dem::RveState state;
    dem::RveParameters
      parameters; ///< numerics + the file's contact model, fixed dt
    dem::ElasticModuli moduli;
    dem::SoilStress    stress0;
    std::size_t        n_bonds0 = 0;
    /** Density scaling the sample was prepared with (its file's metadata;
     *  NaN if the file does not record it). The run's own value sets the
     *  masses (PeriodicRve). */
    double prepared_density_scaling = std::numeric_limits<double>::quiet_NaN();
  };

  class RveModel : public fem::ConstitutiveModel
  {
  public:
    /** Loads every sample (throws naming a bad file), fixes the time step. */
    explicit RveModel(const RveModelParameters &parameters);

    std::unique_ptr<fem::MaterialPoint>
    create_material_point(const fem::PointInfo &info) const override;

    std::vector<std::string>
    state_variable_names() const override;

    double
    cost_per_point() const override;

    /** Sample index of a point: a hash of (cell key, q), partition-free. */
    std::size_t
    sample_index(const fem::PointInfo &info) const;

    const std::vector<std::shared_ptr<const RveSample>> &
    samples() const
    {
      return loaded;
    }
    const RveModelParameters &
    parameters() const
    {
      return model_parameters;
    }

  private:
    RveModelParameters                            model_parameters;
    std::vector<std::shared_ptr<const RveSample>> loaded;
  };

  /** DEM particle-steps run by all RVE points of this process so far
   *  (trials, probes and rejected iterations included). */
  std::uint64_t
  dem_particle_steps_total();

  /** RVE evaluations of this process so far: re-run from the committed
   *  state (full), continued from the last trial state (continued), and
   *  answered from a stored response without DEM (cached). */
  struct RveCounters
  {
    std::atomic<std::uint64_t> full{0}, continued{0}, cached{0};
    /** Evaluations answered by Elastic prediction, without DEM. */
    std::atomic<std::uint64_t> predicted{0};
    /** DEM steps added by Relaxation tolerance (per RVE, summed), and the
     *  relaxations that stopped at Maximum relaxation steps above the
     *  tolerance. */
    std::atomic<std::uint64_t> relaxation_steps{0}, relaxation_capped{0};
  };
  RveCounters &
  rve_counters();

  /** Adds "dem rve" to @p registry. */
  void
  register_dem_models(fem::ModelRegistry &registry);
} // namespace femxdem::coupling

#endif

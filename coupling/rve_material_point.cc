#include "coupling/rve_material_point.h"

#include "coupling/dem_parameters.h"
#include "coupling/rve_history.h"
#include "coupling/rve_state_variables.h"
#include "coupling/rve_tangent.h"
#include "coupling/tensor_conversion.h"
#include "dem/assert.h"
#include "dem/contact_list.h"
#include "dem/conventions.h"
#include "dem/io/rve_state_bytes.h"
#include "dem/io/rve_state_hdf5.h"
#include "fem/models/linear_elastic.h"
#include "fem/output_files.h"
#include "fem/parameter_table.h"
#include "fem/paths.h"
#include "fem/quasi_static_solver.h"
#include "fem/voigt.h"

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>

namespace femxdem::coupling
{
  using fem::ChoiceNames;
  using fem::declare_entries;
  using fem::parse_entries;
  using fem::shortest_decimal;

  using namespace dealii;

  std::atomic<std::uint64_t> &
  dem_particle_steps()
  {
    static std::atomic<std::uint64_t> counter{0};
    return counter;
  }

  RveCounters &
  rve_counters()
  {
    static RveCounters counters;
    return counters;
  }

  namespace
  {
    /** dem/ and fem/ each name the Voigt order (neither includes the
     *  other): it must be one order. */
    constexpr bool
    voigt_orders_agree()
    {
      for (unsigned int v = 0; v < 6; ++v)
        for (unsigned int k = 0; k < 2; ++k)
          if (unsigned(dem::voigt_pairs[v][k]) != fem::voigt_pairs[v][k])
            return false;
      return true;
    }
    static_assert(voigt_orders_agree(),
                  "dem/conventions.h and fem/voigt.h differ in Voigt order");
  } // namespace

  namespace
  {
    const ChoiceNames<RveModelParameters::Tangent> &
    tangent_names()
    {
      using T                           = RveModelParameters::Tangent;
      static const ChoiceNames<T> names = {
        {T::contact_stiffness, "contact stiffness"},
        {T::relaxed_network, "relaxed network"},
        {T::sample_moduli, "sample moduli"},
        {T::sample_secant, "sample secant"},
        {T::probe, "probe"}};
      return names;
    }

    const ChoiceNames<RveModelParameters::EvolutionLaw> &
    evolution_law_names()
    {
      using L                           = RveModelParameters::EvolutionLaw;
      static const ChoiceNames<L> names = {{L::exponential, "exponential"},
                                           {L::hyperbolic, "hyperbolic"}};
      return names;
    }
  } // namespace

  template <class Table>
  void
  RveModelParameters::entries(Table &table)
  {
    table.number("Maximum strain per step",
                 max_strain_per_step,
                 Patterns::Double(0),
                 "Largest |D_ij| applied in one DEM step (spec PC4) [-]");
    table.count("Minimum steps",
                min_steps,
                Patterns::Integer(1),
                "DEM steps per increment, at least");
    table.count("Relaxation steps",
                relaxation_steps,
                Patterns::Integer(0),
                "DEM steps at L = 0 after each increment");
    table.number(
      "Relaxation tolerance",
      relaxation_tolerance,
      Patterns::Double(0),
      "After each increment (and its Relaxation steps): DEM steps at L = 0 "
      "until the unbalanced-force ratio (mean |net force| / mean |contact "
      "force|, spec 2.5) is at most this, checked every Relaxation check "
      "steps, at most Maximum relaxation steps (docs/quasi_static_rve.md); "
      "0: off");
    table.number(
      "Relaxation stress tolerance",
      relaxation_stress_tolerance,
      Patterns::Double(0),
      "After each increment: DEM steps at L = 0 until the stress changes by "
      "at most this times |sigma| (Frobenius) over one Relaxation check "
      "window (at least one window); with Relaxation tolerance as well, "
      "the first criterion met stops; at most Maximum relaxation steps "
      "(docs/quasi_static_rve.md); 0: off");
    table.flag_choice(
      "Relaxation method",
      relaxation_fire,
      "damped",
      "FIRE",
      "How the steps at L = 0 (Relaxation steps / tolerance) move the "
      "particles: damped = the engine's steps (Cundall local damping); FIRE "
      "= fast inertial relaxation (velocities mixed towards the forces, "
      "stopped at negative power, adaptive time step up to FIRE time step "
      "factor x the engine's; docs/quasi_static_rve.md)");
    table.number("FIRE time step factor",
                 fire_time_step_factor,
                 Patterns::Double(1),
                 "Largest FIRE time step over the engine's [-]");
    table.count("Relaxation check",
                relaxation_check,
                Patterns::Integer(1),
                "DEM steps between two checks of Relaxation tolerance");
    table.count("Maximum relaxation steps",
                max_relaxation_steps,
                Patterns::Integer(1),
                "Cap of the steps added by Relaxation tolerance");
    table.number(
      "Maximum inertial number",
      max_inertial_number,
      Patterns::Double(0),
      "The DEM steps of an increment are also at least those that keep the "
      "inertial number I = |sym D| d_mean sqrt(rho / p) / (n dt) at most this, "
      "p the committed mean pressure, at least a tenth of the sample's (spec "
      "2.5: <= 1e-3, 1e-4 for clean rate "
      "independence; docs/quasi_static_rve.md); 0: off");
    table.choice(
      "Tangent",
      tangent,
      tangent_names(),
      "contact stiffness: Voigt bound of the current contact network; "
      "relaxed network: stiffness of the current network with the particles "
      "relaxed to equilibrium (dem/contact_network.h, one sparse LDL^T of "
      "6 N unknowns per evaluation); sample "
      "moduli: isotropic K, G of the sample (probed once, or Bulk/Shear "
      "modulus); sample secant: those moduli softened along the point's "
      "increment from its committed state to its work secant (the last "
      "step's at the commit), at least Secant minimum times the elastic "
      "stiffness, elastic across it (docs/newton.md); probe: six strain "
      "probes of the trial state (6 x 2 x Probe steps more DEM steps)");
    table.number("Secant minimum",
                 secant_minimum,
                 Patterns::Double(1e-6, 1),
                 "Tangent = sample secant: the least factor a on the "
                 "sample moduli along the increment [-]");
    table.flag_choice(
      "Tangent update",
      tangent_per_step,
      "evaluation",
      "step",
      "For the two network tangents: 'evaluation' recomputes them for every "
      "trial state; 'step' computes them from the committed state (at the "
      "start and after every accepted step) and keeps them through the "
      "step's Newton iterations (cheaper, but the cube TTT case stalled with "
      "it: apps/bvp/README.md)");
    table.flag_choice(
      "DEM steps per trial",
      steps_per_step,
      "from each trial",
      "fixed per load step",
      "from each trial: n = ceil(max |D_ij| / Maximum strain per step) for "
      "every trial; fixed per load step: n of the step's first trial for all "
      "its Newton trials (recomputed if a trial needs 1.25x more), so that the "
      "RVE stress is a continuous function of the trial strain");
    table.number(
      "Continue trials below",
      continue_below,
      Patterns::Double(0),
      "A Newton trial whose strain differs from the RVE's last trial by at "
      "most this fraction of its increment (max |D_ij|) continues the DEM "
      "from that trial state instead of re-running the increment from the "
      "committed state (cheaper, but path dependent: benchmarks/"
      "time_vs_error); 0: always re-run");
    table.flag(
      "Elastic prediction",
      elastic_prediction,
      "A point whose last DEM increment was elastic (no bond broke, no "
      "contact opened or closed, and its stress change within Elastic "
      "prediction tolerance of the prediction) predicts its stress from its "
      "last DEM state without running DEM: along the last increment's "
      "strain by that increment's secant, across it by the tangent; only "
      "while the strain step keeps its direction (cosine >= 0.9 with the "
      "last step), q/p moves by at most Elastic prediction stress ratio from "
      "the DEM state's, and for at most Elastic prediction every steps in a "
      "row. The next DEM run applies the whole pending strain "
      "(docs/elastic_prediction.md)");
    table.number("Elastic prediction tolerance",
                 elastic_prediction_tolerance,
                 Patterns::Double(0),
                 "Largest |Delta sigma_DEM - Delta sigma_predicted| / "
                 "|Delta sigma_predicted| of a DEM increment for the "
                 "point to count as elastic [-]");
    table.number("Elastic prediction stress ratio",
                 elastic_prediction_stress_ratio,
                 Patterns::Double(0),
                 "Largest change of eta = q/p of a prediction from the "
                 "last DEM state [-]");
    table.count("Elastic prediction every",
                elastic_prediction_every,
                Patterns::Integer(1),
                "At most this many load steps in a row are predicted "
                "(DEM runs at least every this + 1 steps)");
    table.number("Probe strain", probe_strain, Patterns::Double(0), "[-]");
    table.count("Probe steps", probe_steps, Patterns::Integer(1), "");
    table.number(
      "Bulk modulus",
      bulk_modulus,
      Patterns::Double(0),
      "K for the plastic strains [Pa]; 0: probe each sample once (AMBIG-8)");
    table.number("Shear modulus",
                 shear_modulus,
                 Patterns::Double(0),
                 "G [Pa]; 0: probe");
    table.number("History radius", history_radius, Patterns::Double(0), "[m]");
    table.count("Snapshot every",
                snapshot_every,
                Patterns::Integer(0),
                "Particle VTU of a history point every N steps; 0: never");
    table.choice(
      "Evolution law",
      law,
      evolution_law_names(),
      "Fitted law of B_sigma(eps_d^p) from RVE mode: eq. 28 or eq. 29");
    table.number("Law parameter a",
                 law_a,
                 Patterns::Double(0),
                 "c_a (eq. 28) or h_a (eq. 29)");
    table.number("Law parameter b",
                 law_b,
                 Patterns::Double(0),
                 "c_b (eq. 28) or h_b (eq. 29)");
  }

  void
  RveModelParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry(
      "Sample files",
      "",
      Patterns::Anything(),
      "Prepared samples (femxdem-rve 'Save sample' HDF5 files), separated by ','; "
      "with several, each Gauss point gets one by a hash of its cell id and "
      "quadrature index (independent of the MPI partition)");
    declare_entries<RveModelParameters>(prm);
    prm.declare_entry("Strength envelope",
                      strength_envelope_text(RveModelParameters().envelope),
                      Patterns::Anything(),
                      std::string(strength_envelope_documentation) +
                        "; the default is a placeholder");
    prm.declare_entry(
      "History points",
      "",
      Patterns::Anything(),
      "x, y, z; ...  [m]: Gauss points within History radius of a "
      "location write <output>/rve_history/rve_<cell>_<q>.tsv (the RVE-mode "
      "columns, one row per step) and particle snapshots (VTU)");
    declare_rve_numerics(prm);
  }

  void
  RveModelParameters::parse_parameters(ParameterHandler  &prm,
                                       const std::string &input_directory,
                                       const std::string &output_directory)
  {
    history_points.clear();
    for (const auto &entry :
         Utilities::split_string_list(prm.get("History points"), ';'))
      {
        const auto v =
          Utilities::string_to_double(Utilities::split_string_list(entry, ','));
        AssertThrow(v.size() == 3,
                    ExcMessage("dem rve: History points: entry '" + entry +
                               "' must be 'x, y, z'"));
        history_points.emplace_back(v[0], v[1], v[2]);
      }
    history_directory = output_directory + "/rve_history";
    sample_files.clear();
    for (const auto &f :
         Utilities::split_string_list(prm.get("Sample files"), ','))
      sample_files.push_back(fem::resolve_path(input_directory, f));
    AssertThrow(
      !sample_files.empty(),
      ExcMessage(
        "dem rve: 'Sample files' is empty: give at least one sample saved by "
        "femxdem-rve (Sample/Save sample)"));
    parse_entries(prm, *this);
    envelope = parse_strength_envelope(prm.get("Strength envelope"), "dem rve");
    AssertThrow(max_strain_per_step > 0,
                ExcMessage(
                  "dem rve: Maximum strain per step must be positive"));
    AssertThrow(!relaxation_fire || relaxation_steps > 0 ||
                  relaxation_tolerance > 0 || relaxation_stress_tolerance > 0,
                ExcMessage("dem rve: 'Relaxation method = FIRE' relaxes "
                           "nothing without 'Relaxation steps', 'Relaxation "
                           "tolerance' or 'Relaxation stress tolerance' > 0"));
    // Compared as numbers (1.20 is the default 1.2).
    const RveModelParameters     defaults;
    const dem::StrengthEnvelope &e = envelope, &d = defaults.envelope;
    placeholder_entries.clear();
    if (e.M == d.M && e.p_t == d.p_t && e.p_c == d.p_c && e.n == d.n)
      placeholder_entries.push_back("Strength envelope = " +
                                    strength_envelope_text(d));
    for (const auto &[name, value, default_value] :
         {std::tuple{"Law parameter a", law_a, defaults.law_a},
          std::tuple{"Law parameter b", law_b, defaults.law_b}})
      if (value == default_value)
        placeholder_entries.push_back(std::string(name) + " = " +
                                      shortest_decimal(default_value));
    parse_rve_numerics(prm, numerics);
  }

  namespace
  {
    std::uint64_t
    mix(std::uint64_t z)
    {
      z += 0x9e3779b97f4a7c15ull;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      return z ^ (z >> 31);
    }

    class RvePoint : public fem::MaterialPoint
    {
    public:
      RvePoint(const RveModelParameters        &p,
               std::shared_ptr<const RveSample> s,
               const std::string               &history_base = "")
        : parameters(p)
        , sample(std::move(s))
        , engine(sample->parameters, sample->state)
        , committed_state(sample->state)
        , history(history_base, p.snapshot_every)
      {
        committed_response = respond(engine);
        trial_response     = committed_response;
        dem_response       = committed_response;
        update_state_variables(committed_state);
        history.start(committed_state,
                      sample->state.cell.strain,
                      history_values());
      }

      fem::MaterialResponse
      evaluate(const Tensor<2, 3> &grad_u, const double) override
      {
        if (const fem::MaterialResponse *cached = cached_response(grad_u))
          return *cached;
        if (parameters.elastic_prediction && predict(grad_u))
          return trial_response;
        const Increment increment = plan_increment(grad_u);
        try
          {
            run_increment(increment);
            trial_response = respond(engine, !network_tangent_per_step());
            set_trial_tangent(grad_u);
          }
        catch (const std::exception &e)
          {
            fem::MaterialResponse failed;
            failed.converged = false;
            failed.message =
              std::string("DEM RVE (") + sample->file + "): " + e.what();
            has_trial = false;
            return failed;
          }
        trial_grad_u    = grad_u;
        engine_grad_u   = grad_u;
        engine_valid    = true;
        has_trial       = true;
        last_is_trial   = true;
        trial_predicted = false;
        return trial_response;
      }

      /** The committed response, for a solver that asks for it after a
       *  failed step (the trial states of that step are not continued
       *  from), or the last trial's, asked for again; else null. */
      const fem::MaterialResponse *
      cached_response(const Tensor<2, 3> &grad_u)
      {
        if (grad_u == committed_grad_u)
          {
            last_is_trial  = false;
            engine_valid   = false;
            step_dem_steps = 0;
            ++rve_counters().cached;
            return &committed_response;
          }
        if (has_trial && grad_u == trial_grad_u)
          {
            last_is_trial = true;
            ++rve_counters().cached;
            return &trial_response;
          }
        return nullptr;
      }

      /** A DEM increment to run: its strain increment (displacement
       *  gradient), whether it continues the engine's trial state, and its
       *  number of DEM steps. */
      struct Increment
      {
        Eigen::Matrix3d applied;
        bool            continued;
        std::uint64_t   n;
      };

      /** The increment towards @p grad_u: from the committed DEM state
       *  (after predicted steps it carries their pending strain), or from
       *  the engine's trial state when this trial is a small correction of
       *  it (Continue trials below). */
      Increment
      plan_increment(const Tensor<2, 3> &grad_u)
      {
        const Eigen::Matrix3d D = to_eigen(grad_u - dem_grad_u);
        const Eigen::Matrix3d C = to_eigen(grad_u - engine_grad_u);
        const bool            continued =
          parameters.continue_below > 0 && engine_valid &&
          C.cwiseAbs().maxCoeff() <=
            parameters.continue_below * D.cwiseAbs().maxCoeff();
        const Eigen::Matrix3d &applied = continued ? C : D;
        std::uint64_t          n       = increment_steps(applied);
        if (parameters.steps_per_step && !continued)
          {
            // One number of DEM steps for all the trials of a load step, so
            // that the stress is a continuous function of the trial strain
            // (a step more or less changes the DEM trajectory); recomputed
            // when a trial would exceed 1.25x Maximum strain per step.
            if (step_dem_steps == 0 || n > step_dem_steps + step_dem_steps / 4)
              step_dem_steps = n;
            n = step_dem_steps;
          }
        return {applied, continued, n};
      }

      /** Runs @p increment on the engine at a constant velocity gradient,
       *  then the relaxation, and counts its particle-steps. */
      void
      run_increment(const Increment &increment)
      {
        const double dt = sample->parameters.time_step;
        engine_valid    = false;
        if (increment.continued)
          ++rve_counters().continued;
        else
          {
            ++rve_counters().full;
            engine.set_state(committed_state);
          }
        engine.stop_fire(); // also after a relaxation that threw
        engine.set_control(dem::CellControl::velocity_gradient_control(
          increment.applied / (double(increment.n) * dt)));
        engine.run(increment.n);
        std::uint64_t steps = increment.n;
        if (parameters.relaxation_steps > 0 ||
            parameters.relaxation_tolerance > 0 ||
            parameters.relaxation_stress_tolerance > 0)
          {
            engine.set_control(dem::CellControl::velocity_gradient_control(
              Eigen::Matrix3d::Zero()));
            if (parameters.relaxation_fire)
              {
                dem::FireRelaxation fire;
                fire.max_time_step_factor = parameters.fire_time_step_factor;
                engine.start_fire(fire);
              }
            engine.run(parameters.relaxation_steps);
            steps += parameters.relaxation_steps;
            steps += relax();
            engine.stop_fire();
          }
        dem_particle_steps() += steps * engine.state().particles.size();
      }

      /** The trial's tangent where it is not the response's own: the
       *  committed one (network tangent once per step), a probe, or the
       *  sample secant towards @p grad_u. */
      void
      set_trial_tangent(const Tensor<2, 3> &grad_u)
      {
        if (network_tangent_per_step())
          trial_response.tangent = committed_response.tangent;
        if (parameters.tangent == RveModelParameters::Tangent::probe)
          {
            std::uint64_t probed   = 0;
            trial_response.tangent = probe_tangent(engine,
                                                   parameters.probe_strain,
                                                   parameters.probe_steps,
                                                   sample->parameters.time_step,
                                                   probed);
            dem_particle_steps() += probed;
          }
        if (parameters.tangent == RveModelParameters::Tangent::sample_secant)
          trial_response.tangent =
            secant_tangent(sample_stiffness(),
                           symmetrize(grad_u - committed_grad_u),
                           trial_response.stress - committed_response.stress,
                           committed_response.stress,
                           committed_response.tangent,
                           parameters.secant_minimum);
      }

      /**
       * Elastic prediction: if the last DEM increment was elastic, fewer than
       * Elastic prediction every steps were predicted since, this step's
       * strain keeps the last step's direction and the predicted stress
       * ratio is within the tolerance of the DEM state's, sets the trial to
       * sigma_d + predicted_change(sym(grad_u - grad_u_d)) (tangent C_d) and
       * returns true.
       */
      bool
      predict(const Tensor<2, 3> &grad_u)
      {
        if (!elastic || skipped_steps >= parameters.elastic_prediction_every)
          return false;
        const SymmetricTensor<2, 3> step =
          symmetrize(grad_u - committed_grad_u);
        const double norms = step.norm() * last_increment.norm();
        if (!(norms > 0) || step * last_increment < 0.9 * norms)
          return false;
        fem::MaterialResponse r;
        r.stress = dem_response.stress +
                   predicted_change(symmetrize(grad_u - dem_grad_u));
        r.tangent      = dem_response.tangent;
        r.predicted    = true;
        const auto eta = [](const SymmetricTensor<2, 3> &sigma) {
          const auto [p, q] = fem::soil_invariants(sigma);
          return p > 0 ? q / p : std::numeric_limits<double>::quiet_NaN();
        };
        const double change =
          std::abs(eta(r.stress) - eta(dem_response.stress));
        if (!(change <= parameters.elastic_prediction_stress_ratio))
          return false; // also when p <= 0 (NaN)
        ++rve_counters().predicted;
        trial_response  = r;
        trial_grad_u    = grad_u;
        has_trial       = true;
        last_is_trial   = true;
        trial_predicted = true;
        return true;
      }

      /**
       * Predicted stress change for the strain d from the last DEM state:
       * the part of d along the last DEM increment's strain e follows that
       * increment's secant (its stress change scaled), the rest the tangent
       * of the last DEM state: alpha Delta sigma_e / |e| + C_d : (d - alpha
       * e / |e|), alpha = d : e / |e|. Without a last increment, C_d : d.
       */
      SymmetricTensor<2, 3>
      predicted_change(const SymmetricTensor<2, 3> &d) const
      {
        const double e = last_dem_strain.norm();
        if (!(e > 0))
          return dem_response.tangent * d;
        const double alpha = d * last_dem_strain / e;
        return (alpha / e) * last_dem_stress +
               dem_response.tangent * (d - (alpha / e) * last_dem_strain);
      }

      /** DEM steps of an increment: ceil with a relative slack of 1e-9, so
       *  that round-off in D never adds a step (50 * (1 + 1e-16) -> 50).
       *  With Maximum inertial number, also n >= |sym D| d_mean sqrt(rho /
       *  p_n) / (I_max dt) (spec 2.5), p_n the committed mean pressure, at
       *  least a tenth of the sample's. */
      std::uint64_t
      increment_steps(const Eigen::Matrix3d &D) const
      {
        double ratio = D.cwiseAbs().maxCoeff() / parameters.max_strain_per_step;
        // p at least a tenth of the sample's own: a point unloaded towards
        // p = 0 would otherwise ask for unboundedly many steps.
        const double p = parameters.max_inertial_number > 0 ?
                           std::max(-trace(committed_response.stress) / 3.,
                                    0.1 * sample->stress0.p) :
                           0.;
        if (p > 0)
          ratio = std::max(ratio,
                           (0.5 * (D + D.transpose())).norm() *
                             engine.mean_particle_diameter() *
                             std::sqrt(sample->parameters.contact.density *
                                       sample->parameters.density_scaling / p) /
                             (parameters.max_inertial_number *
                              sample->parameters.time_step));
        return std::max<std::uint64_t>(parameters.min_steps,
                                       std::ceil(ratio * (1 - 1e-9)));
      }

      /** Relaxation tolerance / Relaxation stress tolerance: steps at L = 0
       *  (the control already set) in chunks of Relaxation check until the
       *  unbalanced-force ratio is at most its tolerance, or the stress moved
       *  by at most its tolerance times |sigma| over the last chunk (each
       *  criterion only if its tolerance is positive), or Maximum relaxation
       *  steps ran; returns the steps. */
      std::uint64_t
      relax()
      {
        std::uint64_t added      = 0;
        const double  force_tol  = parameters.relaxation_tolerance;
        const double  stress_tol = parameters.relaxation_stress_tolerance;
        if (force_tol <= 0 && stress_tol <= 0)
          return added;
        const auto balanced = [&]() {
          return force_tol > 0 &&
                 engine.measurements().unbalanced_force_ratio <= force_tol;
        };
        Eigen::Matrix3d last   = engine.measurements().stress;
        bool            steady = false;
        while (!balanced() && !steady &&
               added < parameters.max_relaxation_steps)
          {
            const std::uint64_t chunk =
              std::min<std::uint64_t>(parameters.relaxation_check,
                                      parameters.max_relaxation_steps - added);
            engine.run(chunk);
            added += chunk;
            const Eigen::Matrix3d &now = engine.measurements().stress;
            steady =
              stress_tol > 0 && (now - last).norm() <= stress_tol * now.norm();
            last = now;
          }
        rve_counters().relaxation_steps += added;
        if (!balanced() && !steady)
          ++rve_counters().relaxation_capped;
        return added;
      }

      void
      commit() override
      {
        if (!last_is_trial)
          return;
        last_increment = symmetrize(trial_grad_u - committed_grad_u);
        if (trial_predicted)
          {
            // The committed DEM state stays; its pending strain is
            // trial_grad_u - dem_grad_u.
            committed_grad_u   = trial_grad_u;
            committed_response = trial_response;
            engine_valid       = false;
            step_dem_steps     = 0;
            has_trial          = false;
            last_is_trial      = false;
            trial_predicted    = false;
            ++skipped_steps;
            ++n_commits;
            write_history();
            return;
          }
        if (parameters.elastic_prediction)
          update_elastic(committed_state.measurements,
                         engine.state().measurements);
        committed_state    = engine.state();
        committed_grad_u   = trial_grad_u;
        engine_grad_u      = committed_grad_u;
        engine_valid       = true;
        step_dem_steps     = 0;
        committed_response = trial_response;
        if (network_tangent_per_step())
          committed_response.tangent = respond(engine).tangent;
        has_trial     = false;
        last_is_trial = false;
        dem_grad_u    = committed_grad_u;
        dem_response  = committed_response;
        skipped_steps = 0;
        update_state_variables(committed_state);
        ++n_commits;
        write_history();
      }

      /**
       * At the commit of a DEM trial (before the DEM state moves on): the
       * increment was elastic if no bond broke, no contact opened or closed,
       * and its stress change is within Elastic prediction tolerance of what
       * predicted_change() gave for it (so sliding contacts and a changing
       * stiffness show); then its strain and stress change become the
       * secant of later predictions.
       */
      void
      update_elastic(const dem::Measurements &before,
                     const dem::Measurements &after)
      {
        const SymmetricTensor<2, 3> d_eps =
          symmetrize(trial_grad_u - dem_grad_u);
        const SymmetricTensor<2, 3> d_sigma =
          trial_response.stress - dem_response.stress;
        const SymmetricTensor<2, 3> guess = predicted_change(d_eps);
        elastic = after.n_broken_bonds == before.n_broken_bonds &&
                  after.n_active_contacts == before.n_active_contacts &&
                  last_dem_strain.norm() > 0 &&
                  (d_sigma - guess).norm() <=
                    parameters.elastic_prediction_tolerance * guess.norm();
        last_dem_strain = d_eps;
        last_dem_stress = d_sigma;
      }

      void
      get_state_variables(std::vector<double> &values) const override
      {
        values = state_variables;
      }

      /** [grad_u_n][stress_n][tangent_n][n_commits][grad_u, stress, tangent
       *  of the DEM state][last step's strain][last DEM increment's strain and
       *  stress change][skipped steps][elastic][RVE state
       *  image] */
      void
      save(std::vector<char> &bytes) const override
      {
        bytes.clear();
        auto put = [&](const auto &v) {
          const char *p = reinterpret_cast<const char *>(&v);
          bytes.insert(bytes.end(), p, p + sizeof(v));
        };
        put(committed_grad_u);
        put(committed_response.stress);
        put(committed_response.tangent);
        put(n_commits);
        put(dem_grad_u);
        put(dem_response.stress);
        put(dem_response.tangent);
        put(last_increment);
        put(last_dem_strain);
        put(last_dem_stress);
        put(skipped_steps);
        put(elastic);
        dem::append_rve_state_bytes(committed_state, bytes);
      }

      void
      load(const std::vector<char> &bytes) override
      {
        std::size_t pos = 0;
        auto        get = [&](auto &v) {
          AssertThrow(pos + sizeof(v) <= bytes.size(),
                      ExcMessage("dem rve: checkpoint record too short"));
          std::memcpy(&v, bytes.data() + pos, sizeof(v));
          pos += sizeof(v);
        };
        get(committed_grad_u);
        get(committed_response.stress);
        get(committed_response.tangent);
        get(n_commits);
        get(dem_grad_u);
        get(dem_response.stress);
        get(dem_response.tangent);
        get(last_increment);
        get(last_dem_strain);
        get(last_dem_stress);
        get(skipped_steps);
        get(elastic);
        committed_response.converged = true;
        try
          {
            committed_state = dem::read_rve_state_bytes(bytes, pos);
          }
        catch (const dem::Error &e)
          {
            // Keeps the DEM's source location (printed with FEMXDEM_DEBUG).
            throw dem::Error(std::string("dem rve: checkpoint record: ") +
                               e.what(),
                             e.location());
          }
        AssertThrow(
          committed_state.particles.size() == sample->state.particles.size(),
          ExcMessage("dem rve: checkpoint record has " +
                     std::to_string(committed_state.particles.size()) +
                     " particles, the sample '" + sample->file + "' " +
                     std::to_string(sample->state.particles.size())));
        engine.set_state(committed_state);
        engine_grad_u = dem_grad_u;
        // As after the commit it restores: invalid after a predicted step.
        engine_valid   = dem_grad_u == committed_grad_u;
        trial_response = committed_response;
        has_trial      = false;
        last_is_trial  = false;
        update_state_variables(committed_state);
        // The history file and snapshots are trimmed at the first commit
        // after the resume, not here: a resume refused later (another
        // point's record, a rank's cell) must leave every file as it was.
        history.resumed_at(n_commits);
      }

      const dem::RveState &
      committed() const
      {
        return committed_state;
      }

    private:
      /** A network tangent kept from the committed state (Tangent update =
       *  step). */
      bool
      network_tangent_per_step() const
      {
        return parameters.tangent_per_step &&
               (parameters.tangent ==
                  RveModelParameters::Tangent::relaxed_network ||
                parameters.tangent ==
                  RveModelParameters::Tangent::contact_stiffness);
      }

      fem::MaterialResponse
      respond(const dem::PeriodicRve &rve, const bool with_tangent = true) const
      {
        fem::MaterialResponse r;
        r.stress = to_symmetric_tensor(rve.measurements().stress);
        if (!with_tangent)
          return r;
        if (parameters.tangent == RveModelParameters::Tangent::sample_moduli ||
            parameters.tangent == RveModelParameters::Tangent::sample_secant)
          r.tangent = sample_stiffness();
        else
          r.tangent =
            network_tangent(rve,
                            parameters.tangent ==
                              RveModelParameters::Tangent::relaxed_network);
        return r;
      }

      /** The sample's isotropic stiffness from its moduli (probed once, or
       *  Bulk/Shear modulus). */
      SymmetricTensor<4, 3>
      sample_stiffness() const
      {
        return fem::isotropic_stiffness(sample->moduli.bulk,
                                        sample->moduli.shear);
      }

      void
      update_state_variables(const dem::RveState &s)
      {
        state_variables = rve_state_variables(s, *sample, parameters);
      }

      const RveModelParameters        &parameters;
      std::shared_ptr<const RveSample> sample;
      dem::PeriodicRve                 engine;
      dem::RveState                    committed_state;
      Tensor<2, 3>                     committed_grad_u, trial_grad_u;
      /** The gradient whose DEM state the engine holds, when engine_valid
       *  (the committed one after a commit, the last trial after a trial). */
      Tensor<2, 3> engine_grad_u;
      bool         engine_valid = true;
      /** DEM steps of the trials of this load step (DEM steps per trial =
       *  fixed per load step); 0 until the step's first trial. */
      std::uint64_t         step_dem_steps = 0;
      fem::MaterialResponse committed_response, trial_response;
      bool                  has_trial = false, last_is_trial = false;
      /** Elastic prediction: the gradient and response of committed_state
       *  (the last DEM state; committed_grad_u and committed_response run
       *  ahead of it after predicted steps), the last committed step's strain,
       *  the steps predicted since the last DEM run, and whether that run's
       *  increment was elastic. */
      Tensor<2, 3>          dem_grad_u;
      fem::MaterialResponse dem_response;
      SymmetricTensor<2, 3> last_increment;
      /** Strain and stress change of the last DEM increment (the secant). */
      SymmetricTensor<2, 3> last_dem_strain, last_dem_stress;
      std::uint32_t         skipped_steps   = 0;
      bool                  elastic         = false;
      bool                  trial_predicted = false;
      std::vector<double>   state_variables;
      unsigned int          n_commits = 0;
      RveHistoryWriter      history;

      RveHistoryValues
      history_values() const
      {
        return {state_variables[sv_B_sigma], state_variables[sv_eps_d_p]};
      }

      /** The committed state's history row (and snapshot). */
      void
      write_history()
      {
        history.commit(n_commits,
                       committed_state,
                       sample->state.cell.strain,
                       history_values());
      }
    };
  } // namespace

  RveModel::RveModel(const RveModelParameters &p)
    : model_parameters(p)
  {
    for (const auto &file : p.sample_files)
      {
        AssertThrow(std::filesystem::exists(file),
                    ExcMessage("dem rve: sample file '" + file +
                               "' does not exist"));
        auto sample  = std::make_shared<RveSample>();
        sample->file = file;
        try
          {
            dem::RveStateFileContents contents = dem::read_rve_state_hdf5(file);
            sample->state                      = std::move(contents.state);
            sample->parameters                 = p.numerics;
            sample->parameters.contact         = contents.parameters;
            if (const auto d = contents.metadata.find("density_scaling");
                d != contents.metadata.end())
              sample->prepared_density_scaling = std::stod(d->second);
            dem::PeriodicRve rve(sample->parameters, sample->state);
            rve.refresh_measurements();
            // Fixed time step: the increment L dt n must add up exactly.
            if (sample->parameters.time_step <= 0)
              sample->parameters.time_step =
                sample->parameters.time_step_safety * rve.critical_time_step();
            sample->state = rve.state();
            sample->stress0 =
              dem::to_soil_stress(sample->state.measurements.stress);
            sample->n_bonds0 = sample->state.bonds.n_intact;
            if (p.bulk_modulus > 0 && p.shear_modulus > 0)
              sample->moduli = {p.bulk_modulus, p.shear_modulus};
            else
              {
                dem::PeriodicRve probe(sample->parameters, sample->state);
                sample->moduli = dem::probe_elastic_moduli(probe);
              }
          }
        catch (const dem::Error &e)
          {
            throw dem::Error("dem rve: sample file '" + file + "': " + e.what(),
                             e.location());
          }
        loaded.push_back(sample);
      }
  }

  std::size_t
  RveModel::sample_index(const fem::PointInfo &info) const
  {
    if (loaded.size() == 1)
      return 0;
    return mix(info.cell_key ^ mix(info.q_point)) % loaded.size();
  }

  std::unique_ptr<fem::MaterialPoint>
  RveModel::create_material_point(const fem::PointInfo &info) const
  {
    std::string history;
    for (const auto &x : model_parameters.history_points)
      if (x.distance(info.position) <= model_parameters.history_radius)
        {
          fem::make_output_directory(
            model_parameters.history_directory,
            "Output/Directory (its rve_history folder)");
          std::ostringstream name;
          name << model_parameters.history_directory << "/rve_" << std::hex
               << info.cell_key << std::dec << "_" << info.q_point;
          history = name.str();
          break;
        }
    return std::make_unique<RvePoint>(model_parameters,
                                      loaded[sample_index(info)],
                                      history);
  }

  std::vector<std::string>
  RveModel::state_variable_names() const
  {
    return {rve_state_variable_names.begin(), rve_state_variable_names.end()};
  }

  double
  RveModel::cost_per_point() const
  {
    double n = 0;
    for (const auto &s : loaded)
      n += s->state.particles.size();
    return std::max(1.0, n / loaded.size());
  }

  std::uint64_t
  dem_particle_steps_total()
  {
    return dem_particle_steps().load();
  }

  void
  register_dem_models(fem::ModelRegistry &registry)
  {
    registry.add(
      "dem rve",
      [](ParameterHandler &prm) {
        RveModelParameters::declare_parameters(prm);
      },
      [](ParameterHandler &prm, const fem::ModelContext &context)
        -> std::unique_ptr<fem::ConstitutiveModel> {
        RveModelParameters p;
        p.parse_parameters(prm,
                           context.input_directory,
                           context.output_directory);
        if (!p.placeholder_entries.empty() &&
            Utilities::MPI::this_mpi_process(context.mpi_communicator) == 0)
          {
            std::string entries;
            for (const auto &e : p.placeholder_entries)
              entries += (entries.empty() ? "" : ", ") + e;
            std::cout
              << "warning: a 'dem rve' material leaves " << entries
              << " at the default, a placeholder that is not fitted to its "
                 "samples: its B_sigma, B_sigma_law and B_sigma_error use "
                 "them (fit the Envelope (eq. 27) and Evolution law (eq. "
                 "28/29) with apps/bvp/samples/fit_library.sh and set them "
                 "in the .prm)"
              << std::endl;
          }
        auto model = std::make_unique<RveModel>(p);
        // The masses follow this run's Density scaling, not the one a sample
        // was prepared with: say so when they differ.
        if (Utilities::MPI::this_mpi_process(context.mpi_communicator) == 0)
          for (const auto &sample : model->samples())
            if (std::isfinite(sample->prepared_density_scaling) &&
                sample->prepared_density_scaling !=
                  sample->parameters.density_scaling)
              std::cout << "note: sample '" << sample->file
                        << "' was prepared with Density scaling = "
                        << sample->prepared_density_scaling
                        << "; this run uses "
                        << sample->parameters.density_scaling
                        << " (Numerics/Density scaling), which sets its "
                           "masses and so its inertia"
                        << std::endl;
        return model;
      });
  }
} // namespace femxdem::coupling

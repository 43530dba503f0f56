#include "dem/rve.h"

#include "dem/assert.h"
#include "dem/conventions.h"
#include "dem/laws/bonded_rolling_twisting.h"
#include "dem/laws/contact_law.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

namespace femxdem::dem
{
  void
  RveParameters::validate() const
  {
    contact.validate();
    DEM_REQUIRE(std::isfinite(skin_factor) && skin_factor > 0.,
                "skin factor " << skin_factor << " must be positive");
    DEM_REQUIRE(std::isfinite(time_step) && time_step >= 0.,
                "time step " << time_step << " s must be >= 0 (0 = automatic)");
    DEM_REQUIRE(time_step_safety > 0. && time_step_safety <= 1.,
                "time step safety " << time_step_safety
                                    << " is outside (0, 1]");
    DEM_REQUIRE(std::isfinite(density_scaling) && density_scaling >= 1.,
                "density scaling " << density_scaling << " must be >= 1");
    DEM_REQUIRE(max_step_displacement > 0.,
                "max step displacement " << max_step_displacement
                                         << " must be positive");
    DEM_REQUIRE(!track_energy || law_tracks_energy(contact.law),
                "energy tracking is not available for the contact law '"
                  << to_string(contact.law)
                  << "' (docs/model.md HM6): switch it off");
  }

  namespace
  {
    /** Wrap a reduced position into [0, 1). */
    void
    wrap_reduced_position(Eigen::Vector3d &s)
    {
      s -= s.array().floor().matrix();
      // floor() of a value within round-off below 0 can leave s == 1.
      for (int d = 0; d < 3; ++d)
        if (s[d] >= 1.)
          s[d] = 0.;
    }
  } // namespace

  namespace
  {
    /** rho (4/3) pi R^3 [kg]: the one formula of make_rve_state() and
     *  PeriodicRve::set_state(). */
    double
    sphere_mass(const double density, const double r)
    {
      return density * 4. / 3. * M_PI * r * r * r;
    }
  } // namespace

  RveState
  make_rve_state(const Eigen::Matrix3d              &h,
                 const std::vector<Eigen::Vector3d> &positions,
                 const std::vector<double>          &radii,
                 const RveParameters                &parameters)
  {
    parameters.validate();
    DEM_REQUIRE(positions.size() == radii.size(),
                positions.size()
                  << " positions but " << radii.size() << " radii");
    DEM_REQUIRE(!positions.empty(), "an RVE needs at least one particle");
    RveState state;
    state.cell.set_matrix(h);
    const double density =
      parameters.contact.density * parameters.density_scaling;
    for (std::size_t i = 0; i < positions.size(); ++i)
      {
        DEM_REQUIRE(positions[i].allFinite(),
                    "particle " << i << " has a non-finite position ("
                                << positions[i].transpose() << ")");
        DEM_REQUIRE(std::isfinite(radii[i]) && radii[i] > 0.,
                    "particle " << i << " has radius " << radii[i]
                                << " m (must be positive)");
        Eigen::Vector3d s = state.cell.h_inverse * positions[i];
        wrap_reduced_position(s);
        state.particles.add(s, radii[i], sphere_mass(density, radii[i]));
        state.particles.position.back() = state.cell.h * s;
      }
    state.displacement_since_rebuild.assign(positions.size(),
                                            Eigen::Vector3d::Zero());
    return state;
  }

  PeriodicRve::PeriodicRve(const RveParameters &parameters,
                           const RveState      &state)
    : rve_parameters(parameters)
  {
    rve_parameters.validate();
    set_state(state);
  }

  void
  PeriodicRve::set_state(const RveState &state)
  {
    stop_fire(); // a FIRE state belongs to the packing it relaxed
    fire_moved_dt           = 0.;
    const ParticleArrays &p = state.particles;
    const std::size_t     n = p.size();
    DEM_REQUIRE(n > 0, "RVE state has no particles");
    DEM_REQUIRE(p.reduced_position.size() == n && p.position.size() == n &&
                  p.velocity.size() == n && p.angular_velocity.size() == n &&
                  p.force.size() == n && p.torque.size() == n &&
                  p.mass.size() == n && p.inertia.size() == n &&
                  state.displacement_since_rebuild.size() == n,
                "RVE state arrays have inconsistent lengths");
    DEM_REQUIRE(state.cell.volume() > 0. && state.cell.h.allFinite(),
                "RVE cell has non-positive volume " << state.cell.volume());
    double r_min = HUGE_VAL, r_max = 0., volume = 0., diameter = 0.;
    for (std::size_t i = 0; i < n; ++i)
      {
        DEM_REQUIRE(std::isfinite(p.radius[i]) && p.radius[i] > 0.,
                    "particle " << i << " has radius " << p.radius[i]
                                << " m (must be positive)");
        DEM_REQUIRE(std::isfinite(p.mass[i]) && p.mass[i] > 0.,
                    "particle " << i << " has mass " << p.mass[i]
                                << " kg (zero density?)");
        DEM_REQUIRE(p.reduced_position[i].allFinite() &&
                      p.velocity[i].allFinite() &&
                      p.angular_velocity[i].allFinite(),
                    "particle " << i << " has a non-finite position or "
                                << "velocity");
        r_min = std::min(r_min, p.radius[i]);
        r_max = std::max(r_max, p.radius[i]);
        volume += 4. / 3. * M_PI * std::pow(p.radius[i], 3);
        diameter += 2. * p.radius[i];
      }
    const std::size_t n_pairs = state.pairs.size();
    DEM_REQUIRE(state.pairs.image_shift.size() == n_pairs &&
                  state.pairs.normal.size() == n_pairs &&
                  state.pairs.history.size() == n_pairs &&
                  state.pairs.bond.size() == n_pairs &&
                  state.pairs.force.size() == n_pairs &&
                  state.pair_active.size() == n_pairs,
                "RVE pair list arrays have inconsistent lengths");
    DEM_REQUIRE(std::is_sorted(state.pairs.keys.begin(),
                               state.pairs.keys.end()),
                "RVE pair list is not sorted");
    DEM_REQUIRE(std::is_sorted(state.bonds.keys.begin(),
                               state.bonds.keys.end()),
                "RVE bond list is not sorted");

    current           = state;
    min_radius        = r_min;
    solid_volume      = volume;
    mean_diameter     = diameter / n;
    skin_distance     = rve_parameters.skin_factor * r_min;
    interaction_range = 2. * r_max + skin_distance;
    require_cell_wide_enough();
    max_displacement_squared = 0.;
    for (const Eigen::Vector3d &d : current.displacement_since_rebuild)
      max_displacement_squared =
        std::max(max_displacement_squared, d.squaredNorm());
    // The masses and the time step follow this engine's parameters, not
    // those the state was made with (a sample saved with another density,
    // density scaling or time-step safety): m = rho s (4/3) pi R^3, I = 0.4 m
    // R^2 (as make_rve_state), dt = the given step or safety x critical of
    // the state's pair list (set by the next rebuild if it has none yet).
    const double density =
      rve_parameters.contact.density * rve_parameters.density_scaling;
    for (std::size_t i = 0; i < n; ++i)
      {
        const double r               = current.particles.radius[i];
        current.particles.mass[i]    = sphere_mass(density, r);
        current.particles.inertia[i] = 0.4 * current.particles.mass[i] * r * r;
      }
    stiffness_translational.resize(n);
    stiffness_rotational.resize(n);
    fit_law_history(false);
    update_pair_stiffnesses();
    select_features();
    if (!current.needs_rebuild) // else the first step's rebuild sets it
      update_time_step();
  }

  void
  PeriodicRve::fit_law_history(const bool reset)
  {
    law_history_values     = law_history_size(rve_parameters.contact.law);
    const std::size_t size = law_history_values * current.pairs.size();
    if (reset || current.pairs.law_history.size() != size)
      current.pairs.law_history.assign(size, 0.);
  }

  void
  PeriodicRve::continue_state(const RveState &state)
  {
    set_state(state);
    if (!state.needs_rebuild)
      current.time_step = state.time_step;
  }

  void
  PeriodicRve::update_pair_stiffnesses()
  {
    const ParticleArrays &p = current.particles;
    pair_stiffnesses.resize(current.pairs.size());
    for (std::size_t k = 0; k < current.pairs.size(); ++k)
      pair_stiffnesses[k] =
        pair_constants(rve_parameters.contact,
                       p.radius[key_first(current.pairs.keys[k])],
                       p.radius[key_second(current.pairs.keys[k])]);
  }

  void
  PeriodicRve::set_contact_parameters(const ContactParameters &contact)
  {
    contact.validate();
    RveParameters changed = rve_parameters;
    changed.contact       = contact;
    changed.validate(); // a law without energy tracking, say
    const bool law_changed = contact.law != rve_parameters.contact.law;
    rve_parameters.contact = contact;
    if (law_changed)
      fit_law_history(true);
    update_pair_stiffnesses();
    select_features();
    // Another law has other stiffnesses, hence another critical step.
    if (law_changed && !current.needs_rebuild)
      update_time_step();
  }

  void
  PeriodicRve::set_control(const CellControl &control)
  {
    control.validate();
    cell_control = control;
    servo_active = false;
    if (!control.prescribe_velocity_gradient)
      for (const ComponentControl mode : control.mode)
        servo_active |= (mode == ComponentControl::stress);
  }

  void
  PeriodicRve::select_features()
  {
    const ContactParameters &c       = rve_parameters.contact;
    const bool               bonds   = current.bonds.n_intact > 0;
    const bool               rolling = c.shape_factor > 0.;
    const bool               vdw     = c.van_der_waals_force > 0.;
    // A bonded state under a law without bonds would keep bonds whose forces
    // no kernel computes: refused (a sample with bonds loaded for the
    // Hertz-Mindlin law, say).
    DEM_REQUIRE(!bonds || law_has_bonds(c.law),
                "the state has " << current.bonds.n_intact
                                 << " intact bonds, but the contact law '"
                                 << to_string(c.law)
                                 << "' has no bonds (use an unbonded sample)");
    feature_index = 8 * static_cast<int>(c.law) + (bonds ? 4 : 0) +
                    (rolling ? 2 : 0) + (vdw ? 1 : 0);
  }

  namespace
  {
    /** The least overlap, as a fraction of the common radius, at which the
     *  critical time step evaluates a law whose stiffness grows with the
     *  overlap: a network of light contacts (or of none yet) must not get
     *  a step its next loading cannot keep. (An isolated sphere: the
     *  common radius of two of it is its radius.) */
    constexpr double time_step_overlap_floor = 1e-3;
  } // namespace

  double
  PeriodicRve::time_step_overlap(const std::size_t k) const
  {
    const ParticleArrays &p = current.particles;
    const std::uint32_t   i = key_first(current.pairs.keys[k]);
    const std::uint32_t   j = key_second(current.pairs.keys[k]);
    const double          overlap =
      p.radius[i] + p.radius[j] - current.pair_branch(k).norm();
    return std::max(overlap,
                    time_step_overlap_floor *
                      common_radius(p.radius[i], p.radius[j]));
  }

  double
  PeriodicRve::critical_time_step() const
  {
    const ParticleArrays    &p     = current.particles;
    const ContactParameters &c     = rve_parameters.contact;
    std::vector<double>     &k_tr  = stiffness_translational;
    std::vector<double>     &k_rot = stiffness_rotational;
    k_tr.assign(p.size(), 0.);
    k_rot.assign(p.size(), 0.);
    const bool overlap_dependent = law_overlap_dependent(c.law);
    for (std::size_t k = 0; k < current.pairs.size(); ++k)
      {
        const std::uint32_t i = key_first(current.pairs.keys[k]);
        const std::uint32_t j = key_second(current.pairs.keys[k]);
        PairStiffness       s = pair_stiffnesses[k];
        if (overlap_dependent)
          s = stiffness_at(c.law, s, time_step_overlap(k));
        double kn = s.normal, ks = s.shear, kr = s.rolling + s.twisting;
        const std::int32_t b = current.pairs.bond[k];
        if (b != no_bond)
          {
            const BondProperties &bp = current.bonds.properties[b];
            kn += bp.normal_stiffness;
            ks += bp.shear_stiffness;
            kr += bp.rolling_stiffness + bp.twisting_stiffness;
          }
        k_tr[i] += kn;
        k_tr[j] += kn;
        k_rot[i] += ks * p.radius[i] * p.radius[i] + kr;
        k_rot[j] += ks * p.radius[j] * p.radius[j] + kr;
      }
    double dt = HUGE_VAL;
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        if (k_tr[i] == 0.)
          {
            PairStiffness s = pair_constants(c, p.radius[i], p.radius[i]);
            if (overlap_dependent)
              s = stiffness_at(c.law, s, time_step_overlap_floor * p.radius[i]);
            k_tr[i] = s.normal;
            k_rot[i] =
              s.shear * p.radius[i] * p.radius[i] + s.rolling + s.twisting;
          }
        dt = std::min(dt, std::sqrt(p.mass[i] / k_tr[i]));
        dt = std::min(dt, std::sqrt(p.inertia[i] / k_rot[i]));
      }
    return dt;
  }

  bool
  PeriodicRve::rebuild_needed() const
  {
    if (current.needs_rebuild)
      return true;
    const Eigen::Matrix3d affine =
      current.cell.h * current.h_at_rebuild.inverse() -
      Eigen::Matrix3d::Identity();
    const double moved = 2. * std::sqrt(max_displacement_squared) +
                         affine.norm() * interaction_range;
    return moved > skin_distance;
  }

  void
  PeriodicRve::wrap_positions()
  {
    ParticleArrays &p = current.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        wrap_reduced_position(p.reduced_position[i]);
        p.position[i] = current.cell.h * p.reduced_position[i];
      }
  }

  void
  PeriodicRve::rebuild_neighbor_list()
  {
    ParticleArrays        &p = current.particles;
    const std::size_t      n = p.size();
    const Eigen::Matrix3d &h = current.cell.h;
    wrap_positions();
    for (std::size_t i = 0; i < n; ++i)
      current.displacement_since_rebuild[i].setZero();
    max_displacement_squared = 0.;
    current.h_at_rebuild     = h;

    search.find_pairs(p, current.cell, skin_distance, candidates);

    // Every intact bond stays in the list, however far it has stretched.
    const BondList   &bonds    = current.bonds;
    bool              appended = false;
    const std::size_t n_found  = candidates.size();
    for (std::size_t b = 0; b < bonds.size(); ++b)
      {
        if (!bonds.intact[b])
          continue;
        const auto it =
          std::lower_bound(candidates.begin(),
                           candidates.begin() + n_found,
                           bonds.keys[b],
                           [](const PairCandidate &c, const std::uint64_t key) {
                             return c.key < key;
                           });
        if (it != candidates.begin() + n_found && it->key == bonds.keys[b])
          continue;
        const std::uint32_t   i = key_first(bonds.keys[b]);
        const std::uint32_t   j = key_second(bonds.keys[b]);
        const Eigen::Vector3d ds =
          p.reduced_position[j] - p.reduced_position[i];
        candidates.push_back({bonds.keys[b], -ds.array().round().matrix()});
        appended = true;
      }
    if (appended)
      std::sort(candidates.begin(),
                candidates.end(),
                [](const PairCandidate &a, const PairCandidate &b) {
                  return a.key < b.key;
                });

    // Merge with the old list in linear time, keeping histories.
    const PairList            &old          = current.pairs;
    PairList                  &fresh        = scratch.pairs;
    std::vector<std::uint8_t> &fresh_active = scratch.pair_active;
    fresh.clear();
    fresh_active.clear();
    // Grow with 25 % headroom so that later rebuilds do not allocate.
    if (fresh.keys.capacity() < candidates.size() ||
        fresh.law_history.capacity() < candidates.size() * law_history_values)
      {
        const std::size_t c = candidates.size() + candidates.size() / 4;
        fresh.keys.reserve(c);
        fresh.image_shift.reserve(c);
        fresh.normal.reserve(c);
        fresh.history.reserve(c);
        fresh.bond.reserve(c);
        fresh.force.reserve(c);
        fresh.law_history.reserve(c * law_history_values);
        fresh_active.reserve(c);
      }
    const std::size_t n_law = law_history_values;
    std::size_t       o     = 0;
    for (const PairCandidate &c : candidates)
      {
        while (o < old.size() && old.keys[o] < c.key)
          ++o;
        fresh.keys.push_back(c.key);
        fresh.image_shift.push_back(c.image_shift);
        fresh.bond.push_back(no_bond);
        fresh.force.push_back(Eigen::Vector3d::Zero());
        if (o < old.size() && old.keys[o] == c.key)
          {
            fresh.normal.push_back(old.normal[o]);
            fresh.history.push_back(old.history[o]);
            fresh.law_history.insert(fresh.law_history.end(),
                                     old.law_history.begin() + o * n_law,
                                     old.law_history.begin() + (o + 1) * n_law);
            fresh.force.back() = old.force[o];
            fresh_active.push_back(current.pair_active[o]);
          }
        else
          {
            const std::uint32_t   i = key_first(c.key), j = key_second(c.key);
            const Eigen::Vector3d branch =
              h *
              (p.reduced_position[j] + c.image_shift - p.reduced_position[i]);
            fresh.normal.push_back(branch.normalized());
            fresh.history.emplace_back();
            fresh.law_history.insert(fresh.law_history.end(), n_law, 0.);
            fresh_active.push_back(0);
          }
      }
    // Attach intact bonds (both lists sorted).
    std::size_t k = 0;
    for (std::size_t b = 0; b < bonds.size(); ++b)
      {
        if (!bonds.intact[b])
          continue;
        while (k < fresh.size() && fresh.keys[k] < bonds.keys[b])
          ++k;
        // Always on: a lost bond would silently change the physics.
        DEM_REQUIRE(k < fresh.size() && fresh.keys[k] == bonds.keys[b],
                    "internal error: bond " << b << " lost in the neighbour "
                                            << "rebuild at step "
                                            << current.step);
        fresh.bond[k] = static_cast<std::int32_t>(b);
      }
    DEM_ASSERT(std::is_sorted(fresh.keys.begin(), fresh.keys.end()),
               "pair list not sorted after merge");
    std::swap(current.pairs, scratch.pairs);
    std::swap(current.pair_active, scratch.pair_active);
    current.needs_rebuild = false;
    ++current.n_rebuilds;
    update_pair_stiffnesses();

    update_time_step();
  }

  void
  PeriodicRve::update_time_step()
  {
    if (rve_parameters.time_step > 0.)
      {
        // A given time step is checked against the critical one of the
        // network once per engine (spec N4): above it the run would blow up;
        // far below it, it would run 1e6 times longer than needed without a
        // word. Once only: the critical step of the candidate pairs changes
        // as the packing deforms, and FEM x DEM points fix safety x critical
        // of their sample as a given step (the blow-up detector guards the
        // rest of the run).
        if (!time_step_checked)
          {
            const double critical = critical_time_step();
            DEM_REQUIRE(rve_parameters.time_step <= critical,
                        "Numerics/Time step = "
                          << rve_parameters.time_step
                          << " s is above the critical time step " << critical
                          << " s of the packing at step " << current.step
                          << " (spec N4; set 0 for safety x critical)");
            DEM_REQUIRE(rve_parameters.time_step >= 1e-6 * critical,
                        "Numerics/Time step = "
                          << rve_parameters.time_step
                          << " s is below 1e-6 of the critical time step "
                          << critical
                          << " s: the run would take a million times the "
                             "steps it needs (set 0 for safety x critical)");
            time_step_checked = true;
          }
        current.time_step = rve_parameters.time_step;
      }
    else
      current.time_step =
        rve_parameters.time_step_safety * critical_time_step();
  }

  namespace
  {
    /**
     * One contact's part of the servo stiffness (spec MC1): the diagonal, in
     * Voigt order, of the affine stiffness l^2 (k_n n n n n + k_t (n n I -
     * n n n n)) of a contact with branch length^2 @p l2, normal @p normal and
     * normal / tangential stiffnesses @p k_n, @p k_t [N/m] (the sum over the
     * contacts, divided by the volume, is C_c of the servo).
     */
    inline void
    add_servo_stiffness(Eigen::Matrix<double, 6, 1> &servo,
                        const double                 l2,
                        const Eigen::Vector3d       &normal,
                        const double                 k_n,
                        const double                 k_t)
    {
      const Eigen::Vector3d n2 = normal.cwiseProduct(normal);
      for (int a = 0; a < 3; ++a)
        servo[a] += l2 * (k_n * n2[a] * n2[a] + k_t * n2[a] * (1. - n2[a]));
      for (int v = 3; v < 6; ++v)
        {
          const int    a = voigt_pairs[v][0], d = voigt_pairs[v][1];
          const double cross = n2[a] * n2[d];
          servo[v] += l2 * (2. * k_n * cross +
                            k_t * (0.5 * (n2[a] + n2[d]) - 2. * cross));
        }
    }
  } // namespace

  lanes::BlockView
  PeriodicRve::block_view(const double dt)
  {
    ParticleArrays &p     = current.particles;
    PairList       &pairs = current.pairs;
    BondList       &bonds = current.bonds;
    block.resize(pair_block); // once: no allocation in a step
    // Plain-array view of the scratch, pairs, bonds and particles for the
    // kernel (field layouts: static_asserts in bonded_rolling_twisting.h).
    lanes::BlockView view;
    view.bx               = block.bx.data();
    view.by               = block.by.data();
    view.bz               = block.bz.data();
    view.squared_distance = block.squared_distance.data();
    view.nx               = block.nx.data();
    view.ny               = block.ny.data();
    view.nz               = block.nz.data();
    view.old_normal       = pairs.normal.data()->data();
    view.near             = block.near.data();
    view.first_pair       = 0;
    view.keys             = pairs.keys.data();
    view.bond             = pairs.bond.data();
    view.stiffness = reinterpret_cast<const double *>(pair_stiffnesses.data());
    view.history   = reinterpret_cast<double *>(pairs.history.data());
    view.law_history = pairs.law_history.data();
    view.bond_properties =
      reinterpret_cast<const double *>(bonds.properties.data());
    view.bond_history      = reinterpret_cast<double *>(bonds.history.data());
    view.velocity          = p.velocity.data()->data();
    view.angular_velocity  = p.angular_velocity.data()->data();
    view.radius            = p.radius.data();
    view.velocity_gradient = current.cell.velocity_gradient.data();
    view.dt                = dt;
    return view;
  }

  // The per-block steps are inlined into compute_forces: as calls they
  // would reload the arrays' addresses at every contact (+3 % of the
  // instructions of a bonded step).
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  inline void
  PeriodicRve::gather_block_geometry(const std::size_t k0, const std::size_t m)
  {
    const ParticleArrays  &p     = current.particles;
    const PairList        &pairs = current.pairs;
    const Eigen::Matrix3d &h     = current.cell.h;
    double *const          bx    = block.bx.data();
    double *const          by    = block.by.data();
    double *const          bz    = block.bz.data();
    double *const          dist2 = block.squared_distance.data();
    for (std::size_t l = 0; l < m; ++l)
      {
        const std::size_t   k      = k0 + l;
        const std::uint32_t i      = key_first(pairs.keys[k]);
        const std::uint32_t j      = key_second(pairs.keys[k]);
        Eigen::Vector3d     branch = p.position[j] - p.position[i];
        if (pairs.image_shift[k][0] != 0. || pairs.image_shift[k][1] != 0. ||
            pairs.image_shift[k][2] != 0.)
          branch += h * pairs.image_shift[k];
        bx[l]    = branch[0];
        by[l]    = branch[1];
        bz[l]    = branch[2];
        dist2[l] = branch.squaredNorm();
      }
  }

  template <class Features>
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  inline std::size_t
  PeriodicRve::select_near_pairs(const std::size_t k0,
                                 const std::size_t m,
                                 ForceSums        &sums)
  {
    const ParticleArrays &p      = current.particles;
    PairList             &pairs  = current.pairs;
    const double *const   dist2  = block.squared_distance.data();
    std::uint32_t *const  near   = block.near.data();
    const bool            energy = rve_parameters.track_energy;
    std::size_t           m_near = 0;
    for (std::size_t l = 0; l < m; ++l)
      {
        const std::size_t   k     = k0 + l;
        const std::uint32_t i     = key_first(pairs.keys[k]);
        const std::uint32_t j     = key_second(pairs.keys[k]);
        const double        reach = p.radius[i] + p.radius[j];
        const bool bonded         = Features::bonds && pairs.bond[k] != no_bond;
        if (bonded || dist2[l] <= reach * reach)
          near[m_near++] = std::uint32_t(l);
        else if (current.pair_active[k])
          {
            if (energy)
              {
                // The springs' energy goes with the history.
                const ParticleContactHistory &o = pairs.history[k];
                const PairStiffness          &s = pair_stiffnesses[k];
                sums.sliding +=
                  lanes::half_over_stiffness<1>(o.shear_force.squaredNorm(),
                                                s.shear);
                sums.rolling +=
                  lanes::half_over_stiffness<1>(o.rolling_moment.squaredNorm(),
                                                s.rolling);
                sums.twisting +=
                  lanes::half_over_stiffness<1>(o.twisting_moment *
                                                  o.twisting_moment,
                                                s.twisting);
              }
            pairs.history[k] = ParticleContactHistory();
            std::fill_n(pairs.law_history.begin() + k * law_history_values,
                        law_history_values,
                        0.);
            pairs.force[k]         = Eigen::Vector3d::Zero();
            current.pair_active[k] = 0;
          }
      }
    return m_near;
  }

  template <class Features>
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  inline void
  PeriodicRve::finish_contact(const std::size_t            k,
                              const std::size_t            l,
                              const lanes::ContactResults &r,
                              const int                    s,
                              ForceSums                   &sums)
  {
    using Interaction                 = typename Features::interaction;
    ParticleArrays       &p           = current.particles;
    PairList             &pairs       = current.pairs;
    BondList             &bonds       = current.bonds;
    const bool            touching    = r.touching[s] != 0;
    const bool            bond_broken = r.broken[s] != 0;
    const Eigen::Vector3d f2(r.force[0][s], r.force[1][s], r.force[2][s]);
    const std::uint32_t   i = key_first(pairs.keys[k]);
    const std::uint32_t   j = key_second(pairs.keys[k]);
    const std::int32_t    b = Features::bonds ? pairs.bond[k] : no_bond;
    pairs.normal[k] = Eigen::Vector3d(block.nx[l], block.ny[l], block.nz[l]);
    bool bonded     = b != no_bond;
    if (bonded && bond_broken)
      {
        bonds.intact[b]  = 0;
        bonds.history[b] = BondHistory();
        --bonds.n_intact;
        pairs.bond[k] = no_bond;
        bonded        = false;
      }
    const bool active      = bonded || touching;
    current.pair_active[k] = active;
    if (!active)
      {
        pairs.force[k].setZero();
        // A bonded pair apart whose bond broke: its own history goes, as
        // when select_near_pairs drops a pair.
        if constexpr (lanes::LawHistorySize<Interaction>::value > 0)
          std::fill_n(pairs.law_history.begin() + k * law_history_values,
                      law_history_values,
                      0.);
        return;
      }
    pairs.force[k] = f2;
    p.force[j] += f2;
    p.force[i] -= f2;
    p.torque[j] +=
      Eigen::Vector3d(r.torque_2[0][s], r.torque_2[1][s], r.torque_2[2][s]);
    p.torque[i] -=
      Eigen::Vector3d(r.torque_1[0][s], r.torque_1[1][s], r.torque_1[2][s]);
    const Eigen::Vector3d branch(block.bx[l], block.by[l], block.bz[l]);
    if (bonded)
      sums.bonded.noalias() += f2 * branch.transpose();
    else
      sums.unbonded.noalias() += f2 * branch.transpose();
    sums.force += r.force_norm[s];
    ++sums.active;
    sums.n_bonded += bonded;
    sums.touching += touching;

    if (servo_active)
      add_contact_servo_stiffness<Features>(k,
                                            l,
                                            i,
                                            j,
                                            b,
                                            touching,
                                            bonded,
                                            branch);
  }

  template <class Features>
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  inline void
  PeriodicRve::add_contact_servo_stiffness(const std::size_t      k,
                                           const std::size_t      l,
                                           const std::uint32_t    i,
                                           const std::uint32_t    j,
                                           const std::int32_t     b,
                                           const bool             touching,
                                           const bool             bonded,
                                           const Eigen::Vector3d &branch)
  {
    using Interaction               = typename Features::interaction;
    const ParticleArrays &p         = current.particles;
    PairStiffness         stiffness = pair_stiffnesses[k];
    if constexpr (Interaction::overlap_dependent)
      {
        const double scale = Interaction::stiffness_scale(
          p.radius[i] + p.radius[j] - std::sqrt(block.squared_distance[l]));
        stiffness.normal *= scale;
        stiffness.shear *= scale;
      }
    double k_n = touching ? stiffness.normal : 0.;
    double k_t = touching ? stiffness.shear : 0.;
    if (bonded)
      {
        k_n += current.bonds.properties[b].normal_stiffness;
        k_t += current.bonds.properties[b].shear_stiffness;
      }
    add_servo_stiffness(servo_stiffness,
                        branch.squaredNorm(),
                        Eigen::Vector3d(block.nx[l], block.ny[l], block.nz[l]),
                        k_n,
                        k_t);
  }

  template <class Features>
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  inline void
  PeriodicRve::run_contact_groups(lanes::BlockView &view,
                                  const std::size_t k0,
                                  const std::size_t m_near,
                                  ForceSums        &sums)
  {
    using Interaction = typename Features::interaction;
    // A local copy: the compiler can then keep the parameters (and the
    // divisions by them) in registers across the stores of the loop.
    const ContactParameters c      = rve_parameters.contact;
    const bool              energy = rve_parameters.track_energy;
    const std::uint32_t    *near   = block.near.data();
    // Contacts [0, lanes_end) go to the kernel in groups of four (AVX2)
    // then one of two, the rest one at a time.
    std::size_t lanes_end = 0;
    if (energy)
      lanes_end = 0; // one at a time, with the energy terms
    else if (contact_lanes == 4)
      lanes_end = m_near / 4 * 4 + (m_near % 4) / 2 * 2;
    else if (contact_lanes == 2)
      lanes_end = m_near / 2 * 2;

    // The kernel on groups of W = 4 (AVX2), 2 and 1 contacts, one per lane
    // (bonded_rolling_twisting_kernel.h: the same code for every W);
    // contacts are finished in order, so the accumulation is that of a
    // scalar loop.
    lanes::ContactResults lane_results;
    view.first_pair          = k0;
    std::size_t t            = 0;
    const auto  finish_group = [&](const int width) {
      for (int s = 0; s < width; ++s)
        {
          const std::size_t l = near[t + s];
          finish_contact<Features>(k0 + l, l, lane_results, s, sums);
        }
    };
#ifdef FEMXDEM_HAVE_AVX2_LANES
    if (contact_lanes == 4)
      for (; t + 4 <= lanes_end; t += 4)
        {
          lanes::compute_group_avx2<Interaction,
                                    Features::bonds,
                                    Features::rolling,
                                    Features::adhesion>(c,
                                                        view,
                                                        t,
                                                        lane_results);
          finish_group(4);
        }
#endif
    for (; t + 2 <= lanes_end; t += 2)
      {
        lanes::compute_group<2,
                             Interaction,
                             Features::bonds,
                             Features::rolling,
                             Features::adhesion>(c, view, t, lane_results);
        finish_group(2);
      }
    if (energy)
      for (; t < m_near; ++t)
        {
          lanes::compute_group<1,
                               Interaction,
                               Features::bonds,
                               Features::rolling,
                               Features::adhesion,
                               true>(c, view, t, lane_results);
          finish_group(1);
          sums.elastic += lane_results.elastic[0];
          sums.sliding += lane_results.sliding[0];
          sums.rolling += lane_results.rolling[0];
          sums.twisting += lane_results.twisting[0];
          sums.breakage += lane_results.breakage[0];
        }
    for (; t < m_near; ++t)
      {
        lanes::compute_group<1,
                             Interaction,
                             Features::bonds,
                             Features::rolling,
                             Features::adhesion>(c, view, t, lane_results);
        finish_group(1);
      }
  }

  void
  PeriodicRve::add_energy_terms(const ForceSums &sums, const double dt)
  {
    EnergyAccounts        &e = current.energy;
    const Eigen::Matrix3d &L = current.cell.velocity_gradient;
    e.elastic                = sums.elastic;
    e.sliding += sums.sliding;
    e.rolling += sums.rolling;
    e.twisting += sums.twisting;
    e.breakage += sums.breakage;
    // Work of the cell over the motion these increments followed (L over
    // dt), trapezoidal: sum 1/2 dt (S + S') : L with S = -sum f2 branch^T,
    // whose symmetric part is V sigma. The whole L, spin included (a FEM x
    // DEM point's L need not be symmetric): the affine increment of every
    // contact is L branch dt.
    const Eigen::Matrix3d vs = -(sums.bonded + sums.unbonded);
    if (e.has_volume_stress)
      e.boundary_work +=
        0.5 * dt * (e.volume_stress + vs).cwiseProduct(L).sum();
    e.volume_stress     = vs;
    e.has_volume_stress = true;
  }

  template <class Features>
  void
  PeriodicRve::compute_forces(const double dt)
  {
    ParticleArrays &p = current.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        p.force[i].setZero();
        p.torque[i].setZero();
      }
    servo_stiffness.setZero();
    ForceSums sums; // the stress sums, counts and (track_energy) energies

    // Blocks of pair_block pairs (their scratch stays in L1), each in two
    // passes. Pass 1: branch vector of every pair of the block and the list
    // of those that are bonded or touching (the others carry no force: they
    // are reset, if they were active, and skipped). Pass 2: the contact-law
    // kernel on groups of 4, 2 and 1 such pairs (it computes distance,
    // normal and frame rotation itself), each contact then finished in
    // order: bond removal, particle sums, stress and servo stiffness.
    lanes::BlockView  view    = block_view(dt);
    const std::size_t n_pairs = current.pairs.size();
    for (std::size_t k0 = 0; k0 < n_pairs; k0 += pair_block)
      {
        const std::size_t m = std::min(pair_block, n_pairs - k0);
        gather_block_geometry(k0, m);
        const std::size_t m_near = select_near_pairs<Features>(k0, m, sums);
        run_contact_groups<Features>(view, k0, m_near, sums);
      }

    store_measurements(sums.bonded,
                       sums.unbonded,
                       sums.force,
                       sums.active,
                       sums.n_bonded,
                       sums.touching);
    if (rve_parameters.track_energy)
      add_energy_terms(sums, dt);
  }

  void
  PeriodicRve::set_energy_tracking(const bool on)
  {
    DEM_REQUIRE(!on || law_tracks_energy(rve_parameters.contact.law),
                "energy tracking is not available for the contact law '"
                  << to_string(rve_parameters.contact.law)
                  << "' (docs/model.md HM6): switch it off");
    rve_parameters.track_energy = on;
    current.energy              = EnergyAccounts();
  }

  void
  PeriodicRve::store_measurements(const Eigen::Matrix3d &sum_bonded,
                                  const Eigen::Matrix3d &sum_unbonded,
                                  const double           sum_force,
                                  const std::uint64_t    n_active,
                                  const std::uint64_t    n_bonded,
                                  const std::uint64_t    n_touching)
  {
    const std::size_t n      = current.particles.size();
    const BondList   &bonds  = current.bonds;
    const double      volume = current.cell.volume();
    Measurements     &m      = current.measurements;
    m.stress_bonded = -0.5 / volume * (sum_bonded + sum_bonded.transpose());
    m.stress_unbonded =
      -0.5 / volume * (sum_unbonded + sum_unbonded.transpose());
    m.stress              = m.stress_bonded + m.stress_unbonded;
    m.n_active_contacts   = n_active;
    m.n_bonded_contacts   = n_bonded;
    m.n_touching_contacts = n_touching;
    m.n_intact_bonds      = bonds.n_intact;
    m.n_broken_bonds      = bonds.n_broken();
    m.mean_contact_force  = n_active > 0 ? sum_force / n_active : 0.;
    m.coordination_number = 2. * n_active / n;
    m.void_ratio          = volume / solid_volume - 1.;
    m.bond_degradation_number =
      n_active > 0 ? double(n_active - n_bonded) / n_active : 0.;
    const double trace = m.stress.trace();
    m.bond_degradation_stress =
      trace != 0. ? m.stress_unbonded.trace() / trace : 0.;
    servo_stiffness /= volume;
  }

  void
  PeriodicRve::update_velocity_gradient(const double dt)
  {
    if (cell_control.prescribe_velocity_gradient)
      {
        next_velocity_gradient = cell_control.velocity_gradient;
        return;
      }
    const Eigen::Matrix3d &stress = current.measurements.stress;
    Eigen::Matrix3d        D      = Eigen::Matrix3d::Zero();
    for (int v = 0; v < 6; ++v)
      {
        const int a = voigt_pairs[v][0], b = voigt_pairs[v][1];
        double    rate;
        if (cell_control.mode[v] == ComponentControl::strain_rate)
          rate = cell_control.target[v];
        else
          {
            // Spec MC1 in the tension-positive convention: d sigma = C D dt.
            const double error = cell_control.target[v] - stress(a, b);
            const double cap   = cell_control.max_strain_rate;
            rate =
              servo_stiffness[v] > 0. ?
                cell_control.servo_gain * error / (servo_stiffness[v] * dt) :
                (error > 0. ? cap : (error < 0. ? -cap : 0.));
            rate = std::clamp(rate, -cap, cap);
          }
        D(a, b) = rate;
        D(b, a) = rate;
      }
    next_velocity_gradient = D;
  }

  void
  PeriodicRve::start_fire(const FireRelaxation &parameters)
  {
    DEM_REQUIRE(parameters.max_time_step_factor >= 1. &&
                  parameters.increase >= 1. && parameters.decrease > 0. &&
                  parameters.decrease < 1. && parameters.alpha_start > 0. &&
                  parameters.alpha_start < 1. && parameters.alpha_shrink > 0. &&
                  parameters.alpha_shrink <= 1.,
                "FIRE parameters out of range (time step factor >= 1, "
                "increase >= 1, decrease and alpha start in (0, 1), alpha "
                "shrink in (0, 1])");
    DEM_REQUIRE(cell_control.prescribe_velocity_gradient &&
                  cell_control.velocity_gradient.isZero(0.),
                "FIRE relaxation needs a fixed cell (control L = 0)");
    fire           = parameters;
    fire_active    = true;
    fire_time_step = current.time_step;
    fire_alpha     = fire.alpha_start;
    fire_positive  = 0;
  }

  void
  PeriodicRve::stop_fire()
  {
    fire_active = false;
  }

  void
  PeriodicRve::fire_power_check(const double power)
  {
    const ParticleArrays &p = current.particles;
    if (power > 0.)
      {
        if (++fire_positive > fire.delay)
          {
            fire_time_step =
              std::min(fire_time_step * fire.increase,
                       fire.max_time_step_factor * current.time_step);
            fire_alpha *= fire.alpha_shrink;
          }
      }
    else
      {
        fire_positive = 0;
        fire_time_step =
          std::max(fire_time_step * fire.decrease, current.time_step);
        fire_alpha = fire.alpha_start;
        for (std::size_t i = 0; i < p.size(); ++i)
          {
            current.particles.velocity[i].setZero();
            current.particles.angular_velocity[i].setZero();
          }
      }
  }

  double
  PeriodicRve::kinetic_energy_of_fluctuations() const
  {
    const ParticleArrays &p = current.particles;
    double                k = 0.;
    for (std::size_t i = 0; i < p.size(); ++i)
      k += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() +
           0.5 * p.inertia[i] * p.angular_velocity[i].squaredNorm();
    return k;
  }

  double
  PeriodicRve::contact_power() const
  {
    const ParticleArrays &p = current.particles;
    double                w = 0.;
    for (std::size_t i = 0; i < p.size(); ++i)
      w +=
        p.force[i].dot(p.velocity[i]) + p.torque[i].dot(p.angular_velocity[i]);
    return w;
  }

  void
  PeriodicRve::integrate(const double dt)
  {
    ParticleArrays &p     = current.particles;
    const double    alpha = fire_active && !fire.local_damping ?
                              0. :
                              rve_parameters.contact.local_damping;
    // Energy balance (track_energy only): kinetic energy before the step,
    // and the losses of damping and of FIRE in it [J].
    const bool energy         = rve_parameters.track_energy;
    double     kinetic_before = 0., damping_loss = 0., fire_loss = 0.;
    // FIRE's loss is what the step's contact work (trapezoidal in the
    // velocities that moved the particles: before its stop and after its
    // mixing) did not add to the kinetic energy, less damping.
    const double power_before = fire_active ? contact_power() : 0.;
    if (energy)
      kinetic_before = kinetic_energy_of_fluctuations();
    if (fire_active)
      fire_power_check(power_before);
    fire_moved_dt = fire_active ? dt : 0.;
    current.cell.advance(next_velocity_gradient, dt);
    const Eigen::Matrix3d &h     = current.cell.h;
    const Eigen::Matrix3d &h_inv = current.cell.h_inverse;
    double      kinetic = 0., sum_net_force = 0., max_step = 0., max_disp = 0.;
    std::size_t worst      = 0;
    const std::size_t n    = p.size();
    auto              damp = [alpha, dt](Eigen::Vector3d       &acceleration,
                            const Eigen::Vector3d &velocity) {
      // Cundall local damping on the predicted mid-step velocity (spec N3).
      for (int d = 0; d < 3; ++d)
        {
          const double x =
            acceleration[d] * (velocity[d] + 0.5 * dt * acceleration[d]);
          acceleration[d] *= 1. - alpha * ((x > 0.) - (x < 0.));
        }
    };
    for (std::size_t i = 0; i < n; ++i)
      {
        sum_net_force += p.force[i].norm();
        Eigen::Vector3d a = p.force[i] / p.mass[i];
        Eigen::Vector3d w = p.torque[i] / p.inertia[i];
        if (alpha > 0.)
          {
            if (energy)
              {
                // The damping force m (a - a_damped) against the mean of
                // the old and new velocities, over dt (what it took from the
                // kinetic energy).
                const Eigen::Vector3d a0 = a, w0 = w;
                damp(a, p.velocity[i]);
                damp(w, p.angular_velocity[i]);
                damping_loss +=
                  dt * (p.mass[i] * (a0 - a).dot(p.velocity[i] + 0.5 * dt * a) +
                        p.inertia[i] *
                          (w0 - w).dot(p.angular_velocity[i] + 0.5 * dt * w));
              }
            else
              {
                damp(a, p.velocity[i]);
                damp(w, p.angular_velocity[i]);
              }
          }
        p.velocity[i] += dt * a;
        p.angular_velocity[i] += dt * w;
      }
    if (fire_active)
      {
        // v <- (1 - a) v + a |v| F / |F|, rotations likewise (whole-system
        // norms).
        double v2 = 0., f2 = 0., w2 = 0., t2 = 0.;
        for (std::size_t i = 0; i < n; ++i)
          {
            v2 += p.velocity[i].squaredNorm();
            f2 += p.force[i].squaredNorm();
            w2 += p.angular_velocity[i].squaredNorm();
            t2 += p.torque[i].squaredNorm();
          }
        const double a  = fire_alpha;
        const double cv = f2 > 0. ? a * std::sqrt(v2 / f2) : 0.;
        const double cw = t2 > 0. ? a * std::sqrt(w2 / t2) : 0.;
        for (std::size_t i = 0; i < n; ++i)
          {
            p.velocity[i] = (1. - a) * p.velocity[i] + cv * p.force[i];
            p.angular_velocity[i] =
              (1. - a) * p.angular_velocity[i] + cw * p.torque[i];
          }
      }
    for (std::size_t i = 0; i < n; ++i)
      {
        const Eigen::Vector3d step = dt * p.velocity[i];
        p.reduced_position[i] += h_inv * step;
        p.position[i] = h * p.reduced_position[i];
        current.displacement_since_rebuild[i] += step;
        max_disp =
          std::max(max_disp,
                   current.displacement_since_rebuild[i].squaredNorm());
        const double step2 = step.squaredNorm() / (p.radius[i] * p.radius[i]);
        if (step2 > max_step)
          {
            max_step = step2;
            worst    = i;
          }
        kinetic += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() +
                   0.5 * p.inertia[i] * p.angular_velocity[i].squaredNorm();
      }
    max_displacement_squared = max_disp;
    Measurements &m          = current.measurements;
    m.kinetic_energy         = kinetic;
    if (energy)
      {
        if (fire_active)
          fire_loss = 0.5 * dt * (power_before + contact_power()) -
                      (kinetic - kinetic_before) - damping_loss;
        // At the force time of this step: the mean of the half steps'
        // kinetic energies, and each step's loss half here, half at the
        // next force time (so that the balance is second order in dt).
        EnergyAccounts &e = current.energy;
        e.kinetic         = 0.5 * (kinetic_before + kinetic);
        if (!e.started)
          {
            // The first tracked step is the origin of the balance.
            const Eigen::Matrix3d vs = e.volume_stress;
            const bool            h  = e.has_volume_stress;
            const double          u  = e.elastic;
            e                        = EnergyAccounts();
            e.started                = true;
            e.elastic = e.initial_elastic = u;
            e.kinetic = e.initial_kinetic = 0.5 * (kinetic_before + kinetic);
            e.volume_stress               = vs;
            e.has_volume_stress           = h;
          }
        else
          {
            e.damping += 0.5 * (e.last_damping + damping_loss);
            e.fire += 0.5 * (e.last_fire + fire_loss);
          }
        e.last_damping = damping_loss;
        e.last_fire    = fire_loss;
      }
    m.unbalanced_force_ratio =
      m.mean_contact_force > 0. ? sum_net_force / n / m.mean_contact_force : 0.;
    const Eigen::Matrix3d D =
      0.5 * (next_velocity_gradient + next_velocity_gradient.transpose());
    const double pressure = -m.stress.trace() / 3.;
    m.inertial_number =
      pressure > 0. ? D.norm() * mean_diameter *
                        std::sqrt(rve_parameters.contact.density *
                                  rve_parameters.density_scaling / pressure) :
                      0.;
    DEM_REQUIRE(std::isfinite(kinetic),
                "RVE blew up at step " << current.step
                                       << ": kinetic energy is not finite");
    const double limit = rve_parameters.max_step_displacement;
    DEM_REQUIRE(max_step <= limit * limit,
                "RVE unstable at step "
                  << current.step << ": particle " << worst << " moved "
                  << std::sqrt(max_step) << " radii in one step (limit "
                  << limit << "); kinetic energy " << kinetic
                  << " J; time step " << dt << " s too large?");
  }

  template <class Features>
  void
  PeriodicRve::run_steps(const std::uint64_t n_steps)
  {
    const int my_features = feature_index;
    for (std::uint64_t k = 0; k < n_steps; ++k)
      {
        if (rebuild_needed())
          {
            rebuild_neighbor_list();
            select_features();
            if (feature_index != my_features)
              {
                remaining_steps = n_steps - k;
                return;
              }
          }
        if (fire_active) // the cap follows the engine's step (rebuilds)
          fire_time_step =
            std::min(fire_time_step,
                     fire.max_time_step_factor * current.time_step);
        const double dt = fire_active ? fire_time_step : current.time_step;
        // The contact histories advance by the relative velocities times the
        // step that moved the particles last (the previous one): after a
        // FIRE step that is FIRE's, which may differ from this step's.
        compute_forces<Features>(fire_moved_dt > 0. ? fire_moved_dt : dt);
        // A bond broken in this step may change the feature set; the
        // remaining work of this step is identical, so switch afterwards.
        update_velocity_gradient(dt);
        integrate(dt);
        ++current.step;
        current.time += dt;
        if constexpr (Features::bonds)
          if (current.bonds.n_intact == 0)
            {
              select_features();
              remaining_steps = n_steps - k - 1;
              return;
            }
      }
    remaining_steps = 0;
  }

  namespace
  {
    /** Feature index: 8 x the law's number in the registry (law_list.h)
     *  + bit 2 bonds (a law without bonds has no such index) + bit 1
     *  rolling + bit 0 adhesion. */
    template <int index>
    using FeaturesOf = ContactFeatures<(index & 4) != 0,
                                       (index & 2) != 0,
                                       (index & 1) != 0,
                                       ContactLawKernel<index / 8>>;

    /** f(FeaturesOf<index>()). */
    template <int index, class Function>
    void
    call_with_features(const Function &f)
    {
      f(FeaturesOf<index>());
    }

    /** call_with_features<index> if that index names a feature set (bonds
     *  only for a law that has them), else null: each feature set is
     *  instantiated once. */
    template <int index, class Function>
    constexpr void (*features_call())(const Function &)
    {
      if constexpr ((index & 4) == 0 || ContactLawKernel<index / 8>::has_bonds)
        return &call_with_features<index, Function>;
      else
        return nullptr;
    }

    template <class Function, int... index>
    void
    with_features(const int       i,
                  const Function &f,
                  std::integer_sequence<int, index...>)
    {
      using Call                    = void (*)(const Function &);
      static constexpr Call calls[] = {features_call<index, Function>()...};
      DEM_REQUIRE(i >= 0 && i < static_cast<int>(sizeof...(index)) &&
                    calls[i] != nullptr,
                  "bad feature index " << i);
      calls[i](f);
    }

    /** Call @p f with the ContactFeatures of @p index (0 .. 8 x the number
     *  of laws), chosen once. */
    template <class Function>
    void
    with_features(const int index, const Function &f)
    {
      with_features(index,
                    f,
                    std::make_integer_sequence<int, 8 * n_contact_laws>());
    }
  } // namespace

  void
  PeriodicRve::run(const std::uint64_t n_steps)
  {
    cell_control.validate();
    remaining_steps = n_steps;
    while (remaining_steps > 0)
      {
        const std::uint64_t n = remaining_steps;
        with_features(feature_index, [this, n](auto features) {
          run_steps<decltype(features)>(n);
        });
      }
    // Always on: the state a run leaves must be one this engine accepts
    // (the constructor's check), not only at its next neighbour rebuild, or
    // a committed or checkpointed state could not be loaded again.
    require_cell_wide_enough();
  }

  void
  PeriodicRve::require_cell_wide_enough() const
  {
    const double width = current.cell.perpendicular_widths().minCoeff();
    DEM_REQUIRE(width > 2. * interaction_range,
                "periodic cell too small: perpendicular width "
                  << width << " m must exceed twice the interaction range "
                  << interaction_range << " m (largest diameter + skin) of "
                  << current.particles.size()
                  << " particles: the cell holds too few particles for "
                     "this deformation (use more)");
  }

  int
  PeriodicRve::default_contact_lanes()
  {
    return lanes::avx2_available() ? 4 : 2;
  }

  void
  PeriodicRve::set_contact_lanes(const int n_lanes)
  {
    DEM_REQUIRE(n_lanes == 1 || n_lanes == 2 ||
                  (n_lanes == 4 && lanes::avx2_available()),
                "contact lanes must be 1, 2 or (with AVX2) 4, not "
                  << n_lanes
                  << (n_lanes == 4 ? " (this build or processor has no AVX2)" :
                                     ""));
    contact_lanes = n_lanes;
  }

  void
  PeriodicRve::refresh_measurements()
  {
    if (rebuild_needed())
      {
        rebuild_neighbor_list();
        select_features();
      }
    with_features(feature_index, [this](auto features) {
      compute_forces<decltype(features)>(0.);
    });
    select_features();
  }

  std::size_t
  PeriodicRve::install_bonds()
  {
    const ParticleArrays    &p = current.particles;
    const ContactParameters &c = rve_parameters.contact;
    DEM_REQUIRE(law_has_bonds(c.law),
                "the contact law '" << to_string(c.law)
                                    << "' has no bonds: none can be "
                                       "installed (Sample/Install bonds = "
                                       "false)");
    double r_max = 0.;
    for (const double r : p.radius)
      r_max = std::max(r_max, r);
    // Largest gap that can be bonded: g_c R_b <= g_c lambda_b R_max.
    const double threshold =
      c.bond_gap_threshold * c.bond_radius_multiplier * r_max;
    wrap_positions();
    search.find_pairs(p,
                      current.cell,
                      std::max(skin_distance, 1.01 * threshold),
                      candidates);
    BondList &bonds = current.bonds;
    bonds           = BondList();
    for (const PairCandidate &pc : candidates)
      {
        const std::uint32_t   i = key_first(pc.key), j = key_second(pc.key);
        const Eigen::Vector3d branch =
          current.cell.h *
          (p.reduced_position[j] + pc.image_shift - p.reduced_position[i]);
        const double gap = branch.norm() - p.radius[i] - p.radius[j];
        const double bond_radius =
          c.bond_radius_multiplier * common_radius(p.radius[i], p.radius[j]);
        if (gap < c.bond_gap_threshold * bond_radius)
          {
            bonds.keys.push_back(pc.key);
            bonds.properties.push_back(
              bond_properties(c, p.radius[i], p.radius[j], gap));
            bonds.history.emplace_back();
            bonds.intact.push_back(1);
          }
      }
    bonds.n_intact        = bonds.size();
    current.needs_rebuild = true;
    refresh_measurements();
    return bonds.size();
  }
} // namespace femxdem::dem

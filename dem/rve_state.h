#ifndef femxdem_dem_rve_state_h
#define femxdem_dem_rve_state_h

/**
 * @file
 * The whole state of a periodic RVE as one value (DESIGN: "RVE state is a
 * value"): particles, cell, pair list with history, bonds, neighbour-list
 * bookkeeping, counters and the measurements of the last step. Copying a
 * state into another reuses its storage; two states compare equal only if
 * every bit that influences the continuation is equal, so a restored state
 * continues exactly as the original.
 */

#include "dem/contact_list.h"
#include "dem/particles.h"
#include "dem/periodic_cell.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace femxdem::dem
{
  /**
   * Quantities measured at the last step (spec 2.10, paper eqs. 17-25).
   * Stresses are tension positive (dem/conventions.h).
   */
  struct Measurements
  {
    /** Love-Weber stress of all contacts, eq. 23 [Pa]. */
    Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
    /** Part carried by contacts with an intact bond [Pa]. */
    Eigen::Matrix3d stress_bonded = Eigen::Matrix3d::Zero();
    /** Part carried by contacts without an intact bond, sigma^(d) of eq. 25
     * [Pa]. */
    Eigen::Matrix3d stress_unbonded = Eigen::Matrix3d::Zero();
    /** Contacts that touch (overlap >= 0) or have an intact bond (AMBIG-10). */
    std::uint64_t n_active_contacts = 0;
    /** Active contacts with an intact bond. */
    std::uint64_t n_bonded_contacts = 0;
    /** Contacts that touch. */
    std::uint64_t n_touching_contacts = 0;
    std::uint64_t n_intact_bonds      = 0;
    std::uint64_t n_broken_bonds      = 0;
    /** B_N = N^d / N over active contacts, eq. 24 [-]. */
    double bond_degradation_number = 0.;
    /** B_0 = tr sigma^(d) / tr sigma, eq. 25 with AMBIG-7 [-]. */
    double bond_degradation_stress = 0.;
    /** 2 N_active / N_particles [-]. */
    double coordination_number = 0.;
    /** e = V / V_s - 1 (M4) [-]. */
    double void_ratio = 0.;
    /** Mean |net force| over particles / mean |contact force| [-]. */
    double unbalanced_force_ratio = 0.;
    /** Mean |contact force| over active contacts [N]. */
    double mean_contact_force = 0.;
    /** Translational + rotational kinetic energy of the fluctuations [J]. */
    double kinetic_energy = 0.;
    /** I = |D| d_mean sqrt(rho/p), |D| the Frobenius norm (spec 2.5), rho
     *  the inertial density (Density x Density scaling) [-]. */
    double inertial_number = 0.;

    bool
    operator==(const Measurements &o) const
    {
      return stress == o.stress && stress_bonded == o.stress_bonded &&
             stress_unbonded == o.stress_unbonded &&
             n_active_contacts == o.n_active_contacts &&
             n_bonded_contacts == o.n_bonded_contacts &&
             n_touching_contacts == o.n_touching_contacts &&
             n_intact_bonds == o.n_intact_bonds &&
             n_broken_bonds == o.n_broken_bonds &&
             kinetic_energy == o.kinetic_energy &&
             unbalanced_force_ratio == o.unbalanced_force_ratio;
    }
  };

  /**
   * B_0 of eq. 25 from the axial (z) normal component instead of the trace
   * (AMBIG-7): sigma^(d)_zz / sigma_zz, the share of the stress along the
   * loading axis (sigma_1 of every element test of the paper) carried by
   * contacts without an intact bond; a sensitivity check of the trace
   * definition (docs/paper_reproduction.md). 0 where sigma_zz = 0, as
   * Measurements::bond_degradation_stress [-].
   */
  inline double
  axial_bond_degradation_stress(const Measurements &m)
  {
    return m.stress(2, 2) != 0. ? m.stress_unbonded(2, 2) / m.stress(2, 2) : 0.;
  }

  /**
   * The energy balance of a run (docs/energy_balance.md), kept while
   * RveParameters::track_energy is on [J]. Values at the time of the last
   * force evaluation (step n): the work done on the sample by the cell, the
   * energy stored in the springs of contacts and bonds, the kinetic energy
   * of the fluctuations (mean of the half steps around n), and what each
   * mechanism dissipated, all from the start of tracking (the first tracked
   * step; the stored and kinetic energies then are kept as the origin).
   */
  struct EnergyAccounts
  {
    bool   started         = false;
    double boundary_work   = 0.; ///< sum of 1/2 dt (V sigma + V' sigma') : D
    double elastic         = 0.; ///< in contact and bond springs, now
    double kinetic         = 0.; ///< translational + rotational, now
    double sliding         = 0.; ///< shear sliders (friction)
    double rolling         = 0.; ///< rolling sliders
    double twisting        = 0.; ///< twisting sliders
    double damping         = 0.; ///< Cundall local damping
    double breakage        = 0.; ///< bonds' energy when they broke
    double fire            = 0.; ///< taken by FIRE's velocity mixing and stops
    double initial_elastic = 0.;
    double initial_kinetic = 0.;
    /** -sum f2 branch^T at the last force evaluation [J] (its symmetric
     *  part is V sigma; trapezoidal work with the whole L). */
    Eigen::Matrix3d volume_stress     = Eigen::Matrix3d::Zero();
    bool            has_volume_stress = false;
    /** The last step's damping and FIRE losses (each step's loss counts
     *  half at its force time and half at the next, as the kinetic energy). */
    double last_damping = 0.;
    double last_fire    = 0.;

    /** Everything dissipated [J]. */
    double
    dissipated() const
    {
      return sliding + rolling + twisting + damping + breakage + fire;
    }

    /** Boundary work - (change of stored + kinetic energy) - dissipated [J]. */
    double
    imbalance() const
    {
      return boundary_work - (elastic - initial_elastic) -
             (kinetic - initial_kinetic) - dissipated();
    }

    bool
    operator==(const EnergyAccounts &o) const
    {
      return started == o.started && boundary_work == o.boundary_work &&
             elastic == o.elastic && kinetic == o.kinetic &&
             sliding == o.sliding && rolling == o.rolling &&
             twisting == o.twisting && damping == o.damping &&
             breakage == o.breakage && fire == o.fire &&
             initial_elastic == o.initial_elastic &&
             initial_kinetic == o.initial_kinetic &&
             volume_stress == o.volume_stress &&
             has_volume_stress == o.has_volume_stress &&
             last_damping == o.last_damping && last_fire == o.last_fire;
    }
  };

  /** Everything that defines the continuation of an RVE run. */
  struct RveState
  {
    ParticleArrays particles;
    PeriodicCell   cell;
    PairList       pairs;
    /** 1 if the pair touched or was bonded in the last step. */
    std::vector<std::uint8_t> pair_active;
    BondList                  bonds;

    /** Fluctuating displacement of each particle since the last rebuild [m]. */
    std::vector<Eigen::Vector3d> displacement_since_rebuild;
    /** H at the last rebuild (affine part of the rebuild criterion). */
    Eigen::Matrix3d h_at_rebuild  = Eigen::Matrix3d::Identity();
    bool            needs_rebuild = true;

    std::uint64_t step       = 0;
    double        time       = 0.; ///< [s]
    double        time_step  = 0.; ///< [s], 0 until the first step
    std::uint64_t n_rebuilds = 0;
    Measurements  measurements;
    /** Kept only while RveParameters::track_energy is on. */
    EnergyAccounts energy;

    bool
    operator==(const RveState &o) const
    {
      return particles == o.particles && cell == o.cell && pairs == o.pairs &&
             pair_active == o.pair_active && bonds == o.bonds &&
             displacement_since_rebuild == o.displacement_since_rebuild &&
             h_at_rebuild == o.h_at_rebuild &&
             needs_rebuild == o.needs_rebuild && step == o.step &&
             time == o.time && time_step == o.time_step &&
             n_rebuilds == o.n_rebuilds && measurements == o.measurements &&
             energy == o.energy;
    }

    /** Branch vector of pair @p k: from the centre of its first particle to
     *  the periodic image of its second, x_2 - x_1 + H shift [m] (the
     *  critical time step and the contact network; the force loop gathers
     *  the same sum per block). */
    Eigen::Vector3d
    pair_branch(const std::size_t k) const
    {
      const std::uint32_t i = key_first(pairs.keys[k]);
      const std::uint32_t j = key_second(pairs.keys[k]);
      return particles.position[j] - particles.position[i] +
             cell.h * pairs.image_shift[k];
    }
  };
} // namespace femxdem::dem

#endif

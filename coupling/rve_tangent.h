/**
 * @file coupling/rve_tangent.h
 * The tangents a 'dem rve' material point returns with its stress (entry
 * Tangent of coupling/rve_material_point.h), as functions of the RVE and
 * of the point's increment. Stiffnesses in Pa, strains dimensionless,
 * tension positive (dem/conventions.h).
 *
 * - relaxed network: the elastic stiffness of the current contact network
 *   with the particles relaxed to equilibrium (dem/contact_network.h);
 * - contact stiffness: its affine (Voigt) bound;
 * - sample moduli: the sample's isotropic K, G (fem::isotropic_stiffness);
 * - sample secant: those moduli softened along the increment by its work
 *   secant (docs/newton.md);
 * - probe: central differences of six strain probes of the trial state.
 */
#ifndef FEMXDEM_COUPLING_RVE_TANGENT_H
#define FEMXDEM_COUPLING_RVE_TANGENT_H

#include "dem/rve.h"

#include <deal.II/base/symmetric_tensor.h>

#include <cstdint>

namespace femxdem::coupling
{
  /** The network tangent of @p rve's current state: the relaxed network's
   *  stiffness if @p relaxed, else the contact stiffness (affine bound). */
  dealii::SymmetricTensor<4, 3>
  network_tangent(const dem::PeriodicRve &rve, bool relaxed);

  /**
   * Sample secant: the isotropic C softened along the direction n of the
   * increment d_eps (from the committed state) only,
   *   C_s = C - (1 - a) (C : n) (x) (C : n) / (n : C : n),
   *   a = (d_sigma : d_eps) / (d_eps : C : d_eps) clamped to [minimum, 1].
   * C_s : n = a C : n, so d_eps : C_s : d_eps is the increment's work; a
   * strain orthogonal to n in C's metric keeps the elastic stiffness, as an
   * elastic-plastic point unloads; C_s stays symmetric positive definite.
   * An increment whose elastic stress |C : d_eps| is below 1e-3
   * |committed_stress| says more of the DEM's noise than of its stiffness:
   * @p committed_tangent is returned.
   */
  dealii::SymmetricTensor<4, 3>
  secant_tangent(const dealii::SymmetricTensor<4, 3> &C,
                 const dealii::SymmetricTensor<2, 3> &d_eps,
                 const dealii::SymmetricTensor<2, 3> &d_sigma,
                 const dealii::SymmetricTensor<2, 3> &committed_stress,
                 const dealii::SymmetricTensor<4, 3> &committed_tangent,
                 double                               minimum);

  /**
   * Probe: six pairs of strain probes +-h/2 (engineering h for shear) of
   * @p engine's current state, each @p steps DEM steps at a constant
   * velocity gradient (time step @p dt [s]); C e_kl = d sigma / d eps_kl by
   * central differences, symmetrised (the Newton solver uses CG). @p engine is
   * set back to its state before; @p particle_steps grows by the DEM
   * particle-steps run.
   */
  dealii::SymmetricTensor<4, 3>
  probe_tangent(dem::PeriodicRve &engine,
                double            h,
                unsigned int      steps,
                double            dt,
                std::uint64_t    &particle_steps);
} // namespace femxdem::coupling

#endif

#ifndef femxdem_dem_contact_network_h
#define femxdem_dem_contact_network_h
/**
 * @file
 * Continuum quantities of the current contact network of an RVE, used by
 * the FEM x DEM coupling (spec PC4) and in the homogenised fields.
 *
 * Elastic stiffness (Kruyt & Rothenburg 1998, Int J Solids Struct 35;
 * YADE utils.getStressAndTangent), uniform-strain (Voigt) bound:
 *   C_ijkl = (1/V) sum_c [k_n n_i n_k + k_t (delta_ik - n_i n_k)] l_j l_l,
 * minor-symmetrised, with l the branch vector (centre 1 -> centre 2 incl. the
 * periodic image) [m], n = l/|l|, and k_n, k_t [N/m] the particle springs
 * of touching pairs (eqs 5-6) plus the bond springs of intact bonds
 * (eqs 11-12) in parallel. Units Pa; stress/strain tension positive.
 *
 * Relaxed stiffness (Kruyt & Rothenburg 1998 sec. 4; Agnolin & Roux 2007,
 * Phys Rev E 76, 061304): the particles (3 translations + 3 rotations
 * each) are allowed to find the equilibrium of the linearised network at
 * the imposed macroscopic strain,
 *   C = (1/V) [K_EE - K_Eq K_qq^{-1} K_qE],
 * with, per active contact, the relative displacement at the contact point
 * Delta = u_2 - u_1 + G l + theta_2 x r_2 - theta_1 x r_1 (r_a = contact
 * point - centre a) loaded by K_c = k_n n n^T + k_t (I - n n^T), and the
 * relative rotation theta_2 - theta_1 by k_r (I - n n^T) + k_tw n n^T (the
 * rolling/twisting springs of touching pairs and of bonds). K_qq is solved
 * by a sparse LDL^T with a 1e-10 relative diagonal shift, which only fixes
 * the rigid translations and rattlers (they carry no load). The affine
 * (Voigt) value is an upper bound of this one; the relaxed one is what the
 * RVE's elastic unload-reload response approaches. Units Pa.
 *
 * Fabric (Oda 1982): Phi = (1/N_c) sum_c n (x) n over active contacts;
 * with E(n) = (1/4 pi)(1 + a_ij n_i n_j), a_ij = (15/2) dev(Phi)_ij, and the
 * scalar anisotropy a = sqrt(3/2 a_ij a_ij) [-] (0 for an isotropic network).
 */
#include "dem/rve.h"

#include <Eigen/Core>

namespace femxdem::dem
{
  /** C as a 9 x 9 matrix, C(3 i + j, 3 k + l) [Pa]. */
  using StiffnessMatrix9 = Eigen::Matrix<double, 9, 9>;

  /** Voigt-bound elastic stiffness of the current network of @p rve. */
  StiffnessMatrix9
  contact_stiffness_tensor(const PeriodicRve &rve);

  /** 1/4 (C_ijkl + C_jikl + C_ijlk + C_jilk) (stress, strain symmetric). */
  StiffnessMatrix9
  minor_symmetrised(const StiffnessMatrix9 &C);

  /** Relaxed (non-affine) elastic stiffness of the current network. */
  StiffnessMatrix9
  relaxed_contact_stiffness_tensor(const PeriodicRve &rve);

  /** Fabric tensor Phi of the active contacts (trace 1; zero if none). */
  Eigen::Matrix3d
  fabric_tensor(const RveState &state);

  /** Scalar second-order fabric anisotropy a of @p fabric. */
  double
  fabric_anisotropy(const Eigen::Matrix3d &fabric);
} // namespace femxdem::dem
#endif

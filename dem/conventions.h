#ifndef femxdem_dem_conventions_h
#define femxdem_dem_conventions_h

/**
 * @file
 * The one place where femxdem's sign convention and units are fixed.
 *
 * Inside the code (DEM, FEM, coupling):
 *  - SI units (m, kg, s, N, Pa).
 *  - Continuum convention: stress and strain TENSION POSITIVE, the Cauchy
 *    stress of an RVE is the Love-Weber average
 *    $\sigma = -\frac{1}{V}\sum_c \mathbf f_c \otimes \mathbf l_c$ with
 *    $\mathbf f_c$ the contact force on particle 2 and
 *    $\mathbf l_c = \mathbf x_2 - \mathbf x_1$ (paper eq. 23 with the sign
 *    flipped, because the paper's stresses are compression positive).
 *  - Contact scalars (normal forces F_n, overlaps delta_n) follow every DEM
 *    code: F_n > 0 is repulsive (compressive), delta_n > 0 is overlap.
 *  - Voigt order: xx, yy, zz, yz, xz, xy (components 0..5).
 *
 * At the output edge, soil-mechanics quantities (compression positive) are
 * produced only by the functions below.
 */

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace femxdem::dem
{
  /** Voigt index pairs in the order xx, yy, zz, yz, xz, xy. */
  inline constexpr std::array<std::array<int, 2>, 6> voigt_pairs = {
    {{{0, 0}}, {{1, 1}}, {{2, 2}}, {{1, 2}}, {{0, 2}}, {{0, 1}}}};

  /** Soil-mechanics invariants of a stress, compression positive. */
  struct SoilStress
  {
    /** Principal stresses, compression positive, sigma_1 >= sigma_2 >= sigma_3
     * [Pa]. */
    std::array<double, 3> principal;
    /** Mean effective stress p = (s1+s2+s3)/3, paper eq. 17 [Pa]. */
    double p;
    /** Deviator q = sqrt(2)/2 sqrt(sum (si-sj)^2), paper eq. 18 [Pa]. */
    double q;
  };

  /** Convert a tension-positive Cauchy stress to soil-mechanics invariants. */
  SoilStress
  to_soil_stress(const Eigen::Matrix3d &stress_tension_positive);

  /** Soil-mechanics strain invariants, contraction positive. */
  struct SoilStrain
  {
    /** Principal strains, contraction positive, e1 >= e2 >= e3. */
    std::array<double, 3> principal;
    /** Volumetric strain e1+e2+e3, paper eq. 19. */
    double volumetric;
    /** Shear strain sqrt(2)/3 sqrt(sum (ei-ej)^2), paper eq. 20. */
    double shear;
  };

  /** Convert an extension-positive small-strain tensor to soil invariants. */
  SoilStrain
  to_soil_strain(const Eigen::Matrix3d &strain_extension_positive);
} // namespace femxdem::dem

#endif

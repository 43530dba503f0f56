#include "dem/conventions.h"

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace femxdem::dem
{
  namespace
  {
    std::array<double, 3>
    sorted_compression_eigenvalues(const Eigen::Matrix3d &tension_positive)
    {
      const Eigen::Matrix3d symmetric =
        0.5 * (tension_positive + tension_positive.transpose());
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
        symmetric,
        Eigen::EigenvaluesOnly);
      std::array<double, 3> values = {-solver.eigenvalues()[0],
                                      -solver.eigenvalues()[1],
                                      -solver.eigenvalues()[2]};
      std::sort(values.begin(), values.end(), std::greater<double>());
      return values;
    }

    double
    deviatoric_norm(const std::array<double, 3> &v)
    {
      return std::sqrt((v[0] - v[1]) * (v[0] - v[1]) +
                       (v[1] - v[2]) * (v[1] - v[2]) +
                       (v[2] - v[0]) * (v[2] - v[0]));
    }
  } // namespace

  SoilStress
  to_soil_stress(const Eigen::Matrix3d &stress_tension_positive)
  {
    SoilStress result;
    result.principal = sorted_compression_eigenvalues(stress_tension_positive);
    result.p =
      (result.principal[0] + result.principal[1] + result.principal[2]) / 3.;
    result.q = std::sqrt(2.) / 2. * deviatoric_norm(result.principal);
    return result;
  }

  SoilStrain
  to_soil_strain(const Eigen::Matrix3d &strain_extension_positive)
  {
    SoilStrain result;
    result.principal =
      sorted_compression_eigenvalues(strain_extension_positive);
    result.volumetric =
      result.principal[0] + result.principal[1] + result.principal[2];
    result.shear = std::sqrt(2.) / 3. * deviatoric_norm(result.principal);
    return result;
  }
} // namespace femxdem::dem

/**
 * @file coupling/tensor_conversion.h
 * The one place where dealii::Tensor and Eigen::Matrix3d meet (STYLE 2).
 * Both sides are tension positive, SI; no sign changes here.
 */
#ifndef FEMXDEM_COUPLING_TENSOR_CONVERSION_H
#define FEMXDEM_COUPLING_TENSOR_CONVERSION_H

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include "dem/contact_network.h"

#include <Eigen/Core>

namespace femxdem::coupling
{
  inline Eigen::Matrix3d
  to_eigen(const dealii::Tensor<2, 3> &t)
  {
    Eigen::Matrix3d m;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        m(i, j) = t[i][j];
    return m;
  }

  /** Symmetric part of @p m as a deal.II symmetric tensor. */
  inline dealii::SymmetricTensor<2, 3>
  to_symmetric_tensor(const Eigen::Matrix3d &m)
  {
    dealii::SymmetricTensor<2, 3> t;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        t[i][j] = 0.5 * (m(i, j) + m(j, i));
    return t;
  }

  /** C(3 i + j, 3 k + l) -> C_ijkl (C must have minor symmetries). */
  inline dealii::SymmetricTensor<4, 3>
  to_symmetric_tensor(const dem::StiffnessMatrix9 &c)
  {
    dealii::SymmetricTensor<4, 3> t;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int l = k; l < 3; ++l)
            t[i][j][k][l] = c(3 * i + j, 3 * k + l);
    return t;
  }
} // namespace femxdem::coupling

#endif

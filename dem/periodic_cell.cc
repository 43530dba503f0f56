#include "dem/periodic_cell.h"

#include "dem/assert.h"

#include <cmath>

namespace femxdem::dem
{
  void
  PeriodicCell::set_matrix(const Eigen::Matrix3d &new_h)
  {
    DEM_REQUIRE(new_h.allFinite(), "cell matrix is not finite");
    const double det = new_h.determinant();
    DEM_REQUIRE(det > 0.,
                "cell matrix has non-positive volume " << det
                                                       << " m^3 (overlapping "
                                                          "or inverted cell)");
    h           = new_h;
    h_inverse   = new_h.inverse();
    reference_h = new_h;
    strain.setZero();
  }

  void
  PeriodicCell::advance(const Eigen::Matrix3d &L, const double dt)
  {
    const Eigen::Matrix3d next = (Eigen::Matrix3d::Identity() + dt * L) * h;
    // Always on: an inverted or collapsed cell would silently flip the sign
    // of the stress (sigma = -1/V sum ...) instead of failing.
    const double volume = next.determinant();
    // |dt L_ij| < 0.5 also rules out a step that inverts two directions
    // (positive determinant).
    DEM_REQUIRE(volume > 0. && std::isfinite(volume) &&
                  (dt * L).cwiseAbs().maxCoeff() < 0.5,
                "the cell's velocity gradient inverts or collapses it in one "
                "step: volume "
                  << volume << " m^3 after (I + dt L) with dt L = "
                  << (dt * L).format(Eigen::IOFormat(4, 0, " ", "; "))
                  << " (|dt L_ij| must stay below 0.5: strain per DEM step "
                     "too large?)");
    velocity_gradient = L;
    h                 = next;
    h_inverse         = h.inverse();
    strain += 0.5 * dt * (L + L.transpose());
  }

  Eigen::Vector3d
  PeriodicCell::perpendicular_widths() const
  {
    const double    v = volume();
    Eigen::Vector3d w;
    for (int i = 0; i < 3; ++i)
      w[i] = v / h.col((i + 1) % 3).cross(h.col((i + 2) % 3)).norm();
    return w;
  }

  CellControl
  CellControl::velocity_gradient_control(const Eigen::Matrix3d &L)
  {
    CellControl control;
    control.prescribe_velocity_gradient = true;
    control.velocity_gradient           = L;
    return control;
  }

  CellControl
  CellControl::isotropic_stress(const double stress, const double max_rate)
  {
    CellControl control;
    for (int c = 0; c < 3; ++c)
      {
        control.mode[c]   = ComponentControl::stress;
        control.target[c] = stress;
      }
    control.max_strain_rate = max_rate;
    return control;
  }

  void
  CellControl::validate() const
  {
    DEM_REQUIRE(velocity_gradient.allFinite(),
                "prescribed velocity gradient is not finite");
    for (int c = 0; c < 6; ++c)
      DEM_REQUIRE(std::isfinite(target[c]),
                  "control target of component " << c << " is not finite");
    DEM_REQUIRE(servo_gain > 0. && servo_gain <= 1.,
                "servo gain " << servo_gain << " is outside (0, 1]");
    DEM_REQUIRE(max_strain_rate > 0. && std::isfinite(max_strain_rate),
                "maximum strain rate " << max_strain_rate
                                       << " 1/s must be positive");
  }
} // namespace femxdem::dem

#ifndef femxdem_dem_periodic_cell_h
#define femxdem_dem_periodic_cell_h

/**
 * @file
 * Periodic cell (spec 2.8, 2.9): matrix H whose columns are the base
 * vectors, deformed by a velocity gradient L as H <- (I + L dt) H (spec PC1,
 * YADE Cell::integrateAndUpdate), and the mixed strain-rate / stress control
 * that sets L each step.
 *
 * Strain is the time integral of the rate of deformation D = sym(L)
 * (logarithmic strain for coaxial paths), tension/extension positive
 * (dem/conventions.h).
 */

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <array>

namespace femxdem::dem
{
  /** State of the periodic cell. */
  struct PeriodicCell
  {
    Eigen::Matrix3d h = Eigen::Matrix3d::Identity(); ///< base vectors [m]
    Eigen::Matrix3d h_inverse = Eigen::Matrix3d::Identity();
    /** Velocity gradient of the last step [1/s]. */
    Eigen::Matrix3d velocity_gradient = Eigen::Matrix3d::Zero();
    /** int D dt since the reference state, extension positive [-]. */
    Eigen::Matrix3d strain = Eigen::Matrix3d::Zero();
    /** H of the reference state (strain = 0). */
    Eigen::Matrix3d reference_h = Eigen::Matrix3d::Identity();

    double
    volume() const
    {
      return h.determinant();
    }

    /** Set H (and the reference) and check it is a proper cell. */
    void
    set_matrix(const Eigen::Matrix3d &new_h);

    /** Advance by one step of length @p dt with velocity gradient @p L. */
    void
    advance(const Eigen::Matrix3d &L, const double dt);

    /**
     * Perpendicular width of the cell along each base vector,
     * V / |a_j x a_k| [m]; a sphere of diameter d fits only if d < width.
     */
    Eigen::Vector3d
    perpendicular_widths() const;

    bool
    operator==(const PeriodicCell &other) const
    {
      return h == other.h && h_inverse == other.h_inverse &&
             velocity_gradient == other.velocity_gradient &&
             strain == other.strain && reference_h == other.reference_h;
    }
  };

  /** How one of the six independent components is controlled. */
  enum class ComponentControl
  {
    strain_rate, ///< D_ij prescribed [1/s]
    stress       ///< sigma_ij prescribed (servo, spec MC1) [Pa]
  };

  /**
   * Mixed control of the cell (spec 2.9). Either a full velocity gradient is
   * prescribed (FEM coupling, spec PC4), or each Voigt component
   * (xx, yy, zz, yz, xz, xy) of the rate of deformation or of the stress
   * (tension positive) is prescribed; L is then symmetric.
   */
  struct CellControl
  {
    bool            prescribe_velocity_gradient = false;
    Eigen::Matrix3d velocity_gradient    = Eigen::Matrix3d::Zero(); ///< [1/s]
    std::array<ComponentControl, 6> mode = {{ComponentControl::strain_rate,
                                             ComponentControl::strain_rate,
                                             ComponentControl::strain_rate,
                                             ComponentControl::strain_rate,
                                             ComponentControl::strain_rate,
                                             ComponentControl::strain_rate}};
    /** Strain rate [1/s] or stress target [Pa], per Voigt component. */
    std::array<double, 6> target = {{0., 0., 0., 0., 0., 0.}};
    /** Servo gain alpha of spec MC1 (fraction of the error per step). */
    double servo_gain = 0.1;
    /** Cap on |D_ij| of stress-controlled components [1/s]. */
    double max_strain_rate = 10.;

    /** Control that imposes L = @p L (FEM coupling). */
    static CellControl
    velocity_gradient_control(const Eigen::Matrix3d &L);
    /** All six components stress-controlled at an isotropic stress (tension
     * positive). */
    static CellControl
    isotropic_stress(const double stress, const double max_rate);

    /** Throw dem::Error if a value is non-finite or out of range. */
    void
    validate() const;
  };
} // namespace femxdem::dem

#endif

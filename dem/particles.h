#ifndef femxdem_dem_particles_h
#define femxdem_dem_particles_h

/**
 * @file
 * Spherical particles in structure-of-arrays form (LAMMPS-style per-atom
 * arrays). Positions are stored in reduced (cell) coordinates s, with the
 * Cartesian position x = H s; velocities are FLUCTUATING velocities, the
 * total velocity being L x + v (spec 2.8, YADE's homogeneous deformation).
 * Units SI.
 */

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace femxdem::dem
{
  /** Per-particle arrays; all have the same length. */
  struct ParticleArrays
  {
    std::vector<Eigen::Vector3d> reduced_position; ///< s, x = H s [-]
    std::vector<Eigen::Vector3d> position;         ///< x = H s, cached [m]
    std::vector<Eigen::Vector3d> velocity;         ///< fluctuating v [m/s]
    std::vector<Eigen::Vector3d> angular_velocity; ///< omega [rad/s]
    std::vector<Eigen::Vector3d> force;            ///< contact force sum [N]
    std::vector<Eigen::Vector3d> torque;           ///< contact torque sum [N m]
    std::vector<double>          radius;           ///< [m]
    std::vector<double>          mass;             ///< inertial mass [kg]
    std::vector<double>          inertia;          ///< 0.4 m R^2 [kg m^2]

    std::size_t
    size() const
    {
      return radius.size();
    }

    /** Append a particle at rest with reduced position @p s. */
    void
    add(const Eigen::Vector3d &s,
        const double           particle_radius,
        const double           particle_mass)
    {
      reduced_position.push_back(s);
      position.push_back(Eigen::Vector3d::Zero());
      velocity.push_back(Eigen::Vector3d::Zero());
      angular_velocity.push_back(Eigen::Vector3d::Zero());
      force.push_back(Eigen::Vector3d::Zero());
      torque.push_back(Eigen::Vector3d::Zero());
      radius.push_back(particle_radius);
      mass.push_back(particle_mass);
      inertia.push_back(0.4 * particle_mass * particle_radius *
                        particle_radius);
    }

    bool
    operator==(const ParticleArrays &other) const
    {
      return reduced_position == other.reduced_position &&
             position == other.position && velocity == other.velocity &&
             angular_velocity == other.angular_velocity &&
             force == other.force && torque == other.torque &&
             radius == other.radius && mass == other.mass &&
             inertia == other.inertia;
    }
  };
} // namespace femxdem::dem

#endif

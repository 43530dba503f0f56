#include "dem/contact_network.h"

#include "dem/assert.h"
#include "dem/laws/bonded_rolling_twisting.h"

#include <cmath>

namespace femxdem::dem
{
  namespace
  {
    /** Branch vector of pair k (centre of particle 1 to the image of 2) [m]. */
    Eigen::Vector3d
    branch_vector(const RveState &s, const std::size_t k)
    {
      const std::uint32_t i = key_first(s.pairs.keys[k]);
      const std::uint32_t j = key_second(s.pairs.keys[k]);
      return s.particles.position[j] - s.particles.position[i] +
             s.cell.h * s.pairs.image_shift[k];
    }
  } // namespace

  StiffnessMatrix9
  contact_stiffness_tensor(const PeriodicRve &rve)
  {
    const RveState          &s = rve.state();
    const ContactParameters &c = rve.parameters().contact;
    StiffnessMatrix9         C = StiffnessMatrix9::Zero();
    for (std::size_t k = 0; k < s.pairs.size(); ++k)
      {
        if (!s.pair_active[k])
          continue;
        const std::uint32_t   i = key_first(s.pairs.keys[k]);
        const std::uint32_t   j = key_second(s.pairs.keys[k]);
        const Eigen::Vector3d l = branch_vector(s, k);
        const double          d = l.norm();
        DEM_REQUIRE(d > 0,
                    "contact stiffness: coincident centres of pair "
                      << i << ", " << j);
        const Eigen::Vector3d n  = l / d;
        double                kn = 0, kt = 0;
        const double ri = s.particles.radius[i], rj = s.particles.radius[j];
        if (d <= ri + rj)
          {
            const PairStiffness ks = pair_stiffness(c, ri, rj);
            kn += ks.normal;
            kt += ks.shear;
          }
        const std::int32_t b = s.pairs.bond[k];
        if (b != no_bond && s.bonds.intact[b])
          {
            kn += s.bonds.properties[b].normal_stiffness;
            kt += s.bonds.properties[b].shear_stiffness;
          }
        // K_ik = kn n_i n_k + kt (delta_ik - n_i n_k); C_ijkl += K_ik l_j l_l.
        const Eigen::Matrix3d K =
          kt * Eigen::Matrix3d::Identity() + (kn - kt) * n * n.transpose();
        for (int a = 0; a < 3; ++a)
          for (int jj = 0; jj < 3; ++jj)
            for (int kk = 0; kk < 3; ++kk)
              for (int ll = 0; ll < 3; ++ll)
                C(3 * a + jj, 3 * kk + ll) += K(a, kk) * l(jj) * l(ll);
      }
    C /= s.cell.volume();
    // Minor symmetrisation (stress and strain are symmetric).
    StiffnessMatrix9 S;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int e = 0; e < 3; ++e)
          for (int f = 0; f < 3; ++f)
            S(3 * a + b, 3 * e + f) =
              0.25 * (C(3 * a + b, 3 * e + f) + C(3 * b + a, 3 * e + f) +
                      C(3 * a + b, 3 * f + e) + C(3 * b + a, 3 * f + e));
    return S;
  }

  Eigen::Matrix3d
  fabric_tensor(const RveState &s)
  {
    Eigen::Matrix3d phi = Eigen::Matrix3d::Zero();
    std::size_t     n   = 0;
    for (std::size_t k = 0; k < s.pairs.size(); ++k)
      if (s.pair_active[k])
        {
          const Eigen::Vector3d l = branch_vector(s, k).normalized();
          phi += l * l.transpose();
          ++n;
        }
    return n ? Eigen::Matrix3d(phi / double(n)) : phi;
  }

  double
  fabric_anisotropy(const Eigen::Matrix3d &fabric)
  {
    if (fabric.trace() == 0)
      return 0;
    const Eigen::Matrix3d dev =
      fabric - fabric.trace() / 3. * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d a = 7.5 * dev;
    return std::sqrt(1.5 * (a.array() * a.array()).sum());
  }
} // namespace femxdem::dem

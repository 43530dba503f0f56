#include "dem/contact_network.h"

#include "dem/assert.h"
#include "dem/laws/bonded_rolling_twisting.h"
#include "dem/laws/contact_law.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <vector>

namespace femxdem::dem
{
  namespace
  {
    /** Geometry and springs in parallel of active pair k: the particle
     *  interaction if touching (eqs 5-6) plus the intact bond (eqs 11-12). */
    struct ContactSprings
    {
      std::uint32_t   i, j;
      Eigen::Vector3d l, n;            ///< branch [m], normal [-]
      double          d;               ///< |l| [m]
      double          kn = 0, kt = 0;  ///< [N/m]
      double          kr = 0, ktw = 0; ///< [N m/rad]
    };

    ContactSprings
    contact_springs(const RveState          &s,
                    const ContactParameters &c,
                    const std::size_t        k)
    {
      ContactSprings cs;
      cs.i = key_first(s.pairs.keys[k]);
      cs.j = key_second(s.pairs.keys[k]);
      cs.l = s.pair_branch(k);
      cs.d = cs.l.norm();
      DEM_REQUIRE(cs.d > 0,
                  "contact stiffness: coincident centres of pair "
                    << cs.i << ", " << cs.j);
      cs.n            = cs.l / cs.d;
      const double ri = s.particles.radius[cs.i];
      const double rj = s.particles.radius[cs.j];
      if (cs.d <= ri + rj)
        {
          // The tangent at the current overlap (the law's constants as
          // they are for the bonded law's linear springs).
          const PairStiffness ks =
            stiffness_at(c.law, pair_constants(c, ri, rj), ri + rj - cs.d);
          cs.kn += ks.normal;
          cs.kt += ks.shear;
          cs.kr += ks.rolling;
          cs.ktw += ks.twisting;
        }
      const std::int32_t b = s.pairs.bond[k];
      if (b != no_bond && s.bonds.intact[b])
        {
          const BondProperties &bp = s.bonds.properties[b];
          cs.kn += bp.normal_stiffness;
          cs.kt += bp.shear_stiffness;
          cs.kr += bp.rolling_stiffness;
          cs.ktw += bp.twisting_stiffness;
        }
      return cs;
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
        const ContactSprings   cs = contact_springs(s, c, k);
        const Eigen::Vector3d &l = cs.l, &n = cs.n;
        const double           kn = cs.kn, kt = cs.kt;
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
    return minor_symmetrised(C);
  }

  StiffnessMatrix9
  relaxed_contact_stiffness_tensor(const PeriodicRve &rve)
  {
    const RveState          &s = rve.state();
    const ContactParameters &c = rve.parameters().contact;
    const std::size_t        n = s.particles.size();
    // Unknowns: u_i (3 i ..) and theta_i (3 n + 3 i ..), theta scaled by the
    // radius (q = R theta) so that both blocks have the units of length.
    // Only the lower triangle of the symmetric K_qq is assembled (it is all
    // SimplicialLDLT<Lower> reads); the triplet and K_qE buffers are kept per
    // thread and reused by later calls.
    thread_local std::vector<Eigen::Triplet<double>> triplets;
    thread_local Eigen::MatrixXd                     K_qE;
    triplets.clear();
    K_qE.setZero(6 * n, 9);
    StiffnessMatrix9      K_EE  = StiffnessMatrix9::Zero();
    const Eigen::Matrix3d I     = Eigen::Matrix3d::Identity();
    auto                  cross = [](const Eigen::Vector3d &v) {
      Eigen::Matrix3d m;
      m << 0, -v(2), v(1), v(2), 0, -v(0), -v(1), v(0), 0;
      return m;
    };
    for (std::size_t k = 0; k < s.pairs.size(); ++k)
      {
        if (!s.pair_active[k])
          continue;
        const ContactSprings cs = contact_springs(s, c, k);
        if (cs.kn == 0. && cs.kt == 0. && cs.kr == 0. && cs.ktw == 0.)
          continue;
        const std::uint32_t    i = cs.i, j = cs.j;
        const Eigen::Vector3d &l = cs.l, &nv = cs.n;
        const double           d  = cs.d;
        const double           ri = s.particles.radius[i];
        const double           rj = s.particles.radius[j];
        const Eigen::Matrix3d  nn = nv * nv.transpose();
        const Eigen::Matrix3d  Kc = cs.kt * I + (cs.kn - cs.kt) * nn;
        const Eigen::Matrix3d  Kr = cs.kr * I + (cs.ktw - cs.kr) * nn;
        // Contact point levers (spec K4): r_1 = (R_1 - overlap/2) n, r_2 = r_1
        // - l.
        const double          overlap = ri + rj - d;
        const Eigen::Vector3d r1      = (ri - 0.5 * overlap) * nv;
        const Eigen::Vector3d r2      = r1 - l;
        // Delta = sum_b A_b q_b + M E: blocks for u_i, u_j, q_i, q_j.
        const Eigen::Matrix3d A[4]   = {-I, I, cross(r1) / ri, -cross(r2) / rj};
        const Eigen::Index    dof[4] = {Eigen::Index(3 * i),
                                        Eigen::Index(3 * j),
                                        Eigen::Index(3 * (n + i)),
                                        Eigen::Index(3 * (n + j))};
        // Rotation difference theta_j - theta_i = q_j / R_j - q_i / R_i.
        const double                w[4] = {0., 0., -1. / ri, 1. / rj};
        Eigen::Matrix<double, 3, 9> M    = Eigen::Matrix<double, 3, 9>::Zero();
        for (int a = 0; a < 3; ++a)
          for (int bb = 0; bb < 3; ++bb)
            M(a, 3 * a + bb) = l(bb);
        const Eigen::Matrix<double, 3, 9> KcM = Kc * M;
        K_EE += M.transpose() * KcM;
        Eigen::Matrix3d KcA[4];
        for (int q = 0; q < 4; ++q)
          KcA[q] = Kc * A[q];
        for (int p = 0; p < 4; ++p)
          {
            K_qE.middleRows<3>(dof[p]) += A[p].transpose() * KcM;
            for (int q = 0; q < 4; ++q)
              {
                if (dof[q] > dof[p] + 2)
                  continue; // strictly above the diagonal
                const Eigen::Matrix3d block =
                  A[p].transpose() * KcA[q] + w[p] * w[q] * Kr;
                for (int a = 0; a < 3; ++a)
                  for (int bb = 0; bb < 3; ++bb)
                    if (dof[p] + a >= dof[q] + bb && block(a, bb) != 0.)
                      triplets.emplace_back(dof[p] + a,
                                            dof[q] + bb,
                                            block(a, bb));
              }
          }
      }
    // Rigid translations and rattlers are singular: a shift of 1e-10 of the
    // largest diagonal entry fixes them without loading anything else.
    double max_diagonal = 0.;
    {
      thread_local std::vector<double> diagonal;
      diagonal.assign(6 * n, 0.);
      for (const Eigen::Triplet<double> &t : triplets)
        if (t.row() == t.col())
          diagonal[t.row()] += t.value();
      for (const double v : diagonal)
        max_diagonal = std::max(max_diagonal, v);
    }
    DEM_REQUIRE(max_diagonal > 0.,
                "relaxed contact stiffness: the RVE has no active contacts");
    for (Eigen::Index r = 0; r < Eigen::Index(6 * n); ++r)
      triplets.emplace_back(r, r, 1e-10 * max_diagonal);
    thread_local Eigen::SparseMatrix<double> K_qq;
    K_qq.resize(6 * n, 6 * n);
    K_qq.setFromTriplets(triplets.begin(), triplets.end());
    thread_local Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>,
                                       Eigen::Lower>
      solver;
    solver.compute(K_qq);
    DEM_REQUIRE(solver.info() == Eigen::Success,
                "relaxed contact stiffness: factorisation of the network "
                "stiffness failed");
    const Eigen::MatrixXd X = solver.solve(K_qE);
    StiffnessMatrix9      C = K_EE - K_qE.transpose() * X;
    C /= s.cell.volume();
    return minor_symmetrised(C);
  }

  StiffnessMatrix9
  minor_symmetrised(const StiffnessMatrix9 &C)
  {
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
          const Eigen::Vector3d l = s.pair_branch(k).normalized();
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

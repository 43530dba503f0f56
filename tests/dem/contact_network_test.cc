// Contact-network quantities (dem/contact_network.h): the Voigt-bound
// stiffness of a simple cubic lattice (C_xxxx = k_n / a, C_xxyy = 0,
// C_xyxy = k_s / (2a)), bonds adding their springs in parallel, and the
// fabric anisotropy of an isotropic lattice (0) and of a chain (7.5).
#include "dem/contact_network.h"
#include "dem/elastic_probe.h"
#include "dem/laws/bonded_rolling_twisting.h"
#include "dem/sample_generation.h"

#include <Eigen/Eigenvalues>

#include <iostream>

#include <gtest/gtest.h>

using namespace femxdem::dem;

namespace
{
  constexpr double R = 10e-6;

  RveState
  lattice(const int              n,
          const Eigen::Vector3d &spacing,
          const RveParameters   &parameters)
  {
    std::vector<Eigen::Vector3d> x;
    std::vector<double>          r;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          {
            x.emplace_back((i + 0.5) * spacing(0),
                           (j + 0.5) * spacing(1),
                           (k + 0.5) * spacing(2));
            r.push_back(R);
          }
    return make_rve_state(Eigen::Matrix3d(n * spacing.asDiagonal()),
                          x,
                          r,
                          parameters);
  }

  double
  C(const StiffnessMatrix9 &c, int i, int j, int k, int l)
  {
    return c(3 * i + j, 3 * k + l);
  }
} // namespace

TEST(ContactNetwork, SimpleCubicStiffnessMatchesTheLattice)
{
  RveParameters p;
  p.contact.van_der_waals_force = 0.;
  const double a                = 2. * R * (1. - 1e-4);
  PeriodicRve  rve(p, lattice(4, Eigen::Vector3d(a, a, a), p));
  rve.refresh_measurements();
  const PairStiffness    k = pair_stiffness(p.contact, R, R);
  const StiffnessMatrix9 c = contact_stiffness_tensor(rve);
  // The branch length is a; l_x^2 / V per particle = a^2 / a^3.
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(C(c, d, d, d, d), k.normal / a, 1e-12 * k.normal / a);
  EXPECT_NEAR(C(c, 0, 0, 1, 1), 0., 1e-12 * k.normal / a);
  EXPECT_NEAR(C(c, 0, 1, 0, 1), 0.5 * k.shear / a, 1e-12 * k.normal / a);
  EXPECT_NEAR(C(c, 1, 2, 1, 2), 0.5 * k.shear / a, 1e-12 * k.normal / a);
  // Minor and major symmetry.
  EXPECT_EQ(C(c, 0, 1, 0, 1), C(c, 1, 0, 0, 1));
  EXPECT_LT((c - c.transpose()).norm(), 1e-12 * c.norm());
  EXPECT_NEAR(fabric_anisotropy(fabric_tensor(rve.state())), 0., 1e-12);

  // Bonds add k_n^b, k_s^b in parallel.
  ASSERT_EQ(rve.install_bonds(), 3u * 64u);
  const BondProperties  &b  = rve.state().bonds.properties[0];
  const StiffnessMatrix9 cb = contact_stiffness_tensor(rve);
  EXPECT_NEAR(C(cb, 2, 2, 2, 2),
              (k.normal + b.normal_stiffness) / a,
              1e-12 * C(cb, 2, 2, 2, 2));
  EXPECT_NEAR(C(cb, 0, 2, 0, 2),
              0.5 * (k.shear + b.shear_stiffness) / a,
              1e-12 * C(cb, 2, 2, 2, 2));
}

TEST(ContactNetwork, FabricAnisotropyOfAChain)
{
  RveParameters p;
  p.contact.van_der_waals_force = 0.;
  // Touching along z only: Phi = e_z e_z, a_ij = 7.5 dev(Phi), a = 7.5.
  PeriodicRve rve(p,
                  lattice(4,
                          Eigen::Vector3d(3 * R, 3 * R, 2 * R * (1 - 1e-4)),
                          p));
  rve.refresh_measurements();
  const Eigen::Matrix3d phi = fabric_tensor(rve.state());
  EXPECT_NEAR(phi(2, 2), 1., 1e-12);
  EXPECT_NEAR(phi.trace(), 1., 1e-12);
  EXPECT_NEAR(fabric_anisotropy(phi), 7.5, 1e-12);
  const StiffnessMatrix9 c = contact_stiffness_tensor(rve);
  EXPECT_EQ(C(c, 0, 0, 0, 0), 0.);
  EXPECT_GT(C(c, 2, 2, 2, 2), 0.);
}

namespace
{
  /** Isotropic projection of C: K = C_iijj / 9, G = (C_ijij - C_iijj/3)/10. */
  std::pair<double, double>
  isotropic_moduli(const StiffnessMatrix9 &c)
  {
    double iijj = 0., ijij = 0.;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        {
          iijj += C(c, i, i, j, j);
          ijij += C(c, i, j, i, j);
        }
    return {iijj / 9., (ijij - iijj / 3.) / 10.};
  }
} // namespace

TEST(ContactNetwork, RelaxedStiffnessOfSimpleCubicIsAffine)
{
  // By symmetry no particle of a simple cubic lattice moves relative to the
  // affine field (the shear springs of the x and y contacts would need
  // opposite rotations), so the relaxed stiffness equals the affine one.
  RveParameters p;
  p.contact.van_der_waals_force = 0.;
  const double a                = 2. * R * (1. - 1e-4);
  PeriodicRve  rve(p, lattice(4, Eigen::Vector3d(a, a, a), p));
  rve.refresh_measurements();
  rve.install_bonds();
  const StiffnessMatrix9 affine  = contact_stiffness_tensor(rve);
  const StiffnessMatrix9 relaxed = relaxed_contact_stiffness_tensor(rve);
  EXPECT_LT((relaxed - affine).norm(), 1e-8 * affine.norm());
}

TEST(ContactNetwork, RelaxedStiffnessOfARandomPackingIsBetweenProbesAndAffine)
{
  // A 200-sphere bonded sample at 50 kPa: the relaxed stiffness is
  // symmetric and below the affine bound (C_affine - C_relaxed positive
  // semi-definite). Its bulk modulus matches unload-reload probes of the
  // DEM itself (measured: 59.7 vs 62.9 MPa; affine 112 MPa); its shear
  // modulus lies between the probes' (which also slip at the Coulomb limit)
  // and the affine bound (measured: 27.7 MPa, probe 13.2, affine 133).
  RveParameters p;
  GasParameters gas;
  gas.n_particles = 200;
  gas.seed        = 4;
  PeriodicRve rve(p, generate_periodic_gas(gas, p));
  compact_isotropically(rve, 50e3, 1000., 0.01, 1e-3, 300000);
  rve.install_bonds();
  rve.refresh_measurements();
  const StiffnessMatrix9 affine  = contact_stiffness_tensor(rve);
  const StiffnessMatrix9 relaxed = relaxed_contact_stiffness_tensor(rve);
  EXPECT_LT((relaxed - relaxed.transpose()).norm(), 1e-8 * relaxed.norm());
  const Eigen::SelfAdjointEigenSolver<StiffnessMatrix9> gap(
    0.5 * (affine - relaxed + (affine - relaxed).transpose()));
  EXPECT_GT(gap.eigenvalues().minCoeff(), -1e-8 * affine.norm());
  const auto [k_affine, g_affine]   = isotropic_moduli(affine);
  const auto [k_relaxed, g_relaxed] = isotropic_moduli(relaxed);
  const ElasticModuli probe         = probe_elastic_moduli(rve);
  std::cout << "K affine " << k_affine << " relaxed " << k_relaxed << " probe "
            << probe.bulk << " Pa; G affine " << g_affine << " relaxed "
            << g_relaxed << " probe " << probe.shear << " Pa\n";
  EXPECT_NEAR(k_relaxed, probe.bulk, 0.15 * probe.bulk);
  EXPECT_LT(k_relaxed, 0.7 * k_affine);
  EXPECT_GT(g_relaxed, probe.shear);
  EXPECT_LT(g_relaxed, 0.3 * g_affine);
}

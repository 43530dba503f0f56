// Google Benchmark of one contact-law evaluation (kinematics + law) per
// feature set: the cost of a contact without the memory traffic of an RVE.
#include "dem/laws/bonded_rolling_twisting.h"

#include <benchmark/benchmark.h>

using namespace femxdem::dem;

template <bool Bonds, bool Rolling, bool Adhesion>
static void
contact_update(benchmark::State &state)
{
  using Law =
    BondedRollingTwistingLaw<ContactFeatures<Bonds, Rolling, Adhesion>>;
  const ContactParameters p;
  const double            r1 = 9e-6, r2 = 11e-6;
  const PairStiffness     k    = pair_stiffness(p, r1, r2);
  const BondProperties    bond = bond_properties(p, r1, r2, 0.);
  ParticleContactHistory  particle;
  BondHistory             bond_history;
  Eigen::Vector3d         normal = Eigen::Vector3d::UnitX();
  Eigen::Vector3d         branch(r1 + r2 - 1e-9, 1e-7, 0.);
  const Eigen::Vector3d v(1e-4, 2e-4, -1e-4), w1(10., 0., 3.), w2(-5., 4., 0.);
  double                sink = 0.;
  for (auto _ : state)
    {
      const ContactKinematics kin =
        compute_contact_kinematics(branch, v, w1, w2, r1, r2, normal, 1e-12);
      const auto r = Law::compute(p,
                                  k,
                                  kin,
                                  particle,
                                  Bonds ? &bond : nullptr,
                                  bond_history);
      particle     = r.particle_history;
      bond_history = r.bond_history;
      normal       = kin.normal;
      sink += r.force.normal_force;
      benchmark::DoNotOptimize(sink);
    }
}
BENCHMARK_TEMPLATE(contact_update, true, true, true)->Name("contact/full");
BENCHMARK_TEMPLATE(contact_update, false, true, true)->Name("contact/no_bonds");
BENCHMARK_TEMPLATE(contact_update, true, false, true)
  ->Name("contact/no_rolling");
BENCHMARK_TEMPLATE(contact_update, true, true, false)->Name("contact/no_vdw");
BENCHMARK_TEMPLATE(contact_update, false, false, false)->Name("contact/plain");

// Material points: the von Mises return mapping against hand-computed
// numbers, its consistent tangent against finite differences, the
// evaluate/commit contract, and parameter checks.
#include "fem/model_factory.h"
#include "fem/models/linear_elastic.h"
#include "fem/models/von_mises.h"

#include <gtest/gtest.h>

using namespace femxdem::fem;

namespace
{
  VonMisesParameters
  steel_like(const double H)
  {
    VonMisesParameters p;
    p.elastic.youngs_modulus = 200e9;
    p.elastic.poisson_ratio  = 0.3;
    p.yield_stress           = 250e6;
    p.hardening_modulus      = H;
    p.residual_yield_stress  = 100e6;
    return p;
  }
} // namespace

// Pure shear strain eps_xy = gamma/2 = 2e-3 from the virgin state. By hand:
// G = 200e9 / 2.6 = 76.923e9 Pa; s_trial_xy = 2 G eps_xy = 307.69e6 Pa;
// |s_trial| = sqrt(2) * 307.69e6; q_trial = sqrt(3/2) |s| = sqrt(3) * 307.69e6
// = 532.94e6 Pa. With H = 10e9: dgamma = (q_trial - 250e6) / (3G + H)
// = 282.94e6 / 240.77e9 = 1.17514e-3; q = 250e6 + H dgamma = 261.75e6 Pa;
// sigma_xy = q / sqrt(3) = 151.12e6 Pa; eps^p_xy = dgamma sqrt(3/2) / sqrt(2)
// = dgamma * sqrt(3)/2 = 1.01771e-3.
TEST(VonMises, ReturnMappingMatchesHandComputation)
{
  const auto            p = steel_like(10e9);
  SymmetricTensor<2, 3> eps;
  eps[0][1] = 2e-3;
  VonMisesState old, updated;
  const auto    r      = von_mises_return_mapping(p, eps, old, updated);
  const double  G      = 200e9 / 2.6;
  const double  q_tr   = std::sqrt(3.0) * 2.0 * G * 2e-3;
  const double  dgamma = (q_tr - 250e6) / (3 * G + 10e9);
  EXPECT_NEAR(q_tr, 532.938e6, 1e3);
  EXPECT_NEAR(dgamma, 1.17514e-3, 1e-8);
  EXPECT_NEAR(r.stress[0][1], (250e6 + 10e9 * dgamma) / std::sqrt(3.0), 1.0);
  EXPECT_NEAR(r.stress[0][1], 151.12e6, 0.01e6);
  EXPECT_NEAR(updated.equivalent_plastic_strain, dgamma, 1e-15);
  EXPECT_NEAR(updated.plastic_strain[0][1],
              dgamma * std::sqrt(3.0) / 2.0,
              1e-15);
  EXPECT_NEAR(trace(r.stress), 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(old.equivalent_plastic_strain, 0.0); // old state untouched
  // On the yield surface after the return.
  EXPECT_NEAR(std::sqrt(1.5) * deviator(r.stress).norm(),
              250e6 + 10e9 * dgamma,
              1.0);
}

TEST(VonMises, ElasticBelowYieldAndSofteningFloor)
{
  const auto            p = steel_like(-20e9);
  SymmetricTensor<2, 3> eps;
  eps[0][1] = 5e-4; // q_trial = 133e6 < 250e6
  VonMisesState old, updated;
  auto          r = von_mises_return_mapping(p, eps, old, updated);
  EXPECT_NEAR(r.stress[0][1], 2 * (200e9 / 2.6) * 5e-4, 1.0);
  EXPECT_DOUBLE_EQ(updated.equivalent_plastic_strain, 0.0);
  // Large shear: softening would go below the residual 100e6 -> plateau.
  eps[0][1] = 2e-2;
  r         = von_mises_return_mapping(p, eps, old, updated);
  EXPECT_NEAR(std::sqrt(1.5) * deviator(r.stress).norm(), 100e6, 1.0);
  EXPECT_GT(updated.equivalent_plastic_strain, (250e6 - 100e6) / 20e9);
}

// d sigma / d eps by central differences equals the consistent tangent.
TEST(VonMises, ConsistentTangentEqualsFiniteDifferences)
{
  for (const double H : {10e9, 0.0, -20e9})
    {
      const auto            p = steel_like(H);
      SymmetricTensor<2, 3> eps;
      eps[0][0] = -3e-3;
      eps[1][1] = 1e-3;
      eps[0][2] = 1.5e-3;
      eps[1][2] = -0.5e-3;
      VonMisesState old, updated;
      old.plastic_strain[0][0]      = -4e-4;
      old.plastic_strain[1][1]      = 2e-4;
      old.plastic_strain[2][2]      = 2e-4;
      old.equivalent_plastic_strain = 4e-4;
      const auto   r = von_mises_return_mapping(p, eps, old, updated);
      const double h = 1e-9;
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int l = k; l < 3; ++l)
          {
            SymmetricTensor<2, 3> de;
            de[k][l] = h; // symmetric: sets both (k,l) and (l,k)
            VonMisesState tmp;
            const auto    plus =
              von_mises_return_mapping(p, eps + de, old, tmp).stress;
            const auto minus =
              von_mises_return_mapping(p, eps - de, old, tmp).stress;
            const SymmetricTensor<2, 3> fd        = (plus - minus) / (2 * h);
            const SymmetricTensor<2, 3> predicted = r.tangent * de / h;
            EXPECT_LT((fd - predicted).norm(), 1e-5 * r.tangent.norm())
              << "H = " << H << ", component " << k << l;
          }
    }
}

TEST(VonMises, EvaluateNeverTouchesCommittedState)
{
  VonMisesModel model(steel_like(10e9));
  auto          point = model.create_material_point(PointInfo());
  Tensor<2, 3>  grad_u;
  grad_u[0][1]     = 4e-3;
  const auto first = point->evaluate(grad_u, 1.0);
  // A different trial, then the first again: same answer (nothing committed).
  Tensor<2, 3> other;
  other[0][0] = -1e-2;
  point->evaluate(other, 1.0);
  const auto again = point->evaluate(grad_u, 1.0);
  EXPECT_EQ((first.stress - again.stress).norm(), 0.0);
  std::vector<double> state;
  point->get_state_variables(state);
  EXPECT_EQ(state[0], 0.0);
  point->commit();
  point->get_state_variables(state);
  EXPECT_GT(state[0], 0.0);
  // Unloading to zero strain from the committed plastic state: residual stress.
  const auto unloaded = point->evaluate(Tensor<2, 3>(), 1.0);
  EXPECT_LT(unloaded.stress[0][1], 0.0);
  // save/load round trip
  std::vector<char> bytes;
  point->save(bytes);
  auto copy = model.create_material_point(PointInfo());
  copy->load(bytes);
  EXPECT_EQ((copy->evaluate(grad_u, 1.0).stress -
             point->evaluate(grad_u, 1.0).stress)
              .norm(),
            0.0);
}

TEST(LinearElastic, HookesLaw)
{
  ElasticParameters p;
  p.youngs_modulus = 1e8;
  p.poisson_ratio  = 0.25;
  LinearElasticModel model(p);
  auto               point = model.create_material_point(PointInfo());
  Tensor<2, 3>       grad_u;
  grad_u[2][2]   = -1e-3;
  const auto   r = point->evaluate(grad_u, 1.0);
  const double l = 1e8 * 0.25 / (1.25 * 0.5), mu = 1e8 / 2.5;
  EXPECT_NEAR(r.stress[2][2], -(l + 2 * mu) * 1e-3, 1e-6);
  EXPECT_NEAR(r.stress[0][0], -l * 1e-3, 1e-6);
  // Rotation (skew part of grad_u) gives no stress.
  Tensor<2, 3> w;
  w[0][1] = 1e-3;
  w[1][0] = -1e-3;
  EXPECT_LT(point->evaluate(w, 1.0).stress.norm(), 1e-9);
}

TEST(ModelRegistry, ParametersAndStrainIncrementGuard)
{
  ModelRegistry registry;
  register_builtin_models(registry);
  ParameterHandler prm;
  registry.declare_parameters(prm);
  prm.parse_input_from_string("subsection Material 1\n set Model = von Mises\n"
                              " set Maximum strain increment = 1e-3\nend\n");
  const auto elastic = registry.create(prm, 0, ModelContext());
  const auto guarded = registry.create(prm, 1, ModelContext());
  EXPECT_TRUE(elastic->state_variable_names().empty());
  EXPECT_EQ(guarded->state_variable_names().size(), 2u);
  auto         point = guarded->create_material_point(PointInfo());
  Tensor<2, 3> small, large;
  small[0][0] = 9e-4;
  large[0][0] = 1.1e-3;
  EXPECT_TRUE(point->evaluate(small, 1).converged);
  const auto refused = point->evaluate(large, 1);
  EXPECT_FALSE(refused.converged);
  EXPECT_NE(refused.message.find("Maximum strain increment"),
            std::string::npos);
  point->evaluate(small, 1);
  point->commit();
  EXPECT_TRUE(
    point->evaluate(large, 1).converged); // increment from the committed state

  // Inadmissible parameters are refused with the key named.
  prm.parse_input_from_string(
    "subsection Material 2\n set Model = von Mises\n"
    " subsection von Mises\n  set Hardening modulus = -1e12\n end\nend\n");
  try
    {
      registry.create(prm, 2, ModelContext());
      FAIL() << "accepted 3G + H < 0";
    }
  catch (const std::exception &e)
    {
      EXPECT_NE(std::string(e.what()).find("Hardening modulus"),
                std::string::npos);
    }
}

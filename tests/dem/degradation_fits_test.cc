// Eqs. 26-29: formulas and fits that recover known parameters.
#include "dem/degradation_fits.h"
#include "dem/sample_generation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace femxdem::dem;

TEST(DegradationFits, EnvelopeAndBsigmaFormulas)
{
  const StrengthEnvelope e{1.2, 20e3, 800e3, 2.};
  // Below p_c - p_t the hump: eta_f = M (p+p_t)/p sqrt(p_c/(p+p_t) - 1).
  const double p = 100e3;
  EXPECT_NEAR(e.failure_stress_ratio(p),
              1.2 * 120e3 / 100e3 * std::sqrt(800e3 / 120e3 - 1.),
              1e-12);
  // Large p: the critical-state ratio M.
  EXPECT_DOUBLE_EQ(e.failure_stress_ratio(2e6), 1.2);
  // Eq. 26: B_sigma = B_0 on the envelope, 2 B_0 at eta = 0.
  EXPECT_DOUBLE_EQ(stress_path_independent_degradation(0.3, 1.5, 1.5), 0.3);
  EXPECT_DOUBLE_EQ(stress_path_independent_degradation(0.3, 0., 1.5), 0.6);
}

TEST(DegradationFits, BsigmaAtAStateIsUndefinedWithoutCompression)
{
  const StrengthEnvelope e{1.2, 20e3, 800e3, 2.};
  const double           p = 100e3, q = 150e3;
  // Defined: the formula with eta = q/p and eta_f(p).
  EXPECT_DOUBLE_EQ(
    stress_path_independent_degradation(0.4, p, q, e),
    stress_path_independent_degradation(0.4, q / p, e.failure_stress_ratio(p)));
  // Round-off around the ends of [0, 1] is admitted...
  EXPECT_FALSE(std::isnan(stress_path_independent_degradation(-1e-5, p, q, e)));
  EXPECT_FALSE(std::isnan(stress_path_independent_degradation(1.005, p, q, e)));
  // ...but not p <= 0 or bonds in net tension (B_0 > 1): NaN, no throw.
  EXPECT_TRUE(std::isnan(stress_path_independent_degradation(0.4, 0., q, e)));
  EXPECT_TRUE(std::isnan(stress_path_independent_degradation(0.4, -2e3, q, e)));
  EXPECT_TRUE(
    std::isnan(stress_path_independent_degradation(17.9, 2.4e3, q, e)));
  EXPECT_TRUE(std::isnan(stress_path_independent_degradation(-0.5, p, q, e)));
  EXPECT_TRUE(std::isnan(stress_path_independent_degradation(NAN, p, q, e)));
}

TEST(DegradationFits, EvolutionLawFitsRecoverParameters)
{
  std::vector<double> eps, b_exp, b_hyp;
  RandomStream        noise(3);
  for (int k = 1; k <= 40; ++k)
    {
      const double e = 0.002 * k;
      eps.push_back(e);
      b_exp.push_back(exponential_degradation(e, 35., 0.8));
      b_hyp.push_back(hyperbolic_degradation(e, 0.01, 0.9));
    }
  const FitResult fe = fit_exponential_degradation(eps, b_exp);
  ASSERT_TRUE(fe.converged);
  EXPECT_NEAR(fe.parameters[0], 35., 1e-6 * 35.);
  EXPECT_NEAR(fe.parameters[1], 0.8, 1e-6);
  EXPECT_GT(fe.r_squared, 1. - 1e-12);
  const FitResult fh = fit_hyperbolic_degradation(eps, b_hyp);
  ASSERT_TRUE(fh.converged);
  EXPECT_NEAR(fh.parameters[0], 0.01, 1e-8);
  EXPECT_NEAR(fh.parameters[1], 0.9, 1e-6);

  // With 2 % noise the parameters come back within a few per cent.
  std::vector<double> noisy = b_exp;
  for (double &b : noisy)
    b *= 1. + 0.02 * (2. * noise.uniform() - 1.);
  const FitResult fn = fit_exponential_degradation(eps, noisy);
  EXPECT_NEAR(fn.parameters[0], 35., 0.1 * 35.);
  EXPECT_NEAR(fn.parameters[1], 0.8, 0.05);
  EXPECT_GT(fn.r_squared, 0.98);
  EXPECT_EQ(fn.residuals.size(), eps.size());
}

TEST(DegradationFits, EnvelopeFitRecoversParameters)
{
  const StrengthEnvelope truth{1.1, 15e3, 600e3, 1.8};
  std::vector<double>    p, q;
  for (const double pk : {20e3, 40e3, 60e3, 90e3, 130e3, 180e3, 250e3, 330e3})
    {
      p.push_back(pk);
      q.push_back(truth.failure_stress_ratio(pk) * pk);
    }
  const FitResult f = fit_strength_envelope(p, q, {1.0, 10e3, 500e3, 1.5});
  ASSERT_TRUE(f.converged);
  EXPECT_NEAR(f.parameters[0], 1.1, 1e-4);
  EXPECT_NEAR(f.parameters[1], 15e3, 15.);
  EXPECT_NEAR(f.parameters[2], 600e3, 600.);
  EXPECT_NEAR(f.parameters[3], 1.8, 1e-3);
  EXPECT_GT(f.r_squared, 1. - 1e-10);
}

TEST(DegradationFits, SpreadAcrossPathsAtEqualPlasticStrain)
{
  // Two identical paths: no spread; shifted by 0.1: spread 0.05 (std of
  // two values 0.1 apart).
  DegradationPath a, b, c;
  for (int k = 0; k <= 100; ++k)
    {
      const double e = 0.001 * k;
      a.plastic_strain.push_back(e);
      a.degradation.push_back(exponential_degradation(e, 30., 1.));
      c.plastic_strain.push_back(e);
      c.degradation.push_back(exponential_degradation(e, 30., 1.) + 0.1);
    }
  b = a;
  EXPECT_NEAR(degradation_spread({a, b}), 0., 1e-15);
  EXPECT_NEAR(degradation_spread({a, c}), 0.05, 1e-12);
  EXPECT_EQ(degradation_spread({a}), 0.);
}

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

// Eqs. 29 and 28 checked independently of the product's own formulas: values at
// hand-computed points, and a fit of data written out here from the paper's
// form B = eps / (h_a + h_b eps) (a wrong hyperbolic_degradation would
// still recover its own parameters from its own data), noisy data against
// the closed-form least squares of the linearised 1/B = h_a / eps + h_b.
TEST(DegradationFits, EvolutionLawsAgainstTheirClosedForms)
{
  // 0.01 / (0.01 + 0.9 * 0.01) = 0.01 / 0.019; 0.05 / (0.01 + 0.045).
  EXPECT_DOUBLE_EQ(hyperbolic_degradation(0.01, 0.01, 0.9), 0.01 / 0.019);
  EXPECT_NEAR(hyperbolic_degradation(0.05, 0.01, 0.9),
              0.9090909090909090,
              1e-15);
  EXPECT_DOUBLE_EQ(hyperbolic_degradation(0., 0.01, 0.9), 0.);
  // Eq. 28 likewise: 1 - exp(-35 * 0.01^0.8) with 0.01^0.8 = 0.025118864...
  EXPECT_NEAR(exponential_degradation(0.01, 35., 0.8),
              1. - std::exp(-35. * 0.0251188643150958),
              1e-14);
  {
    std::vector<double> e28, b28;
    for (int k = 1; k <= 30; ++k)
      {
        e28.push_back(0.003 * k);
        b28.push_back(1. - std::exp(-20. * std::pow(0.003 * k, 0.7)));
      }
    const FitResult f28 = fit_exponential_degradation(e28, b28);
    ASSERT_TRUE(f28.converged);
    EXPECT_NEAR(f28.parameters[0], 20., 1e-6 * 20.);
    EXPECT_NEAR(f28.parameters[1], 0.7, 1e-6);
  }

  const double        h_a = 0.004, h_b = 1.1;
  std::vector<double> eps, b, noisy;
  RandomStream        noise(5);
  for (int k = 1; k <= 30; ++k)
    {
      const double e = 0.003 * k;
      eps.push_back(e);
      b.push_back(e / (h_a + h_b * e));
      noisy.push_back(b.back() * (1. + 0.01 * (2. * noise.uniform() - 1.)));
    }
  const FitResult f = fit_hyperbolic_degradation(eps, b);
  ASSERT_TRUE(f.converged);
  EXPECT_NEAR(f.parameters[0], h_a, 1e-9);
  EXPECT_NEAR(f.parameters[1], h_b, 1e-7);

  // Linearised least squares: x = 1/eps, y = 1/B, y = h_a x + h_b.
  double       sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(eps.size());
  for (std::size_t i = 0; i < eps.size(); ++i)
    {
      const double x = 1. / eps[i], y = 1. / noisy[i];
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
  const double    a_lin = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double    b_lin = (sy - a_lin * sx) / n;
  const FitResult fn    = fit_hyperbolic_degradation(eps, noisy);
  ASSERT_TRUE(fn.converged);
  // Both estimators of 1 % noise land near the truth and near each other.
  EXPECT_NEAR(fn.parameters[0], h_a, 0.1 * h_a);
  EXPECT_NEAR(fn.parameters[1], h_b, 0.03 * h_b);
  EXPECT_NEAR(fn.parameters[0], a_lin, 0.1 * h_a);
  EXPECT_NEAR(fn.parameters[1], b_lin, 0.03 * h_b);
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

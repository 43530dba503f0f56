#ifndef femxdem_dem_degradation_fits_h
#define femxdem_dem_degradation_fits_h

/**
 * @file
 * The paper's degradation analysis (He, Li & Rui 2024, section 3.3):
 *  - strength envelope, eq. 27:
 *    eta_f(p) = max( M ((p + p_t)/p) (p_c/(p + p_t) - 1)^{1/n}, M );
 *  - stress-path-independent degradation variable, eq. 26:
 *    B_sigma = 2 B_0 / (1 + (eta/eta_f)^2), eta = q/p;
 *  - evolution laws of B_sigma with the equivalent plastic strain, eq. 28
 *    B = 1 - exp(-c_a eps^{c_b}) and eq. 29 B = eps/(h_a + h_b eps);
 * with least-squares fits (Eigen's Levenberg-Marquardt, positive parameters
 * through a log parametrisation) returning parameters, R^2 and residuals.
 * Stresses here are soil-mechanics (compression positive) [Pa].
 */

#include <Eigen/Core>

#include <vector>

namespace femxdem::dem
{
  /** Eq. 27 with parameters M [-], p_t [Pa], p_c [Pa], n [-]. */
  struct StrengthEnvelope
  {
    double M = 1., p_t = 0., p_c = 1., n = 1.;

    /** eta_f(p) for p > 0. */
    double
    failure_stress_ratio(const double p) const;
  };

  /** Eq. 26: B_sigma from B_0 and the stress ratio eta = q/p. */
  double
  stress_path_independent_degradation(const double b0,
                                      const double eta,
                                      const double eta_f);

  /**
   * Eq. 26 at a measured state: B_sigma from B_0 (eq. 25) and p, q [Pa] with
   * eta_f(p) of @p envelope. B_0 = tr sigma^(unbonded) / tr sigma is a
   * degradation measure only where the whole and the unbonded stress are
   * compressive on average, i.e. p > 0 and 0 <= B_0 <= 1 (AMBIG-7; a slack
   * of b0_slack = 0.01 admits round-off and the small tension of adhesive
   * unbonded contacts). Elsewhere -- p near zero or tensile, or bonds in net
   * tension, e.g. next to the dead zones of rough platens -- B_sigma is
   * undefined and this returns NaN, which the outputs treat as "no value".
   */
  double
  stress_path_independent_degradation(const double            b0,
                                      const double            p,
                                      const double            q,
                                      const StrengthEnvelope &envelope);

  /** Slack of the 0 <= B_0 <= 1 range above [-]. */
  inline constexpr double b0_slack = 0.01;

  /** Result of a least-squares fit. */
  struct FitResult
  {
    std::vector<double> parameters;
    std::vector<double> residuals; ///< model - data, per point
    double              r_squared = 0.;
    bool                converged = false;
  };

  /**
   * Fit eq. 27 to peak states (p_k, q_k) of conventional triaxial tests:
   * q_k = eta_f(p_k) p_k. parameters = {M, p_t, p_c, n}; @p initial guess,
   * and 27 more starts around it (p_t = 0.01 / 0.1 / 0.5, p_c = 1.5 / 3 / 10
   * times the largest p_k, n = 1 / 2 / 4): the best admissible fit
   * (M > 0, 0 <= p_t < p_c, n > 0) by R^2 is returned, else the best.
   */
  FitResult
  fit_strength_envelope(const std::vector<double> &p,
                        const std::vector<double> &q,
                        const StrengthEnvelope    &initial);

  /** Eq. 28 fitted to (eps_k, B_k): parameters = {c_a, c_b}. */
  FitResult
  fit_exponential_degradation(const std::vector<double> &plastic_strain,
                              const std::vector<double> &degradation);

  /** Eq. 29 fitted to (eps_k, B_k): parameters = {h_a, h_b}. */
  FitResult
  fit_hyperbolic_degradation(const std::vector<double> &plastic_strain,
                             const std::vector<double> &degradation);

  /** A degradation history of one loading path: (eps_d^p, B) pairs. */
  struct DegradationPath
  {
    std::vector<double> plastic_strain;
    std::vector<double> degradation;
  };

  /**
   * Spread across paths of a degradation variable at equal eps_d^p (the
   * paper's claim that B_sigma is nearly path independent while B_0 is
   * not): @p n_bins equal bins of eps_d^p up to the largest strain of all
   * paths; in each bin where at least two paths have points, the standard
   * deviation across those paths of their bin means. Returns the mean of
   * those deviations (0 if no bin has two paths).
   */
  double
  degradation_spread(const std::vector<DegradationPath> &paths,
                     const unsigned int                  n_bins = 10);

  /** Eq. 28 evaluated. */
  double
  exponential_degradation(const double plastic_strain,
                          const double c_a,
                          const double c_b);

  /** Eq. 29 evaluated. */
  double
  hyperbolic_degradation(const double plastic_strain,
                         const double h_a,
                         const double h_b);
} // namespace femxdem::dem

#endif

#include "dem/degradation_fits.h"

#include "dem/assert.h"

#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace femxdem::dem
{
  double
  StrengthEnvelope::failure_stress_ratio(const double p) const
  {
    DEM_REQUIRE(p > 0., "eq. 27 needs p > 0, got " << p);
    const double base = p_c / (p + p_t) - 1.;
    if (!(base > 0.))
      return M;
    return std::max(M * (p + p_t) / p * std::pow(base, 1. / n), M);
  }

  double
  stress_path_independent_degradation(const double b0,
                                      const double eta,
                                      const double eta_f)
  {
    DEM_REQUIRE(eta_f > 0., "eq. 26 needs eta_f > 0, got " << eta_f);
    const double r = eta / eta_f;
    return 2. * b0 / (1. + r * r);
  }

  double
  stress_path_independent_degradation(const double            b0,
                                      const double            p,
                                      const double            q,
                                      const StrengthEnvelope &envelope)
  {
    if (!(p > 0.) || !(b0 >= -b0_slack && b0 <= 1. + b0_slack))
      return std::numeric_limits<double>::quiet_NaN();
    return stress_path_independent_degradation(b0,
                                               q / p,
                                               envelope.failure_stress_ratio(
                                                 p));
  }

  double
  exponential_degradation(const double plastic_strain,
                          const double c_a,
                          const double c_b)
  {
    return 1. - std::exp(-c_a * std::pow(std::max(plastic_strain, 0.), c_b));
  }

  double
  hyperbolic_degradation(const double plastic_strain,
                         const double h_a,
                         const double h_b)
  {
    return plastic_strain / (h_a + h_b * plastic_strain);
  }

  double
  degradation_spread(const std::vector<DegradationPath> &paths,
                     const unsigned int                  n_bins)
  {
    DEM_REQUIRE(n_bins >= 1, "degradation spread needs at least one bin");
    double upper = 0.;
    for (const DegradationPath &path : paths)
      {
        DEM_REQUIRE(path.plastic_strain.size() == path.degradation.size(),
                    "degradation path with "
                      << path.plastic_strain.size() << " strains but "
                      << path.degradation.size() << " values");
        double largest = 0.;
        for (const double e : path.plastic_strain)
          largest = std::max(largest, e);
        upper = std::max(upper, largest);
      }
    if (paths.size() < 2 || !(upper > 0.))
      return 0.;
    double       sum    = 0.;
    unsigned int n_used = 0;
    for (unsigned int b = 0; b < n_bins; ++b)
      {
        const double lo = upper * b / n_bins, hi = upper * (b + 1) / n_bins;
        std::vector<double> means;
        for (const DegradationPath &path : paths)
          {
            double      total = 0.;
            std::size_t count = 0;
            for (std::size_t k = 0; k < path.degradation.size(); ++k)
              if (path.plastic_strain[k] >= lo && path.plastic_strain[k] <= hi)
                {
                  total += path.degradation[k];
                  ++count;
                }
            if (count > 0)
              means.push_back(total / count);
          }
        if (means.size() < 2)
          continue;
        double mean = 0.;
        for (const double m : means)
          mean += m;
        mean /= means.size();
        double variance = 0.;
        for (const double m : means)
          variance += (m - mean) * (m - mean);
        sum += std::sqrt(variance / means.size());
        ++n_used;
      }
    return n_used > 0 ? sum / n_used : 0.;
  }

  namespace
  {
    using Model = std::function<double(const Eigen::VectorXd &, double)>;

    /** Residual functor of Eigen's Levenberg-Marquardt (log parameters). */
    struct Residuals
    {
      using Scalar       = double;
      using InputType    = Eigen::VectorXd;
      using ValueType    = Eigen::VectorXd;
      using JacobianType = Eigen::MatrixXd;
      enum
      {
        InputsAtCompileTime = Eigen::Dynamic,
        ValuesAtCompileTime = Eigen::Dynamic
      };

      const std::vector<double> *x, *y;
      const Model               *model;
      int                        n_parameters;

      int
      inputs() const
      {
        return n_parameters;
      }
      int
      values() const
      {
        return static_cast<int>(x->size());
      }
      int
      operator()(const Eigen::VectorXd &log_parameters,
                 Eigen::VectorXd       &residual) const
      {
        const Eigen::VectorXd parameters = log_parameters.array().exp();
        for (std::size_t k = 0; k < x->size(); ++k)
          {
            const double value = (*model)(parameters, (*x)[k]);
            residual[k]        = std::isfinite(value) ? value - (*y)[k] : 1e10;
          }
        return 0;
      }
    };

    FitResult
    fit(const std::vector<double> &x,
        const std::vector<double> &y,
        const Model               &model,
        const std::vector<double> &initial)
    {
      DEM_REQUIRE(x.size() == y.size(),
                  "fit: " << x.size() << " abscissae but " << y.size()
                          << " values");
      DEM_REQUIRE(x.size() >= initial.size(),
                  "fit: " << x.size() << " points for " << initial.size()
                          << " parameters");
      for (const double v : initial)
        DEM_REQUIRE(v > 0., "fit: initial parameters must be positive");
      Residuals functor{&x, &y, &model, static_cast<int>(initial.size())};
      Eigen::NumericalDiff<Residuals> numerical(functor);
      Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Residuals>> solver(
        numerical);
      solver.parameters.maxfev = 20000;
      solver.parameters.xtol   = 1e-14;
      solver.parameters.ftol   = 1e-14;
      Eigen::VectorXd z(initial.size());
      for (std::size_t i = 0; i < initial.size(); ++i)
        z[i] = std::log(initial[i]);
      const auto status = solver.minimize(z);

      FitResult result;
      result.converged =
        status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
        status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
        status ==
          Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
        status == Eigen::LevenbergMarquardtSpace::XtolTooSmall ||
        status == Eigen::LevenbergMarquardtSpace::FtolTooSmall;
      const Eigen::VectorXd parameters = z.array().exp();
      result.parameters.assign(parameters.data(),
                               parameters.data() + parameters.size());
      double mean = 0.;
      for (const double v : y)
        mean += v;
      mean /= y.size();
      double ss_res = 0., ss_tot = 0.;
      for (std::size_t k = 0; k < x.size(); ++k)
        {
          const double r = model(parameters, x[k]) - y[k];
          result.residuals.push_back(r);
          ss_res += r * r;
          ss_tot += (y[k] - mean) * (y[k] - mean);
        }
      result.r_squared = ss_tot > 0. ? 1. - ss_res / ss_tot : 1.;
      return result;
    }
  } // namespace

  FitResult
  fit_strength_envelope(const std::vector<double> &p,
                        const std::vector<double> &q,
                        const StrengthEnvelope    &initial)
  {
    const Model model = [](const Eigen::VectorXd &a, const double pk) {
      const StrengthEnvelope e{a[0], a[1], a[2], a[3]};
      return e.failure_stress_ratio(pk) * pk;
    };
    // Eq. 27 has four parameters and a campaign four or five peaks: the
    // least-squares surface has many local minima, and one start often ends
    // in a useless one (p_t above p_c, or M near 0). Several starts around
    // the given one; the best admissible result (M > 0, 0 <= p_t < p_c,
    // n > 0) is kept, else the best of all.
    double p_max = 0.;
    for (const double pk : p)
      p_max = std::max(p_max, pk);
    std::vector<std::vector<double>> starts{
      {initial.M, initial.p_t, initial.p_c, initial.n}};
    for (const double t : {0.01, 0.1, 0.5})
      for (const double c : {1.5, 3., 10.})
        for (const double n : {1., 2., 4.})
          starts.push_back({initial.M, t * p_max, c * p_max, n});
    FitResult best, best_admissible;
    bool      have_best = false, have_admissible = false;
    for (const auto &start : starts)
      {
        FitResult r;
        try
          {
            r = fit(p, q, model, start);
          }
        catch (const Error &)
          {
            continue; // a start the model cannot evaluate
          }
        if (!std::isfinite(r.r_squared))
          continue;
        const std::vector<double> &a = r.parameters;
        const bool                 admissible =
          r.converged && a[0] > 0. && a[1] >= 0. && a[2] > a[1] && a[3] > 0.;
        if (!have_best || r.r_squared > best.r_squared)
          best = r, have_best = true;
        if (admissible &&
            (!have_admissible || r.r_squared > best_admissible.r_squared))
          best_admissible = r, have_admissible = true;
      }
    DEM_REQUIRE(have_best, "eq. 27 could not be fitted from any start");
    return have_admissible ? best_admissible : best;
  }

  FitResult
  fit_exponential_degradation(const std::vector<double> &plastic_strain,
                              const std::vector<double> &degradation)
  {
    const Model model = [](const Eigen::VectorXd &a, const double e) {
      return exponential_degradation(e, a[0], a[1]);
    };
    return fit(plastic_strain, degradation, model, {10., 1.});
  }

  FitResult
  fit_hyperbolic_degradation(const std::vector<double> &plastic_strain,
                             const std::vector<double> &degradation)
  {
    const Model model = [](const Eigen::VectorXd &a, const double e) {
      return hyperbolic_degradation(e, a[0], a[1]);
    };
    return fit(plastic_strain, degradation, model, {0.01, 1.});
  }
} // namespace femxdem::dem

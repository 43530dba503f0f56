// femxdem-rve-analyze: the paper's degradation analysis (section 3.3) over a
// campaign of femxdem-rve series files.
//
//   femxdem-rve-analyze --output DIR --ctt a.tsv b.tsv ... [--paths c.tsv ...]
//
// 1. strength envelope eq. 27 (M, p_t, p_c, n) fitted to the peak (p, q) of
//    each conventional triaxial series (--ctt, at least 4);
// 2. B_sigma = 2 B_0 / (1 + (eta/eta_f)^2) (eq. 26) for every row of every
//    series (CTT and --paths), written to DIR/<name>_bsigma.tsv;
// 3. eq. 28 and eq. 29 fitted to (eps_d^p, B_sigma) of all series together;
// 4. the spread across series of B_0 and of B_sigma at equal eps_d^p;
// 5. with --predict: eq. 28 fitted to the CTT and --paths series only (as
//    the paper recommends: 1D + CTT), then evaluated on the --predict series
//    (e.g. CSR 1.0, CSR 0.4, TTT): the RMS error of that prediction for
//    B_sigma, and the same with B_0 in place of B_sigma (eq. 28 fitted to
//    B_0 of the same series), the test of the collapse claim
//    (docs/paper_reproduction.md).
// --b0-column NAME reads B_0 from another column (B_0_axial: the
// sensitivity check of eq. 25's trace definition).
// --loading-rows: fits, spreads and predictions use, of a series with a stage
// column,
// the rows of its last stage when it has at most two stages (the shearing of
// a CTT or TTT, not its consolidation), else its stage ends (the equilibrium
// states of an incremental compression, not its servo transients); the
// initial row (stage 0) is not a stage.
// DIR/analysis.txt holds one 'key = value' line per result.
#include "apps/command_line.h"
#include "dem/degradation_fits.h"
#include "dem/io/write_atomically.h"
#include "fem/tsv_series.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dem = femxdem::dem;

namespace
{
  struct Series
  {
    std::string                                name;
    std::map<std::string, std::vector<double>> columns;
    std::size_t                                rows = 0;

    const std::vector<double> &
    column(const std::string &key) const
    {
      const auto it = columns.find(key);
      if (it == columns.end())
        throw std::runtime_error("series '" + name + "' has no column '" + key +
                                 "' (written by an older femxdem-rve?)");
      return it->second;
    }
  };

  Series
  read_series(const std::string &file)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error("cannot open series '" + file + "'");
    Series s;
    s.name = file;
    // The header row "name (unit)<TAB>..." (fem/tsv_series.h), or, in a
    // series written before it, comment lines "# N: name (unit)".
    std::vector<std::string> names;
    std::string              line;
    std::size_t              line_number = 0;
    // A column's name: its heading without the unit ("p (Pa)", "p[Pa]",
    // "p(Pa)" -> "p"), as scripts/series_io.py's column_name.
    const auto name_of = [](const std::string &heading) {
      std::istringstream words(heading);
      std::string        name;
      words >> name;
      return name.substr(0, name.find_first_of("[("));
    };
    while (std::getline(in, line))
      {
        ++line_number;
        if (line.empty())
          continue;
        if (line[0] == '#')
          {
            const std::size_t colon = line.find(':');
            if (line.size() > 2 && std::isdigit(line[2]) &&
                colon != std::string::npos)
              {
                names.push_back(name_of(line.substr(colon + 1)));
                s.columns[names.back()];
              }
            continue;
          }
        // The header row: before the first row, starting with a name.
        if (s.rows == 0 && std::isalpha(static_cast<unsigned char>(line[0])) &&
            line.compare(0, 3, "nan") != 0 && line.compare(0, 3, "inf") != 0)
          {
            names.clear();
            s.columns.clear();
            std::istringstream cells(line);
            for (std::string cell; std::getline(cells, cell, '\t');)
              {
                names.push_back(name_of(cell));
                s.columns[names.back()];
              }
            continue;
          }
        std::istringstream words(line);
        for (const std::string &name : names)
          {
            double v;
            if (!(words >> v))
              throw std::runtime_error(
                "series '" + file + "', line " + std::to_string(line_number) +
                ": expected " + std::to_string(names.size()) + " numbers");
            s.columns[name].push_back(v);
          }
        ++s.rows;
      }
    if (s.rows == 0)
      throw std::runtime_error("series '" + file + "' has no rows");
    return s;
  }

  /** The first row of @p s from which the last tenth of its strain runs:
   *  of epsilon_1 (the axial strain) over the last stage when the series has
   *  them, else of epsilon_d_p, else of the rows. Returns the row and the
   *  name of what was divided. */
  std::pair<std::size_t, std::string>
  last_tenth_of_strain(const Series &s)
  {
    const char *name = s.columns.count("epsilon_1")   ? "epsilon_1" :
                       s.columns.count("epsilon_d_p") ? "epsilon_d_p" :
                                                        nullptr;
    if (name == nullptr)
      return {(s.rows - 1) * 9 / 10, "rows"};
    std::size_t first = 0;
    if (s.columns.count("stage"))
      {
        const std::vector<double> &stage = s.column("stage");
        while (first + 1 < s.rows && stage[first] != stage[s.rows - 1])
          ++first;
      }
    // The last run of rows at or beyond 90 % of the strain, found from the
    // end (epsilon_d_p need not grow monotonically).
    const std::vector<double> &x = s.column(name);
    const double from            = x[first] + 0.9 * (x[s.rows - 1] - x[first]);
    std::size_t                row             = s.rows - 1;
    while (row > first && x[row - 1] >= from)
      --row;
    return {row, name};
  }

  /** Refuses a series passed as --ctt that is not a conventional triaxial
   *  test. A CTT holds sigma_3 = p - q/3 while q rises; isotropic, CSR and
   *  1D paths raise sigma_3 with p (or keep q near 0), a TTT at constant p
   *  lowers it by q/3. Judged on the last stage (the shearing) when the
   *  series has a stage column, else on all rows. Without this check such a
   *  series fits nonsense silently (h_a = 4.9e157, R^2 = 1). */
  void
  check_is_ctt(const Series &s)
  {
    const bool   staged = s.columns.count("stage") > 0;
    const double last   = staged ? *std::max_element(s.column("stage").begin(),
                                                   s.column("stage").end()) :
                                   0.;
    double       lo_q = 1e300, hi_q = -1e300, lo_3 = 1e300, hi_3 = -1e300;
    for (std::size_t k = 0; k < s.rows; ++k)
      if (!staged || s.column("stage")[k] == last)
        {
          const double q = s.column("q")[k], s3 = s.column("p")[k] - q / 3.;
          lo_q = std::min(lo_q, q);
          hi_q = std::max(hi_q, q);
          lo_3 = std::min(lo_3, s3);
          hi_3 = std::max(hi_3, s3);
        }
    const double rq = hi_q - lo_q, r3 = hi_3 - lo_3;
    if (!(rq > 0 && r3 <= 0.2 * rq))
      {
        std::ostringstream m;
        m << "series '" << s.name
          << "' is not a conventional triaxial test (--ctt): over its "
          << (staged ? "last stage" : "rows") << " sigma_3 = p - q/3 varies by "
          << r3 << " Pa against q's " << rq
          << " Pa (a CTT holds sigma_3 while q rises); pass other paths with "
             "--paths";
        throw std::runtime_error(m.str());
      }
  }

  /** The value of "key = value" in the lines of @p text. */
  std::string
  value_of(const std::string &text, const std::string &key)
  {
    const std::size_t at = text.find("\n" + key + " = ");
    if (at == std::string::npos)
      return "";
    const std::size_t from = at + key.size() + 4;
    return text.substr(from, text.find('\n', from) - from);
  }

  std::string
  base_name(const std::string &path)
  {
    std::string n = path;
    for (char &c : n)
      if (c == '/')
        c = '_';
    if (n.size() > 4 && n.substr(n.size() - 4) == ".tsv")
      n.resize(n.size() - 4);
    return n;
  }
} // namespace

int
main(int argc, char **argv)
{
  try
    {
      std::vector<std::string>  ctt, paths, predict;
      std::string               output, b0_column = "B_0";
      bool                      loading_rows = false;
      std::vector<std::string> *target      = nullptr;
      bool                      peak_at_end = false;
      for (int a = 1; a < argc; ++a)
        {
          const std::string arg = argv[a];
          if (arg == "--help" || arg == "-h")
            {
              std::cout
                << "usage: femxdem-rve-analyze --output DIR --ctt a.tsv b.tsv c.tsv d.tsv "
                   "[--paths e.tsv ...] [--predict f.tsv ...] [--b0-column NAME] "
                   "[--peak-at-end]\n"
                   "       femxdem-rve-analyze --help | --version\n"
                   "  --peak-at-end: take a CTT's last q as its peak when q is "
                   "still rising there (else refused)\n"
                   "  --predict: series left out of the eq. 28/29 fits; eq. 28 "
                   "fitted to the other series' B_sigma and to their B_0 is "
                   "evaluated on them (predict_rms_B_sigma, predict_rms_B_0)\n"
                   "  --b0-column NAME: B_0 from column NAME (default B_0; "
                   "e.g. B_0_axial)\n"
                   "  --loading-rows: fit and predict on the last stage of a "
                   "series of at most two stages (a CTT/TTT's shearing) and on "
                   "the stage ends of one with more (a compression's "
                   "equilibrium states); the predictions' RMS is then the RMS "
                   "over the --predict series of each one's RMS\n";
              return 0;
            }
          if (arg == "--version")
            {
              std::cout << femxdem::apps::version_text("femxdem-rve-analyze")
                        << "\n";
              return 0;
            }
          if (arg == "--peak-at-end")
            {
              peak_at_end = true;
              target      = nullptr;
            }
          else if (arg == "--ctt")
            target = &ctt;
          else if (arg == "--paths")
            target = &paths;
          else if (arg == "--predict")
            target = &predict;
          else if (arg == "--loading-rows")
            {
              loading_rows = true;
              target       = nullptr;
            }
          else if (arg == "--b0-column")
            {
              if (a + 1 >= argc)
                throw std::runtime_error("--b0-column needs a column name");
              b0_column = argv[++a];
              target    = nullptr;
            }
          else if (arg == "--output")
            {
              if (a + 1 >= argc)
                throw std::runtime_error("--output needs a directory");
              output = argv[++a];
              target = nullptr;
            }
          else if (target != nullptr && arg.rfind("--", 0) != 0)
            target->push_back(arg);
          else
            throw std::runtime_error("unknown argument '" + arg +
                                     "' (see --help)");
        }
      if (output.empty())
        throw std::runtime_error("--output DIR is required");
      if (ctt.size() < 4)
        throw std::runtime_error(
          "the eq. 27 envelope has 4 parameters: give at least 4 --ctt "
          "series, got " +
          std::to_string(ctt.size()));
      std::vector<Series> all;
      std::vector<double> peak_p, peak_q;
      for (const std::string &f : ctt)
        {
          all.push_back(read_series(f));
          const Series &s = all.back();
          check_is_ctt(s);
          std::size_t best = 0;
          for (std::size_t k = 0; k < s.rows; ++k)
            if (s.column("q")[k] > s.column("q")[best])
              best = k;
          // Eq. 27 is fitted to peak strengths: a series whose q is still
          // rising at its end (its largest q within 1 % of the last row's,
          // and the last tenth of its strain still gaining more than 1 %)
          // has not shown its strength (run it further), unless the user
          // takes the end as the peak. A plateau (a critical state) is a
          // strength. The tenth is of the strain, not of the rows, since
          // rows need not be evenly spaced in strain.
          const std::vector<double> &q_of  = s.column("q");
          const double               q_end = q_of[s.rows - 1];
          const auto [tail, strain_name]   = last_tenth_of_strain(s);
          const double q_tail              = q_of[tail];
          const bool   rising =
            !(q_end < 0.99 * q_of[best]) && q_tail < 0.99 * q_end;
          if (!peak_at_end && rising)
            throw std::runtime_error(
              "series '" + f +
              "' shows no peak: q is still rising at its end (" +
              std::to_string(q_tail) + " Pa at 90 % of its " + strain_name +
              ", " + std::to_string(q_end) +
              " Pa at the last row), so eq. 27 would be fitted to a strength "
              "that was not reached; run the CTT further (Element test/Final "
              "axial strain), or pass --peak-at-end to take the end as the "
              "peak");
          peak_p.push_back(s.column("p")[best]);
          peak_q.push_back(s.column("q")[best]);
        }
      for (const std::string &f : paths)
        all.push_back(read_series(f));
      // The first n_fitted series are fitted; the --predict ones after them
      // only evaluated.
      const std::size_t n_fitted = all.size();
      for (const std::string &f : predict)
        all.push_back(read_series(f));

      double p_max = 0., eta_max = 0.;
      for (std::size_t k = 0; k < peak_p.size(); ++k)
        {
          p_max   = std::max(p_max, peak_p[k]);
          eta_max = std::max(eta_max, peak_q[k] / peak_p[k]);
        }
      const dem::FitResult envelope_fit = dem::fit_strength_envelope(
        peak_p,
        peak_q,
        {0.8 * eta_max, 0.1 * p_max, 3. * p_max, 1.5});
      const dem::StrengthEnvelope envelope{envelope_fit.parameters[0],
                                           envelope_fit.parameters[1],
                                           envelope_fit.parameters[2],
                                           envelope_fit.parameters[3]};

      // The folder is made once every series is read and checked and the
      // envelope fitted, so that such a refused input leaves nothing behind
      // (a missing column or a failed degradation fit is found later).
      {
        std::error_code ec;
        std::filesystem::create_directories(output, ec);
        if (ec || !std::filesystem::is_directory(output))
          throw std::runtime_error(
            "--output '" + output + "': cannot create the directory (" +
            (ec ? ec.message() : std::string("not a directory")) + ")");
      }
      std::vector<double>               eps_all, bsigma_all, b0_all;
      std::vector<dem::DegradationPath> b0_paths, bsigma_paths;
      for (std::size_t i = 0; i < all.size(); ++i)
        {
          const Series        &s = all[i];
          dem::DegradationPath b0_path, bs_path;
          const std::string    file =
            output + "/" + base_name(s.name) + "_bsigma.tsv";
          const std::vector<femxdem::fem::SeriesColumn> columns = {
            {"epsilon_d_p", "-"},
            {"eta", "-"},
            {"eta_f", "-"},
            {"B_0", "-"},
            {"B_sigma", "-"},
            {"stage", "-"}};
          std::ostringstream out;
          out << "# B_sigma (eq. 26) of " << s.name << "\n"
              << (b0_column == "B_0" ? "" :
                                       "# B_0 from column " + b0_column + "\n")
              << femxdem::fem::series_header(columns) << "\n";
          const bool has_stage = s.columns.count("stage") > 0;
          // --loading-rows: which rows count in the fits and predictions.
          std::vector<char> counts(s.rows, 1);
          if (loading_rows && has_stage)
            {
              // Stage 0 is the initial row femxdem-rve writes before the
              // first stage: it is not a stage (a CTT is 0, 1, 2).
              const std::vector<double> &stage = s.column("stage");
              std::vector<double>        distinct;
              for (const double v : stage)
                if (v > 0)
                  distinct.push_back(v);
              std::sort(distinct.begin(), distinct.end());
              distinct.erase(std::unique(distinct.begin(), distinct.end()),
                             distinct.end());
              for (std::size_t k = 0; k < s.rows; ++k)
                counts[k] = distinct.empty() ?
                              0 :
                            distinct.size() <= 2 ?
                              stage[k] == distinct.back() :
                              stage[k] > 0 &&
                                (k + 1 == s.rows || stage[k + 1] != stage[k]);
            }
          for (std::size_t k = 0; k < s.rows; ++k)
            {
              const double p  = s.column("p")[k];
              const double b0 = s.column(b0_column)[k];
              const double bs =
                dem::stress_path_independent_degradation(b0,
                                                         p,
                                                         s.column("q")[k],
                                                         envelope);
              if (std::isnan(bs)) // p <= 0 or B_0 outside [0, 1]
                continue;
              const double eta   = s.column("q")[k] / p;
              const double eta_f = envelope.failure_stress_ratio(p);
              const double eps   = s.column("epsilon_d_p")[k];
              femxdem::fem::SeriesRow row(columns, 8);
              row << eps << eta << eta_f << b0 << bs
                  << (has_stage ? s.column("stage")[k] : 0.);
              out << row.str() << '\n';
              if (!counts[k])
                continue;
              b0_path.plastic_strain.push_back(eps);
              b0_path.degradation.push_back(b0);
              bs_path.plastic_strain.push_back(eps);
              bs_path.degradation.push_back(bs);
              if (eps > 0. && i < n_fitted)
                {
                  eps_all.push_back(eps);
                  bsigma_all.push_back(bs);
                  b0_all.push_back(b0);
                }
            }
          dem::write_file_atomically(file, out.str());
          b0_paths.push_back(b0_path);
          bsigma_paths.push_back(bs_path);
        }
      const dem::FitResult exponential =
        dem::fit_exponential_degradation(eps_all, bsigma_all);
      const dem::FitResult hyperbolic =
        dem::fit_hyperbolic_degradation(eps_all, bsigma_all);
      const double spread_b0     = dem::degradation_spread(b0_paths);
      const double spread_bsigma = dem::degradation_spread(bsigma_paths);

      // The prediction of the --predict series by eq. 28 fitted to the
      // others: for B_sigma with the fit above, for B_0 with eq. 28 fitted
      // to B_0 of the same rows. RMS over the rows with eps_d^p > 0.
      std::ostringstream prediction;
      if (!predict.empty())
        {
          const dem::FitResult b0_exponential =
            dem::fit_exponential_degradation(eps_all, b0_all);
          double      sum_bs = 0., sum_b0 = 0.;
          std::size_t count = 0;
          prediction << std::setprecision(6)
                     << "\neq28_B_0_c_a = " << b0_exponential.parameters[0]
                     << "\neq28_B_0_c_b = " << b0_exponential.parameters[1]
                     << "\neq28_B_0_r_squared = " << b0_exponential.r_squared;
          for (std::size_t i = n_fitted; i < all.size(); ++i)
            {
              const dem::DegradationPath &b0 = b0_paths[i],
                                         &bs = bsigma_paths[i];
              double      path_bs = 0., path_b0 = 0.;
              std::size_t n = 0;
              for (std::size_t k = 0; k < bs.plastic_strain.size(); ++k)
                {
                  const double eps = bs.plastic_strain[k];
                  if (!(eps > 0.))
                    continue;
                  const double e_bs =
                    bs.degradation[k] -
                    dem::exponential_degradation(eps,
                                                 exponential.parameters[0],
                                                 exponential.parameters[1]);
                  const double e_b0 =
                    b0.degradation[k] -
                    dem::exponential_degradation(eps,
                                                 b0_exponential.parameters[0],
                                                 b0_exponential.parameters[1]);
                  path_bs += e_bs * e_bs;
                  path_b0 += e_b0 * e_b0;
                  ++n;
                }
              // Each path weighs the same with --loading-rows (its RMS), each
              // row without.
              if (loading_rows && n > 0)
                {
                  sum_bs += path_bs / n;
                  sum_b0 += path_b0 / n;
                  count += 1;
                }
              else
                {
                  sum_bs += path_bs;
                  sum_b0 += path_b0;
                  count += n;
                }
              prediction << "\npredict_" << i - n_fitted << " = " << all[i].name
                         << " points " << n << " rms_B_sigma "
                         << (n ? std::sqrt(path_bs / n) : 0.) << " rms_B_0 "
                         << (n ? std::sqrt(path_b0 / n) : 0.);
            }
          if (count == 0)
            throw std::runtime_error(
              "the --predict series have no row with eps_d^p > 0");
          prediction << "\npredict_points = " << count
                     << (loading_rows ? " (paths, each weighing the same)" : "")
                     << "\npredict_rms_B_sigma = " << std::sqrt(sum_bs / count)
                     << "\npredict_rms_B_0 = " << std::sqrt(sum_b0 / count);
        }

      const std::string file = output + "/analysis.txt";
      std::ostringstream out;
      out << std::setprecision(6) << "# femxdem-rve-analyze: " << all.size()
          << " series, " << ctt.size() << " CTT peaks\n"
          << "envelope_M = " << envelope.M
          << "\nenvelope_p_t = " << envelope.p_t
          << "\nenvelope_p_c = " << envelope.p_c
          << "\nenvelope_n = " << envelope.n
          << "\nenvelope_r_squared = " << envelope_fit.r_squared
          << "\nenvelope_converged = " << envelope_fit.converged;
      for (std::size_t k = 0; k < peak_p.size(); ++k)
        out << "\nctt_peak_" << k << " = p " << peak_p[k] << " q " << peak_q[k]
            << " residual " << envelope_fit.residuals[k];
      out << "\neq28_c_a = " << exponential.parameters[0]
          << "\neq28_c_b = " << exponential.parameters[1]
          << "\neq28_r_squared = " << exponential.r_squared
          << "\neq29_h_a = " << hyperbolic.parameters[0]
          << "\neq29_h_b = " << hyperbolic.parameters[1]
          << "\neq29_r_squared = " << hyperbolic.r_squared
          << "\nfit_points = " << eps_all.size()
          << "\nspread_B_0 = " << spread_b0
          << "\nspread_B_sigma = " << spread_bsigma << prediction.str()
          << "\nb0_column = " << b0_column << "\n";
      dem::write_file_atomically(file, out.str());
      std::cout << "envelope M = " << envelope.M << ", p_t = " << envelope.p_t
                << " Pa, p_c = " << envelope.p_c << " Pa, n = " << envelope.n
                << " (R^2 = " << envelope_fit.r_squared
                << ")\neq 28: c_a = " << exponential.parameters[0]
                << ", c_b = " << exponential.parameters[1]
                << " (R^2 = " << exponential.r_squared
                << ")\neq 29: h_a = " << hyperbolic.parameters[0]
                << ", h_b = " << hyperbolic.parameters[1]
                << " (R^2 = " << hyperbolic.r_squared
                << ")\nspread across paths at equal "
                << "eps_d^p: B_0 " << spread_b0 << ", B_sigma " << spread_bsigma
                << "\n";
      if (!predict.empty())
        std::cout << "eq. 28 fitted to " << n_fitted
                  << " series, RMS error on the " << predict.size()
                  << " --predict series: B_sigma "
                  << value_of(prediction.str(), "predict_rms_B_sigma")
                  << ", B_0 " << value_of(prediction.str(), "predict_rms_B_0")
                  << "\n";
      std::cout << "wrote " << file << "\n";
    }
  catch (std::exception &exc)
    {
      std::cerr << "femxdem-rve-analyze: error: " << exc.what() << "\n";
      return 1;
    }
  return 0;
}

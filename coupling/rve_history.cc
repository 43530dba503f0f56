#include "coupling/rve_history.h"

#include "coupling/rve_snapshot.h"
#include "dem/conventions.h"
#include "fem/output_files.h"
#include "fem/paths.h"
#include "fem/tsv_series.h"

#include <deal.II/base/utilities.h>

#include <cctype>
#include <filesystem>
#include <fstream>

namespace femxdem::coupling
{
  namespace
  {
    const std::vector<fem::SeriesColumn> &
    history_columns()
    {
      static const std::vector<fem::SeriesColumn> columns = {
        {"fem_step", "-"},
        {"dem_step", "-"},
        {"time", "s"},
        {"epsilon_v", "-"},
        {"epsilon_s", "-"},
        {"p", "Pa"},
        {"q", "Pa"},
        {"void_ratio", "-"},
        {"B_N", "-"},
        {"B_0", "-"},
        {"B_sigma", "-"},
        {"coordination_number", "-"},
        {"intact_bonds", "-"},
        {"broken_bonds", "-"},
        {"eps_d_p", "-"}};
      return columns;
    }

    const std::string history_header =
      "# RVE history of a Gauss point (femxdem-bvp); soil-mechanics signs "
      "(compression positive), strains from the sample state\n" +
      fem::series_header(history_columns()) + "\n";
  } // namespace

  RveHistoryWriter::RveHistoryWriter(const std::string &base,
                                     const unsigned int snapshot_every)
    : base(base)
    , snapshot_every(snapshot_every)
  {}

  void
  RveHistoryWriter::start(const dem::RveState    &state,
                          const Eigen::Matrix3d  &strain_origin,
                          const RveHistoryValues &values)
  {
    if (!active())
      return;
    start_text = history_header + row(0, state, strain_origin, values);
    snapshot(0, state);
  }

  void
  RveHistoryWriter::commit(const unsigned int      n,
                           const dem::RveState    &state,
                           const Eigen::Matrix3d  &strain_origin,
                           const RveHistoryValues &values)
  {
    if (!active())
      return;
    const std::string file = base + ".tsv";
    if (trim_pending)
      {
        trim(trim_at);
        trim_pending = false;
      }
    if (!start_text.empty())
      {
        fem::write_atomically(file,
                              start_text +
                                row(n, state, strain_origin, values));
        start_text.clear();
        remove_snapshots_after(0); // an earlier run's, in this folder
      }
    else
      std::ofstream(file, std::ios::app)
        << row(n, state, strain_origin, values);
    snapshot(n, state);
  }

  void
  RveHistoryWriter::resumed_at(const unsigned int n)
  {
    start_text.clear();
    trim_pending = active();
    trim_at      = n;
  }

  std::string
  RveHistoryWriter::row(const unsigned int      n,
                        const dem::RveState    &state,
                        const Eigen::Matrix3d  &strain_origin,
                        const RveHistoryValues &values)
  {
    const dem::Measurements &m = state.measurements;
    const dem::SoilStress    s = dem::to_soil_stress(m.stress);
    const dem::SoilStrain    e =
      dem::to_soil_strain(state.cell.strain - strain_origin);
    fem::SeriesRow out(history_columns(), 8);
    out << n << state.step << state.time << e.volumetric << e.shear << s.p
        << s.q << m.void_ratio << m.bond_degradation_number
        << m.bond_degradation_stress << values.B_sigma << m.coordination_number
        << m.n_intact_bonds << m.n_broken_bonds << values.eps_d_p;
    return out.str() + "\n";
  }

  void
  RveHistoryWriter::trim(const unsigned int last) const
  {
    const std::string file = base + ".tsv";
    std::string       kept;
    std::ifstream     in(file);
    for (std::string line; std::getline(in, line);)
      if (line.empty() || !std::isdigit(line[0]) || std::stoul(line) <= last)
        kept += line + "\n";
    fem::write_atomically(file, kept.empty() ? history_header : kept);
    remove_snapshots_after(last); // written after the checkpoint
  }

  void
  RveHistoryWriter::remove_snapshots_after(const unsigned int last) const
  {
    namespace fs           = std::filesystem;
    const fs::path    path = base;
    const fs::path    dir  = path.parent_path();
    const std::string stem = path.filename().string() + "_";
    std::error_code   ignored;
    if (!fs::is_directory(dir, ignored))
      return;
    for (const auto &entry : fs::directory_iterator(dir, ignored))
      {
        const std::string name = entry.path().filename().string();
        // <stem><4 or more digits>.vtu (int_to_string pads to 4 digits and
        // does not truncate).
        const auto index = fem::numbered_file_index(name, stem, {"vtu"});
        if (index && *index > last)
          fs::remove(entry.path(), ignored);
      }
  }

  void
  RveHistoryWriter::snapshot(const unsigned int   n,
                             const dem::RveState &state) const
  {
    if (snapshot_every == 0 || n % snapshot_every != 0)
      return;
    fem::write_atomically(base + "_" + dealii::Utilities::int_to_string(n, 4) +
                            ".vtu",
                          rve_snapshot_vtu(state));
  }
} // namespace femxdem::coupling

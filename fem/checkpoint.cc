// Checkpoint and restart of QuasiStaticSolver (see quasi_static_solver.h).
//
// Layout of <directory>/ (format "femxdem-checkpoint", version 5: 2 added
// the problem definition, 3 the dem rve elastic-prediction fields, 4 the
// checksums, 5 the manifest's checksum and the point keys in theirs):
//   manifest.h5   rank 0: time, step, next dt, ranks, dofs, degree, quadrature,
//                 cells; the problem definition, the time series rows and
//                 PVD records so far; rank_checksums [ranks] (each rank
//                 file's digest: FNV-1a of its cell and point checksums);
//                 manifest_checksum [1] (FNV-1a of all of these, in that
//                 order, each dataset's length before its bytes)
//   rank_<r>.h5   per rank: cell_keys [n_c], cell_dofs [n_c x dofs_per_cell]
//                 (the FE solution by cell, so any partition can read it),
//                 point_cell_keys / point_q [n_p], point_response
//                 [n_p x 51] (grad_u, stress, tangent as stored by the
//                 solver), point_offsets [n_p + 1] and point_bytes (the
//                 MaterialPoint::save records), point_checksums [n_p]
//                 (FNV-1a of each point's cell key, q, response and record)
//                 and
//                 cell_checksum [1] (of cell_keys and cell_dofs); a resume
//                 verifies them all, and that the values are finite, before
//                 it changes anything.
// Written into <directory>.tmp, then the old checkpoint is renamed away and
// the new one into place, so a crash at any moment leaves a complete one.
#include "fem/mesh.h"
#include "fem/quasi_static_solver.h"

#include "fem/exception_text.h"
#include "fem/hdf5_io.h"
#include "fem/output_files.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace femxdem::fem
{
  namespace
  {
    using namespace hdf5_io;
    constexpr int         checkpoint_version = 5;
    const char           *checkpoint_format  = "femxdem-checkpoint";
    constexpr std::size_t response_doubles   = 9 + 6 + 36;

    std::vector<char>
    to_chars(const std::string &s)
    {
      return std::vector<char>(s.begin(), s.end());
    }

    /** "A/B/key" -> value of a ShortPRM listing. */
    std::map<std::string, std::string>
    prm_entries(const std::string &text)
    {
      std::map<std::string, std::string> entries;
      for (const auto &st : prm_statements(text))
        if (!st.include)
          entries[st.name] = st.value;
      return entries;
    }

    /** Entries a resume may change. */
    bool
    may_change_on_resume(const std::string &name)
    {
      // Not Output/Summary variables: summary.tsv's header and earlier rows
      // come from the checkpoint. The step control and Newton's iteration
      // cap and its acceptance of stalled steps may change: they change the
      // path from the checkpoint on (a run stopped at the Minimum step
      // resumes with a smaller one), not the problem; a checkpoint written
      // before the stagnation entries existed lacks them and resumes.
      return name == "Time stepping/End time" ||
             name == "Time stepping/Minimum step" ||
             name == "Time stepping/Maximum step" ||
             name == "Time stepping/Cut factor" ||
             name == "Time stepping/Growth factor" ||
             name == "Time stepping/Easy iterations" ||
             name == "Newton/Maximum iterations" ||
             name == "Newton/Stagnation iterations" ||
             name == "Newton/Stagnation tolerance" ||
             (name.rfind("Output/", 0) == 0 &&
              name != "Output/Summary variables");
    }

    /** FNV-1a (64 bit) of @p n bytes, continuing from @p h: the checksum
     *  of a point's record (its response doubles, then its bytes) and of a
     *  rank's cell data, verified before a resume changes anything. */
    std::uint64_t
    fnv1a(const void       *data,
          const std::size_t n,
          std::uint64_t     h = 0xcbf29ce484222325ull)
    {
      const auto *b = static_cast<const unsigned char *>(data);
      for (std::size_t i = 0; i < n; ++i)
        h = (h ^ b[i]) * 0x100000001b3ull;
      return h;
    }

    /** FNV-1a of a point: its cell key, its q, its response doubles, then
     *  its record's bytes. */
    std::uint64_t
    point_checksum(const std::uint64_t key,
                   const std::uint32_t q,
                   const double       *response,
                   const char         *record,
                   const std::size_t   record_size)
    {
      std::uint64_t h = fnv1a(&key, sizeof(key));
      h               = fnv1a(&q, sizeof(q), h);
      h               = fnv1a(response, response_doubles * sizeof(double), h);
      return fnv1a(record, record_size, h);
    }

    /** FNV-1a of each of @p v..., its length (a uint64) and then its
     *  bytes, one after the other: the manifest's datasets in the order
     *  they are written. */
    template <typename... Vectors>
    std::uint64_t
    checksum_of(const Vectors &...v)
    {
      std::uint64_t h = 0xcbf29ce484222325ull;
      const auto    add = [&h](const auto &x) {
        const std::uint64_t n = x.size();
        h                     = fnv1a(&n, sizeof(n), h);
        h = fnv1a(x.data(), x.size() * sizeof(*x.data()), h);
      };
      (add(v), ...);
      return h;
    }

    /** The digest of a rank file that the manifest keeps (rank_checksums),
     *  binding the file to it: FNV-1a of its cell checksum and its point
     *  checksums. */
    std::uint64_t
    rank_digest(const std::uint64_t               cell_sum,
                const std::vector<std::uint64_t> &point_sums)
    {
      return fnv1a(point_sums.data(),
                   point_sums.size() * sizeof(std::uint64_t),
                   fnv1a(&cell_sum, sizeof(cell_sum)));
    }

    std::string
    join(const std::vector<std::string> &rows)
    {
      std::string s;
      for (const auto &r : rows)
        s += r + '\n';
      return s;
    }

    std::vector<std::string>
    split_rows(const std::vector<char> &text)
    {
      std::vector<std::string> rows;
      std::string              row;
      for (const char c : text)
        if (c == '\n')
          {
            rows.push_back(row);
            row.clear();
          }
        else
          row += c;
      return rows;
    }
  } // namespace

  void
  QuasiStaticSolver::write_checkpoint(const std::string &directory) const
  {
    const unsigned int rank =
      Utilities::MPI::this_mpi_process(mpi_communicator);
    const std::string tmp = directory + ".tmp";
    // Rank 0 makes the folder; every rank learns whether it could (the
    // reduction is also the barrier before the other ranks write into it),
    // so that no rank waits for a rank that failed.
    std::string folder_failure;
    if (rank == 0)
      try
        {
          std::filesystem::remove_all(tmp);
          make_output_directory(tmp,
                                "Output/Directory (its checkpoint folder)");
        }
      catch (const std::exception &e)
        {
          folder_failure = exception_text(e);
        }
    AssertThrow(Utilities::MPI::max(folder_failure.empty() ? 0 : 1,
                                    mpi_communicator) == 0,
                ExcMessage("checkpoint '" + directory +
                           "' could not be written: " +
                           (folder_failure.empty() ?
                              std::string("rank 0 could not make its folder") :
                              folder_failure)));

    // This rank's cells and points.
    std::vector<std::uint64_t>           cell_keys, point_keys, offsets{0};
    std::vector<std::uint32_t>           point_q;
    std::vector<double>                  cell_dofs, responses;
    std::vector<char>                    blob, record;
    std::vector<std::uint64_t>           checksums;
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell_keys.push_back(stable_cell_key(cell->id()));
          cell->get_dof_indices(dofs);
          for (const auto d : dofs)
            cell_dofs.push_back(ghosted_solution[d]);
          for (const auto &p : storage.get_data(cell))
            {
              point_keys.push_back(cell_keys.back());
              point_q.push_back(p->info.q_point);
              const double *g = &p->grad_u[0][0];
              responses.insert(responses.end(), g, g + 9);
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = i; j < 3; ++j)
                  responses.push_back(p->response.stress[i][j]);
              for (unsigned int i = 0; i < 6; ++i)
                for (unsigned int j = 0; j < 6; ++j)
                  {
                    const auto a =
                      SymmetricTensor<2, 3>::unrolled_to_component_indices(i);
                    const auto b =
                      SymmetricTensor<2, 3>::unrolled_to_component_indices(j);
                    responses.push_back(
                      p->response.tangent[a[0]][a[1]][b[0]][b[1]]);
                  }
              p->material->save(record);
              blob.insert(blob.end(), record.begin(), record.end());
              offsets.push_back(blob.size());
              checksums.push_back(point_checksum(point_keys.back(),
                                                 point_q.back(),
                                                 responses.data() +
                                                   responses.size() -
                                                   response_doubles,
                                                 record.data(),
                                                 record.size()));
            }
        }
    const std::uint64_t cell_sum =
      fnv1a(cell_dofs.data(),
            cell_dofs.size() * sizeof(double),
            fnv1a(cell_keys.data(), cell_keys.size() * sizeof(std::uint64_t)));
    // Every rank file's digest goes into the manifest (a rank file of
    // another checkpoint is refused).
    const std::vector<std::uint64_t> rank_digests =
      Utilities::MPI::gather(mpi_communicator,
                             rank_digest(cell_sum, checksums),
                             0);
    // A write that fails on any rank (a full disk) fails the checkpoint on
    // all of them, after its temporary directory is removed: the previous
    // checkpoint stays, and no rank waits at a barrier for a failed one.
    std::string failure;
    try
      {
        {
          File f(tmp + "/rank_" + std::to_string(rank) + ".h5", true);
          write(f, "cell_keys", cell_keys);
          write(f, "cell_dofs", cell_dofs);
          write(f, "point_cell_keys", point_keys);
          write(f, "point_q", point_q);
          write(f, "point_response", responses);
          write(f, "point_offsets", offsets);
          write(f, "point_bytes", blob);
          write(f, "point_checksums", checksums);
          write(f, "cell_checksum", std::vector<std::uint64_t>{cell_sum});
          // The file's in-memory image holds them now: free them before
          // close() copies that image (peak memory 2x the file, not 3x).
          std::vector<char>().swap(blob);
          std::vector<double>().swap(responses);
          f.close();
        }
        if (rank == 0)
          {
            const std::vector<double> scalars{
              double(checkpoint_version),
              current_time,
              double(step_number),
              next_dt,
              double(Utilities::MPI::n_mpi_processes(mpi_communicator)),
              double(dof_handler.n_dofs()),
              double(fe.degree),
              double(quadrature.size()),
              double(triangulation.n_global_active_cells())};
            std::vector<double>      pvd_times;
            std::vector<std::string> pvd_names;
            for (const auto &r : pvd_records)
              {
                pvd_times.push_back(r.first);
                pvd_names.push_back(r.second);
              }
            const auto definition = to_chars(problem_definition);
            const auto series     = to_chars(join(series_rows));
            const auto steps      = to_chars(join(step_rows));
            const auto summary    = to_chars(join(summary_rows));
            const auto names      = to_chars(join(pvd_names));
            File       f(tmp + "/manifest.h5", true);
            write(f, "format", to_chars(checkpoint_format));
            write(f, "scalars", scalars);
            write(f, "problem_definition", definition);
            write(f, "series_rows", series);
            write(f, "step_rows", steps);
            write(f, "summary_rows", summary);
            write(f, "pvd_times", pvd_times);
            write(f, "pvd_names", names);
            write(f, "rank_checksums", rank_digests);
            write(f,
                  "manifest_checksum",
                  std::vector<std::uint64_t>{checksum_of(scalars,
                                                         definition,
                                                         series,
                                                         steps,
                                                         summary,
                                                         pvd_times,
                                                         names,
                                                         rank_digests)});
            f.close();
          }
      }
    catch (const std::exception &e)
      {
        failure = exception_text(e); // no deal.II banner or stack trace
      }
    const bool failed =
      Utilities::MPI::max(failure.empty() ? 0 : 1, mpi_communicator) > 0;
    if (failed)
      {
        MPI_Barrier(mpi_communicator);
        if (rank == 0)
          {
            std::error_code ignored;
            std::filesystem::remove_all(tmp, ignored);
          }
        AssertThrow(false,
                    ExcMessage("checkpoint '" + directory +
                               "' could not be written" +
                               (failure.empty() ?
                                  std::string(" (the write failed on another "
                                              "rank)") :
                                  ": " + failure) +
                               "; '" + tmp +
                               "' was removed and the previous checkpoint, "
                               "if any, kept"));
      }
    MPI_Barrier(mpi_communicator);
    if (rank == 0)
      {
        const std::string old = directory + ".old";
        std::filesystem::remove_all(old);
        if (std::filesystem::exists(directory))
          std::filesystem::rename(directory, old);
        std::filesystem::rename(tmp, directory);
        std::filesystem::remove_all(old);
      }
    MPI_Barrier(mpi_communicator);
  }

  void
  QuasiStaticSolver::read_checkpoint(const std::string &requested)
  {
    // A crash between the two renames leaves only <directory>.old.
    std::string directory = requested;
    if (!std::filesystem::exists(directory + "/manifest.h5") &&
        std::filesystem::exists(requested + ".old/manifest.h5"))
      directory = requested + ".old";
    const std::string manifest = directory + "/manifest.h5";
    AssertThrow(std::filesystem::exists(manifest),
                ExcMessage("checkpoint: '" + manifest +
                           "' does not exist (nothing to resume)"));
    const File f(manifest, false);
    const auto format = read<char>(f, manifest, "format");
    AssertThrow(std::string(format.begin(), format.end()) == checkpoint_format,
                ExcMessage("checkpoint '" + manifest +
                           "' is not a femxdem checkpoint"));
    const auto s = read<double>(f, manifest, "scalars");
    AssertThrow(s.size() == 9 && int(s[0]) == checkpoint_version,
                ExcMessage("checkpoint '" + manifest + "': version " +
                           std::to_string(s.size() ? int(s[0]) : -1) +
                           ", expected " + std::to_string(checkpoint_version)));
    // The whole manifest is checked before any of it is used.
    const auto saved_text = read<char>(f, manifest, "problem_definition");
    const auto series     = read<char>(f, manifest, "series_rows");
    const auto steps      = read<char>(f, manifest, "step_rows");
    const auto summary    = read<char>(f, manifest, "summary_rows");
    const auto pvd_times  = read<double>(f, manifest, "pvd_times");
    const auto pvd_names  = read<char>(f, manifest, "pvd_names");
    const auto rank_sums  = read<std::uint64_t>(f, manifest, "rank_checksums");
    const auto manifest_sum =
      read<std::uint64_t>(f, manifest, "manifest_checksum");
    AssertThrow(manifest_sum.size() == 1 &&
                  manifest_sum[0] == checksum_of(s,
                                                 saved_text,
                                                 series,
                                                 steps,
                                                 summary,
                                                 pvd_times,
                                                 pvd_names,
                                                 rank_sums) &&
                  rank_sums.size() == static_cast<std::size_t>(s[4]),
                ExcMessage("checkpoint '" + manifest +
                           "' fails its checksum (damaged file)"));
    auto mismatch =
      [&](const char *what, const double saved, const double here) {
        AssertThrow(saved == here,
                    ExcMessage("checkpoint '" + manifest +
                               "' does not match this problem: " + what + " " +
                               std::to_string(saved) + " there, " +
                               std::to_string(here) + " here"));
      };
    mismatch("number of dofs", s[5], dof_handler.n_dofs());
    mismatch("polynomial degree", s[6], fe.degree);
    mismatch("Gauss points per cell", s[7], quadrature.size());
    mismatch("number of cells", s[8], triangulation.n_global_active_cells());
    {
      const auto saved = prm_entries(
                   std::string(saved_text.begin(), saved_text.end())),
                 here = prm_entries(problem_definition);
      std::string differ;
      bool        newer_entries = false;
      for (const auto &[name, value] : here)
        {
          const auto        it  = saved.find(name);
          const std::string old = it == saved.end() ? "(not set)" : it->second;
          if (old != value && !may_change_on_resume(name))
            {
              differ +=
                "\n  " + name + ": '" + old + "' there, '" + value + "' here";
              newer_entries |= it == saved.end();
            }
        }
      for (const auto &[name, value] : saved)
        if (here.count(name) == 0 && !may_change_on_resume(name))
          differ += "\n  " + name + ": '" + value + "' there, (not set) here";
      AssertThrow(differ.empty(),
                  ExcMessage("checkpoint '" + manifest +
                             "' was written with other parameters (a resume "
                             "may change only End time, Minimum step, Maximum "
                             "step, Cut factor, Growth factor and Easy "
                             "iterations of Time stepping, Newton/Maximum "
                             "iterations, Newton/Stagnation iterations and "
                             "tolerance, and the Output subsection but its "
                             "Summary variables):" +
                             differ +
                             (newer_entries ?
                                "\n(an entry that is not set there is newer "
                                "than the checkpoint: it was written by an "
                                "older femxdem, which this one cannot resume)" :
                                "")));
      std::ostringstream times;
      times << std::setprecision(10) << "checkpoint '" << manifest
            << "' is at t = " << s[1]
            << "; End time = " << parameters.time.end_time
            << " leaves nothing to run (extend End time)";
      AssertThrow(parameters.time.end_time > s[1] * (1 + 1e-12),
                  ExcMessage(times.str()));
    }

    // All rank files: this rank takes the cells and points it owns.
    std::map<std::uint64_t, std::vector<double>> cell_values;
    std::map<std::pair<std::uint64_t, std::uint32_t>,
             std::pair<std::vector<double>, std::vector<char>>>
                            point_values;
    std::set<std::uint64_t> own;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        own.insert(stable_cell_key(cell->id()));
    const unsigned int n_files  = static_cast<unsigned int>(s[4]);
    const unsigned int per_cell = fe.n_dofs_per_cell();
    for (unsigned int r = 0; r < n_files; ++r)
      {
        const std::string name =
          directory + "/rank_" + std::to_string(r) + ".h5";
        AssertThrow(std::filesystem::exists(name),
                    ExcMessage("checkpoint: '" + name + "' is missing"));
        const File rf(name, false);
        const auto keys    = read<std::uint64_t>(rf, name, "cell_keys");
        const auto values  = read<double>(rf, name, "cell_dofs");
        const auto pkeys   = read<std::uint64_t>(rf, name, "point_cell_keys");
        const auto pq      = read<std::uint32_t>(rf, name, "point_q");
        const auto resp    = read<double>(rf, name, "point_response");
        const auto offsets = read<std::uint64_t>(rf, name, "point_offsets");
        const auto blob    = read<char>(rf, name, "point_bytes");
        const auto sums     = read<std::uint64_t>(rf, name, "point_checksums");
        const auto cell_sum = read<std::uint64_t>(rf, name, "cell_checksum");
        AssertThrow(values.size() == keys.size() * per_cell &&
                      pq.size() == pkeys.size() &&
                      resp.size() == pkeys.size() * response_doubles &&
                      offsets.size() == pkeys.size() + 1 &&
                      offsets.back() == blob.size() &&
                      sums.size() == pkeys.size() && cell_sum.size() == 1,
                    ExcMessage("checkpoint '" + name +
                               "': inconsistent dataset sizes"));
        // Every record is checked before anything is applied (a point's
        // load() may rewrite its RVE history file).
        AssertThrow(
          cell_sum[0] ==
            fnv1a(values.data(),
                  values.size() * sizeof(double),
                  fnv1a(keys.data(), keys.size() * sizeof(std::uint64_t))),
          ExcMessage("checkpoint '" + name +
                     "': the cell data (cell_keys, cell_dofs) fail their "
                     "checksum (damaged file)"));
        for (std::size_t c = 0; c < values.size(); ++c)
          AssertThrow(std::isfinite(values[c]),
                      ExcMessage("checkpoint '" + name +
                                 "': cell_dofs holds a non-finite value"));
        for (std::size_t p = 0; p < pkeys.size(); ++p)
          {
            const std::string point = "Gauss point " + std::to_string(pq[p]) +
                                      " of cell key " +
                                      std::to_string(pkeys[p]);
            AssertThrow(offsets[p] <= offsets[p + 1] &&
                          offsets[p + 1] <= blob.size(),
                        ExcMessage("checkpoint '" + name +
                                   "': bad point_offsets at " + point));
            const double *r = resp.data() + p * response_doubles;
            for (std::size_t k = 0; k < response_doubles; ++k)
              AssertThrow(std::isfinite(r[k]),
                          ExcMessage("checkpoint '" + name +
                                     "': point_response of " + point +
                                     " holds a non-finite value"));
            AssertThrow(sums[p] == point_checksum(pkeys[p],
                                                  pq[p],
                                                  r,
                                                  blob.data() + offsets[p],
                                                  offsets[p + 1] - offsets[p]),
                        ExcMessage("checkpoint '" + name + "': the record of " +
                                   point +
                                   " fails its checksum (damaged file)"));
          }
        AssertThrow(rank_digest(cell_sum[0], sums) == rank_sums[r],
                    ExcMessage("checkpoint '" + name +
                               "' does not belong to its manifest (a rank "
                               "file of another checkpoint or step)"));
        for (std::size_t c = 0; c < keys.size(); ++c)
          if (own.count(keys[c]))
            cell_values[keys[c]].assign(values.begin() + c * per_cell,
                                        values.begin() + (c + 1) * per_cell);
        for (std::size_t p = 0; p < pkeys.size(); ++p)
          if (own.count(pkeys[p]))
            point_values[{pkeys[p], pq[p]}] = {
              std::vector<double>(resp.begin() + p * response_doubles,
                                  resp.begin() + (p + 1) * response_doubles),
              std::vector<char>(blob.begin() + offsets[p],
                                blob.begin() + offsets[p + 1])};
      }

    std::vector<types::global_dof_index> dofs(per_cell);
    // Every owned cell and point has its data before any is applied (a
    // point's load() keeps its record; its files are trimmed only at its
    // next commit, so a refused resume changes nothing on disk).
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const std::uint64_t key = stable_cell_key(cell->id());
          AssertThrow(cell_values.count(key) > 0,
                      ExcMessage("checkpoint '" + directory +
                                 "': no data for cell " +
                                 cell->id().to_string()));
          for (const auto &p : storage.get_data(cell))
            AssertThrow(point_values.count({key, p->info.q_point}) > 0,
                        ExcMessage("checkpoint '" + directory +
                                   "': no data for Gauss point " +
                                   std::to_string(p->info.q_point) +
                                   " of cell " + cell->id().to_string()));
        }
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const std::uint64_t key = stable_cell_key(cell->id());
          const auto          it  = cell_values.find(key);
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < per_cell; ++i)
            if (locally_owned.is_element(dofs[i]))
              solution[dofs[i]] = it->second[i];
          for (const auto &p : storage.get_data(cell))
            {
              const auto    pv = point_values.find({key, p->info.q_point});
              const double *v = pv->second.first.data();
              std::copy(v, v + 9, &p->grad_u[0][0]);
              unsigned int k = 9;
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = i; j < 3; ++j)
                  p->response.stress[i][j] = v[k++];
              for (unsigned int i = 0; i < 6; ++i)
                for (unsigned int j = 0; j < 6; ++j)
                  {
                    const auto a =
                      SymmetricTensor<2, 3>::unrolled_to_component_indices(i);
                    const auto b =
                      SymmetricTensor<2, 3>::unrolled_to_component_indices(j);
                    p->response.tangent[a[0]][a[1]][b[0]][b[1]] = v[k++];
                  }
              p->response.converged = true;
              try
                {
                  p->material->load(pv->second.second);
                }
              catch (const std::exception &e)
                {
                  AssertThrow(false,
                              ExcMessage("checkpoint '" + directory +
                                         "': Gauss point " +
                                         std::to_string(p->info.q_point) +
                                         " of cell " + cell->id().to_string() +
                                         ": " + exception_text(e)));
                }
            }
        }
    solution.compress(VectorOperation::insert);
    ghosted_solution = solution;
    current_time     = s[1];
    step_number      = static_cast<unsigned int>(s[2]);
    next_dt          = s[3];
    // Time series and PVD records continue where they were.
    series_rows      = split_rows(series);
    step_rows        = split_rows(steps);
    summary_rows     = split_rows(summary);
    const auto names = split_rows(pvd_names);
    pvd_records.clear();
    for (std::size_t i = 0; i < pvd_times.size() && i < names.size(); ++i)
      pvd_records.emplace_back(pvd_times[i], names[i]);
    pcout << "resumed from '" << directory << "' at step " << step_number
          << ", t = " << current_time << std::endl;
  }
} // namespace femxdem::fem

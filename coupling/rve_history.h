#ifndef femxdem_coupling_rve_history_h
#define femxdem_coupling_rve_history_h

/**
 * @file
 * The RVE history of a Gauss point of a FEM x DEM run (`History points` of
 * the `dem rve` model): `<base>.tsv`, one row per committed load step in
 * soil-mechanics signs (compression positive, dem/conventions.h), strains
 * from the sample's state; and a particle/bond VTU `<base>_NNNN.vtu` of the
 * committed state every `Snapshot every` commits (coupling/rve_snapshot.h).
 *
 * Restart: a point loaded from a checkpoint at commit n keeps the rows and
 * snapshots up to n and drops later ones (a run killed past its checkpoint)
 * at its next commit, so that the files end as in an uninterrupted run.
 * Nothing is written or removed before that commit: a resume refused later
 * (another point's record, a rank's cell) leaves every file as it was.
 */

#include "dem/rve_state.h"

#include <Eigen/Dense>

#include <string>

namespace femxdem::coupling
{
  /** What a history row shows besides the DEM state itself. */
  struct RveHistoryValues
  {
    /** eq. 26 B_sigma (NaN where undefined) [-]. */
    double B_sigma = 0;
    /** Equivalent plastic strain eps_d^p [-]. */
    double eps_d_p = 0;
  };

  class RveHistoryWriter
  {
  public:
    /** No history for an empty @p base. */
    RveHistoryWriter(const std::string &base, unsigned int snapshot_every);

    bool
    active() const
    {
      return !base.empty();
    }

    /**
     * The state before the first commit (commit 0): its row starts the file
     * at the first commit (a fresh file then), not now, since a resumed run
     * constructs its points afresh and must keep the rows written before
     * its checkpoint. Its snapshot is written now.
     */
    void
    start(const dem::RveState    &state,
          const Eigen::Matrix3d  &strain_origin,
          const RveHistoryValues &values);

    /** Commit @p n of @p state: appends its row, and its snapshot every
     *  Snapshot every commits. */
    void
    commit(unsigned int            n,
           const dem::RveState    &state,
           const Eigen::Matrix3d  &strain_origin,
           const RveHistoryValues &values);

    /** The point was loaded from a checkpoint at commit @p n: the next
     *  commit trims the files to @p n first. */
    void
    resumed_at(unsigned int n);

  private:
    static std::string
    row(unsigned int            n,
        const dem::RveState    &state,
        const Eigen::Matrix3d  &strain_origin,
        const RveHistoryValues &values);

    /** Keeps the header and the rows up to commit @p last. */
    void
    trim(unsigned int last) const;

    /** Removes the snapshots of commits after @p last: those of an earlier,
     *  longer run in the same folder (a fresh run) or of a run killed past
     *  its checkpoint (a resume). */
    void
    remove_snapshots_after(unsigned int last) const;

    void
    snapshot(unsigned int n, const dem::RveState &state) const;

    std::string  base;
    unsigned int snapshot_every;
    /** Header and first row of a fresh file, until the first commit. */
    std::string  start_text;
    bool         trim_pending = false;
    unsigned int trim_at      = 0;
  };
} // namespace femxdem::coupling

#endif

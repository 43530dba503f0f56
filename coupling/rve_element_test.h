#ifndef femxdem_coupling_rve_element_test_h
#define femxdem_coupling_rve_element_test_h

/**
 * @file
 * The RVE mode (femxdem-rve): the entries of its .prm (contact model,
 * numerics, Sample, Element test, Degradation, Output), the preparation of
 * its sample (generated, from a text packing, or loaded from HDF5; compacted,
 * K0-loaded and bonded: dem/sample_generation.h), the element test's
 * settings, the eq-27 envelope (docs/model.md) and the writer of the time
 * series (soil-mechanics columns, compression positive, at the output edge:
 * dem/conventions.h). apps/rve_element_test/main.cc is the thin driver.
 */

#include <deal.II/base/parameter_handler.h>

#include "dem/conventions.h"
#include "dem/degradation_fits.h"
#include "dem/elastic_probe.h"
#include "dem/element_tests.h"
#include "dem/io/rve_state_hdf5.h"
#include "dem/io/write_atomically.h"
#include "dem/loading.h"
#include "dem/rve.h"
#include "fem/tsv_series.h"

#include <fstream>
#include <optional>
#include <ostream>
#include <string>

namespace femxdem::coupling
{
  /** Declares every entry of femxdem-rve's .prm. */
  void
  declare_rve_mode_parameters(dealii::ParameterHandler &prm);

  /** Checks that Output/Directory and the folders of Sample/Save sample and
   *  Save unbonded sample (if given) take files, before the (possibly long)
   *  preparation starts; throws naming the entry. */
  void
  check_rve_mode_outputs_writable(dealii::ParameterHandler &prm);

  /**
   * The sample of subsection Sample, prepared for @p parameters: generated
   * (periodic gas), read from a text packing, or loaded from a saved HDF5
   * file; compacted (to a target void ratio if one is given), K0-loaded,
   * bonded, and saved where Save sample / Save unbonded sample say. Reports
   * to @p log (progress lines every 10 s when @p report_progress).
   */
  dem::PeriodicRve
  prepare_rve_mode_sample(dealii::ParameterHandler &prm,
                          const dem::RveParameters &parameters,
                          std::ostream             &log,
                          bool                      report_progress);

  /** The element test of subsection "Element test". */
  dem::ElementTestSettings
  parse_element_test_settings(dealii::ParameterHandler &prm);

  /** The eq. 27 envelope of subsection Degradation, if one is given. */
  std::optional<dem::StrengthEnvelope>
  parse_strength_envelope(dealii::ParameterHandler &prm);

  /**
   * The RVE-mode time series: one row per output of the element test, named
   * columns with units (series.tsv). Written to <file>.part and renamed at
   * close(); a failed write (a full disk) removes the partial file and
   * throws naming it and the reason.
   */
  class RveSeriesWriter
  {
  public:
    /** Strains and plastic parts are measured from the state of @p start;
     *  elastic strains from @p moduli (dem/elastic_probe.h, AMBIG-8). */
    RveSeriesWriter(const std::string                          &file,
                    const dem::PeriodicRve                     &start,
                    const dem::ElasticModuli                   &moduli,
                    const std::optional<dem::StrengthEnvelope> &envelope);

    /** Continues a series whose rows so far are @p written (header
     *  included), measured from @p strain0 and the Love stress
     *  @p start_stress of its start (a resumed run). */
    RveSeriesWriter(const std::string                          &file,
                    const Eigen::Matrix3d                      &strain0,
                    const Eigen::Matrix3d                      &start_stress,
                    const dem::ElasticModuli                   &moduli,
                    const std::optional<dem::StrengthEnvelope> &envelope,
                    const std::string                          &written);

    /** The row of @p rve's current state, in stage @p stage. */
    void
    write(int stage, const dem::PeriodicRve &rve);

    /** Completes the file (the rename of <file>.part). */
    void
    close();

    /** The text written so far (flushed), for a checkpoint. */
    std::string
    text_so_far();

    const Eigen::Matrix3d &
    strain_origin() const
    {
      return strain0;
    }

    const Eigen::Matrix3d &
    start_stress() const
    {
      return stress0_tensor;
    }

  private:
    /** The columns of the series (fem/tsv_series.h): set by the first
     *  constructor, or at the first row of a resumed series. */
    std::vector<fem::SeriesColumn> columns;
    /** <file>.part until close(); a failed write (a full disk, a file-size
     *  limit) removes it and names it and the system's reason. */
    dem::AtomicOutputFile                out;
    Eigen::Matrix3d                      strain0;
    Eigen::Matrix3d                      stress0_tensor;
    dem::SoilStress                      stress0;
    dem::ElasticModuli                   moduli;
    std::optional<dem::StrengthEnvelope> envelope;
  };

  /**
   * What femxdem-rve --resume needs besides the RVE state to continue an
   * element test exactly where a checkpoint left it: the stage and its
   * progress, the strain origin, the probed moduli, the series so far and
   * the run's parameters (a resume with other parameters is refused).
   */
  struct RveModeCheckpoint
  {
    /** Checkpoints written so far by the run (1 for the first). */
    std::uint64_t      number = 0;
    std::size_t        stage  = 0; ///< index of the running stage
    dem::StageProgress progress;
    Eigen::Matrix3d    strain_origin  = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d    series_strain0 = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d    series_stress0 = Eigen::Matrix3d::Zero();
    dem::ElasticModuli moduli;
    std::string        series_text;
    std::string        parameters;
    /** The program that wrote it (its version text): a resume by another
     *  build would not continue exactly, and is refused. */
    std::string program;
  };

  /**
   * Writes checkpoint @p c of @p rve into @p directory (created): its series
   * text, then the RVE state with the rest as HDF5 attributes, renamed into
   * place last, so that a crash leaves the previous checkpoint readable; the
   * previous checkpoint's files are removed after.
   */
  void
  write_rve_mode_checkpoint(const std::string       &directory,
                            const dem::PeriodicRve  &rve,
                            const RveModeCheckpoint &c);

  /** The newest complete checkpoint in @p directory and its RVE state;
   *  throws naming the file when there is none or it is damaged. */
  std::pair<RveModeCheckpoint, dem::RveStateFileContents>
  read_rve_mode_checkpoint(const std::string &directory);

  /** How femxdem-rve runs its element test (run_rve_element_test()). */
  struct RveModeRunOptions
  {
    /** The .prm file, named in the refusal of a resume with other
     *  parameters. */
    std::string parameter_file;
    /** Continue from the newest checkpoint in <Output/Directory>/checkpoint
     *  instead of starting afresh. */
    bool resume = false;
    /** For tests of resume: after writing this many checkpoints (0: never)
     *  the process ends at once with exit code stopped_after_checkpoint,
     *  without unwinding, as an interrupted run would. */
    std::uint64_t stop_after_checkpoint = 0;
    /** The program's version text, bound into every checkpoint (a resume by
     *  another build is refused). */
    std::string program;
  };

  /** Exit code of a run stopped by RveModeRunOptions::stop_after_checkpoint. */
  constexpr int stopped_after_checkpoint = 75;

  /**
   * The element test of @p prm's subsections Element test, Degradation and
   * Output on the sample of subsection Sample, with @p parameters (parsed
   * from @p prm, whose output folders the caller has checked): the sample is
   * prepared (or the checkpoint read, when @p options.resume), its moduli
   * probed, every stage run with checkpoints every Output/Checkpoint every
   * steps, and <Output/Directory>/series.tsv written; progress and stage
   * summaries go to @p log. An earlier run's series is moved aside to
   * series.previous.tsv once the input is accepted. Throws on bad input and
   * on a stage that ends by its step budget.
   */
  void
  run_rve_element_test(dealii::ParameterHandler &prm,
                       dem::RveParameters        parameters,
                       const RveModeRunOptions  &options,
                       std::ostream             &log);
} // namespace femxdem::coupling

#endif

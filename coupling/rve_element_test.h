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
#include "dem/rve.h"

#include <fstream>
#include <optional>
#include <ostream>
#include <string>

namespace femxdem::coupling
{
  /** Declares every entry of femxdem-rve's .prm. */
  void
  declare_rve_mode_parameters(dealii::ParameterHandler &prm);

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

    /** The row of @p rve's current state, in stage @p stage. */
    void
    write(int stage, const dem::PeriodicRve &rve);

    /** Completes the file (the rename of <file>.part). */
    void
    close();

  private:
    /** A write failed (a full disk, a file-size limit): the partial file
     *  is removed and the error names it and the system's reason. */
    [[noreturn]] void
    fail();

    static constexpr const char *energy_columns[] = {
      "boundary_work (J)",
      "stored_energy (J)",
      "kinetic_energy (J)",
      "dissipated_sliding (J)",
      "dissipated_rolling (J)",
      "dissipated_twisting (J)",
      "dissipated_damping (J)",
      "dissipated_bond_breakage (J)",
      "dissipated_fire (J)",
      "energy_imbalance (J)"};
    std::string                          file;
    std::ofstream                        out;
    Eigen::Matrix3d                      strain0;
    dem::SoilStress                      stress0;
    dem::ElasticModuli                   moduli;
    std::optional<dem::StrengthEnvelope> envelope;
  };
} // namespace femxdem::coupling

#endif

#ifndef femxdem_benchmarks_sample_rve_h
#define femxdem_benchmarks_sample_rve_h

/**
 * @file
 * The benchmark programs' sample loader: a sample saved by femxdem-rve as an
 * engine with the sample's contact parameters and the engine's default
 * numerics, its forces and measurements refreshed.
 */

#include "dem/io/rve_state_hdf5.h"
#include "dem/rve.h"

#include <memory>
#include <string>

namespace femxdem::benchmarks
{
  inline std::unique_ptr<dem::PeriodicRve>
  load_sample_rve(const std::string &file)
  {
    dem::RveStateFileContents contents = dem::read_rve_state_hdf5(file);
    dem::RveParameters        parameters;
    parameters.contact = contents.parameters;
    auto rve = std::make_unique<dem::PeriodicRve>(parameters, contents.state);
    rve->refresh_measurements();
    return rve;
  }
} // namespace femxdem::benchmarks

#endif

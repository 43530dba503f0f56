// Google Benchmark of the network tangents of dem/contact_network.h on a
// prepared sample: the cost per RVE evaluation of 'Tangent = relaxed
// network' and 'contact stiffness' in FEM x DEM runs.
//   FEMXDEM_SAMPLE=apps/bvp/samples/sample_150.h5 femxdem-contact-network
#include "dem/contact_network.h"
#include "dem/io/rve_state_hdf5.h"
#include "dem/rve.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>

using namespace femxdem::dem;

namespace
{
  const PeriodicRve &
  sample_rve()
  {
    static std::unique_ptr<PeriodicRve> rve = [] {
      const char *file = std::getenv("FEMXDEM_SAMPLE");
      if (file == nullptr)
        throw std::runtime_error(
          "set FEMXDEM_SAMPLE to a sample saved by femxdem-rve");
      RveStateFileContents contents = read_rve_state_hdf5(file);
      RveParameters        parameters;
      parameters.contact = contents.parameters;
      auto r = std::make_unique<PeriodicRve>(parameters, contents.state);
      r->refresh_measurements();
      return r;
    }();
    return *rve;
  }
} // namespace

static void
relaxed_network(benchmark::State &state)
{
  const PeriodicRve &rve = sample_rve();
  for (auto _ : state)
    benchmark::DoNotOptimize(relaxed_contact_stiffness_tensor(rve));
  state.counters["particles"] = double(rve.state().particles.size());
}
BENCHMARK(relaxed_network)->Unit(benchmark::kMillisecond);

static void
contact_stiffness(benchmark::State &state)
{
  const PeriodicRve &rve = sample_rve();
  for (auto _ : state)
    benchmark::DoNotOptimize(contact_stiffness_tensor(rve));
}
BENCHMARK(contact_stiffness)->Unit(benchmark::kMillisecond);

// Google Benchmark of the network tangents of dem/contact_network.h on a
// prepared sample: the cost per RVE evaluation of 'Tangent = relaxed
// network' and 'contact stiffness' in FEM x DEM runs.
//   FEMXDEM_SAMPLE=apps/bvp/samples/sample_150.h5 femxdem-contact-network
#include "dem/contact_network.h"
#include "benchmarks/sample_rve.h"
#include "dem/rve.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <malloc.h>
#include <memory>
#include <stdexcept>

using namespace femxdem::dem;

namespace
{
  // Eigen's LDL^T allocates and frees temporaries of a few hundred KiB per
  // call. On the main thread glibc's defaults return them to the kernel
  // (mmap / heap trimming), so each call page-faults again: 9.4 ms instead
  // of 6.1 ms CPU for a dense 150-sphere RVE (2026-12-15). femxdem-bvp runs
  // the tangents on worker threads, whose arenas keep the memory: its page
  // faults did not change with the settings below (18,479 vs 18,512 on a
  // 12-iteration triaxial run). So the benchmark keeps the memory too, to
  // measure what the application sees; FEMXDEM_DEFAULT_MALLOC=1 measures
  // the main-thread defaults.
  bool
  keep_freed_memory()
  {
    if (std::getenv("FEMXDEM_DEFAULT_MALLOC") != nullptr)
      return false;
    return mallopt(M_MMAP_THRESHOLD, 256 << 20) == 1 &&
           mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1;
  }
  const bool tuned = keep_freed_memory();

  const PeriodicRve &
  sample_rve()
  {
    static std::unique_ptr<PeriodicRve> rve = [] {
      const char *file = std::getenv("FEMXDEM_SAMPLE");
      if (file == nullptr)
        throw std::runtime_error(
          "set FEMXDEM_SAMPLE to a sample saved by femxdem-rve");
      return femxdem::benchmarks::load_sample_rve(file);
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
  state.counters["particles"]       = double(rve.state().particles.size());
  state.counters["tuned_allocator"] = tuned ? 1. : 0.;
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

// The DEM step allocates nothing once the buffers have grown (STYLE 4): the
// global operator new is counted around a run of a sheared bonded sample.
#include "dem/rve.h"
#include "dem/sample_generation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace
{
  std::atomic<std::size_t> n_allocations{0};
}

void *
operator new(std::size_t size)
{
  ++n_allocations;
  if (void *p = std::malloc(size ? size : 1))
    return p;
  throw std::bad_alloc();
}

void
operator delete(void *p) noexcept
{
  std::free(p);
}

void
operator delete(void *p, std::size_t) noexcept
{
  std::free(p);
}

using namespace femxdem::dem;

TEST(PeriodicRve, StepsAllocateNothingInSteadyState)
{
  RveParameters parameters;
  GasParameters gas;
  gas.n_particles = 200;
  PeriodicRve rve(parameters, generate_periodic_gas(gas, parameters));
  ASSERT_TRUE(
    compact_isotropically(rve, 50e3, 1000., 0.02, 1e-2, 300000).converged);
  rve.install_bonds();
  CellControl control = CellControl::isotropic_stress(-50e3, 200.);
  control.mode[2]     = ComponentControl::strain_rate;
  control.target[2]   = -100.;
  rve.set_control(control);
  rve.run(5000); // warm-up: buffers reach their working size

  const std::size_t   before   = n_allocations.load();
  const std::uint64_t rebuilds = rve.state().n_rebuilds;
  rve.run(20000);
  EXPECT_GT(rve.state().n_rebuilds, rebuilds)
    << "the window must contain neighbour rebuilds";
  EXPECT_EQ(n_allocations.load() - before, 0u);
}

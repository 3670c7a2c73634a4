// Simulation::step as a whole allocates nothing on the heap once a run is under way:
// physics, waves, guidance, sensors, the plugin call, mixer, delay compensator, metrics,
// capsize monitor and telemetry rows. Counted through a replaced global operator new, which
// the dlopen'ed controller plugins resolve to as well. Bullet's own btAlignedAlloc calls
// malloc directly and is not counted here (its step allocates nothing either once the
// contact manifolds exist; bench_hull would show the cost if it did).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>

#include "usvsim/model.hpp"
#include "usvsim/simulation.hpp"

#include "support/alloc_counter.hpp"
#include "support/fixtures.hpp"

namespace fs = std::filesystem;

namespace {

class StepAllocation : public ::testing::TestWithParam<const char*> {};

TEST_P(StepAllocation, NoHeapAllocationAfterTheFirstSeconds) {
  usvsim_test::fixtures::use_build_plugins();
  const std::string ctrl = GetParam();
  // Current + sea state 4 exercises every force term and the wave sum; telemetry is on.
  auto spec = usvsim_test::fixtures::paper_scenario("current_waves", ctrl);
  spec.simulation.duration = 60.0;
  const fs::path out = fs::path(USVSIM_TEST_TMP) / ctrl;
  fs::remove_all(out);
  usvsim::RunOptions ro;
  ro.out_dir = out;
  usvsim::Simulation sim(usvsim::compile(spec), ro);
  // The first seconds open the telemetry file and size the buffers.
  sim.advance_to(5.0);
  ASSERT_FALSE(sim.done());
  const long before = g_allocs.load();
  ASSERT_GT(before, 0) << "the counter does not see the allocations of compile() and the setup";
  sim.advance_to(50.0);  // 4500 physics steps, 900 controller ticks, 900 telemetry rows
  const long during = g_allocs.load() - before;
  ASSERT_FALSE(sim.done()) << "the run ended early";
  EXPECT_EQ(during, 0) << during << " heap allocations in 45 s of " << ctrl;
  const auto r = sim.finish();
  EXPECT_FALSE(r.failed) << r.failure_reason;
}

INSTANTIATE_TEST_SUITE_P(Controllers, StepAllocation, ::testing::Values("adrc", "pid"));

}  // namespace

// The real-time rule of the core: after construction, stepping allocates nothing.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "brain_fixtures.hpp"
#include "klopfdog/core/network.hpp"
#include "klopfdog/core/period_sampler.hpp"

using klopfdog::core::Model;

namespace {
// Keeps the compiler from eliding an allocation it can see is unused.
void escape(void* pointer) { asm volatile("" : : "g"(pointer) : "memory"); }
}  // namespace

TEST(NoAllocation, CounterSeesAnAllocation) {
  klopfdog::test::AllocationScope scope;
  auto* vector = new std::vector<int>(100);
  escape(vector);
  delete vector;
  EXPECT_GE(scope.count(), 1) << "operator new is counted";
  // In every build, the asan preset's included (through ASan's malloc hook).
  ASSERT_TRUE(klopfdog::test::counts_malloc()) << "malloc is NOT counted in this build: only operator new is";
  const long before = scope.count();
  void* block = std::malloc(64);
  escape(block);
  std::free(block);
  EXPECT_EQ(scope.count(), before + 1) << "malloc is counted";
  klopfdog::test::ThreadAllocationScope on_this_thread;
  block = std::calloc(4, 16);
  escape(block);
  block = std::realloc(block, 4096);
  escape(block);
  std::free(block);
  EXPECT_EQ(on_this_thread.count(), 2) << "calloc and realloc are counted, on the thread that made them";
}

TEST(NoAllocation, HundredThousandStepsAllocateNothing) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    const auto config = klopfdog::test::natural_training_brain(model);
    klopfdog::core::Network network(config);
    klopfdog::core::PeriodSampler sampler(config.period_ms, 7);
    std::mt19937 random(3);
    std::vector<double> inputs(7 * 1024);
    for (double& value : inputs) value = random() % 4 == 0 ? 1.0 : 0.0;
    long selected = 0, sampled_steps = 0;
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(false);
#endif
    klopfdog::test::AllocationScope scope;
    for (int t = 0; t < 100000; ++t) {
      const std::span<const double> frame(&inputs[static_cast<std::size_t>(t % 1024) * 7], 7);
      if (sampler.feed(static_cast<std::int64_t>(t) * 32000, frame)) {
        selected += network.step(sampler.sample()) + 1;
        ++sampled_steps;
      }
      selected += network.step(frame) + 1;
    }
    const long allocations = scope.count();
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(true);
#endif
    EXPECT_EQ(allocations, 0) << model_name(model);
    EXPECT_GT(selected, 0);
    // The work was done: the sampler closed a period every period_ms of the frames' utime (32 ms a frame).
    EXPECT_NEAR(static_cast<double>(sampled_steps), 100000.0 * 32.0 / config.period_ms, 1.0);
  }
}

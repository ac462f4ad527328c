// The HAL frame path on the real simulated backend allocates nothing after start,
// except inside two library calls that offer no way to hand them memory (named below).
#include <gtest/gtest.h>

#include "../support/allocation_counter.hpp"
#include "sim_body_fixture.hpp"

using namespace klopfdog;

namespace {
// A session's worth of frames: walking, sitting, standing, with trainer presses;
// 16 runs of 1.5 s of simulated time.
const long kSessionUpdates = 16 * test::RunningBody::updates_in_s(1.5);

long allocations_over_a_session(test::RunningBody& dog) {
  const long updates_before = dog.updates_read;
  dog.forget();
  test::AllocationScope scope;
  const actions::Action plan[] = {actions::kForward, actions::kSit, actions::kStand, actions::kBackward};
  for (int round = 0; round < 2; ++round) {
    for (const auto action : plan) {
      dog.body.trainer().press(hal::TouchSensor::kBackFront);
      dog.run_s(1.5, action);
      dog.body.trainer().release(hal::TouchSensor::kBackFront);
      dog.run_s(1.5);
    }
  }
  const long allocations = scope.count();
  // The work counted: every update read, the presses felt, the plan's actions done.
  EXPECT_EQ(dog.updates_read - updates_before, kSessionUpdates);
  EXPECT_TRUE(dog.was_ever_on(hal::Stimulus::kBackFront));
  EXPECT_GE(dog.count(actions::EventKind::kStarted, actions::kSit), 2);
  EXPECT_GE(dog.count(actions::EventKind::kStarted, actions::kBackward), 2);
  return allocations;
}
}  // namespace

TEST(SimBodyNoAllocation, PhysicsMotionActionsAndStimuliAllocateNothing) {
  sim::SimBodyConfig config;
  config.camera = false;
  test::RunningBody dog(config);
  dog.events.reserve(4096);
  dog.run_s(2.0, actions::kForward);  // warm-up
  EXPECT_EQ(allocations_over_a_session(dog), 0);
}

TEST(SimBodyNoAllocation, ASkippedCameraFrameAllocatesNothing) {
  test::RunningBody dog;  // camera on; the ball is hidden, so every render is skipped
  dog.events.reserve(4096);
  dog.run_s(2.0, actions::kForward);
  const int renders_before = dog.body.ground_truth().renders;
  EXPECT_EQ(allocations_over_a_session(dog), 0);
  EXPECT_EQ(dog.body.ground_truth().renders, renders_before);
}

// The dog falling over on the update path, the fault and its reason set, allocates
// nothing either.
TEST(SimBodyNoAllocation, AFallAllocatesNothing) {
  sim::SimBodyConfig config;
  config.camera = false;
  config.fall_tilt_cos = 2.0;  // upright already counts as fallen: the first update falls
  sim::SimBody body(config);
  ASSERT_TRUE(body.configure().ok());
  ASSERT_TRUE(body.start().ok());
  hal::SensorUpdate update;
  test::AllocationScope scope;
  const bool read = body.read_update(update);
  const long allocations = scope.count();
  ASSERT_TRUE(read);
  ASSERT_EQ(body.health(), hal::Health::kFault);
  EXPECT_EQ(body.fault(), "the dog has fallen over");
  EXPECT_EQ(allocations, 0);
}

// With the ball in view, two library calls still allocate on every camera frame:
// - Mesa llvmpipe inside CameraRenderer::render (glFinish flushes, and each drawn
//   primitive allocates a bin; about 10 per frame);
// - cv::connectedComponentsWithStats inside BallDetector::detect (its union-find
//   table and per-label statistics; about 25 per frame).
// Neither takes caller memory. The bound checks nothing else allocates and nothing grows.
TEST(SimBodyNoAllocation, ARenderedCameraFrameAllocatesOnlyInsideMesaAndConnectedComponents) {
  test::RunningBody dog;
  dog.events.reserve(4096);
  dog.body.trainer().show_ball_in_front(0.4, 0.0, 0.2);
  dog.run_s(3.0);  // warm-up: Mesa compiles its shaders on the first frames
  const int renders_before = dog.body.ground_truth().renders;
  const long updates_before = dog.updates_read;
  test::AllocationScope scope;
  // The trainer moves the ball a little every update: a standing dog at rest would
  // otherwise see one view again and again, and nothing would be rendered.
  const int updates = test::RunningBody::updates_in_s(10.0);
  for (int i = 0; i < updates; ++i) {
    dog.body.trainer().show_ball_in_front(0.4, 0.0005 * (i % 40), 0.2);
    dog.run_s(0.032);
  }
  EXPECT_EQ(dog.updates_read - updates_before, updates);
  const long allocations = scope.count();
  const int renders = dog.body.ground_truth().renders - renders_before;
  ASSERT_GT(renders, 250);
  EXPECT_LE(allocations, static_cast<long>(renders) * 45)
      << allocations << " allocations over " << renders << " renders";
  std::printf("allocations per rendered frame: %.1f\n", static_cast<double>(allocations) / renders);
}

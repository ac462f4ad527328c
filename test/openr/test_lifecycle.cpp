// The objects' lifecycle, flow control and start-up order on the host stand-in.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "emulated_dog.hpp"

using namespace klopfdog;
using openr_host::CallKind;

namespace {

std::vector<CallKind> lifecycle_calls(const openr_host::Runtime& runtime) {
  std::vector<CallKind> kinds;
  for (const auto& call : runtime.calls()) {
    if (call.kind == CallKind::kInit || call.kind == CallKind::kStart || call.kind == CallKind::kStop ||
        call.kind == CallKind::kDestroy) {
      kinds.push_back(call.kind);
    }
  }
  return kinds;
}

long first_index(const openr_host::Runtime& runtime, CallKind kind, int joint = -2) {
  const auto& calls = runtime.calls();
  for (std::size_t i = 0; i < calls.size(); ++i) {
    if (calls[i].kind == kind && (joint == -2 || calls[i].joint == joint)) return static_cast<long>(i);
  }
  return -1;
}

}  // namespace

TEST(OpenrLifecycle, InitStartStopDestroyInOpenrOrder) {
  test::EmulatedDog dog;
  dog.run_s(0.5);
  dog.runtime.shutdown();
  EXPECT_EQ(lifecycle_calls(dog.runtime),
            (std::vector<CallKind>{CallKind::kInit, CallKind::kStart, CallKind::kStop, CallKind::kDestroy}));
  EXPECT_EQ(dog.runtime.object("KlopfBody"), nullptr);
}

TEST(OpenrFlowControl, NoSensorFrameArrivesWithoutAssertReady) {
  test::EmulatedDog dog({.boot = false});
  dog.runtime.init();  // DoInit registers and wires, but only DoStart asserts ready
  auto* body = dynamic_cast<KlopfBody*>(dog.runtime.object("KlopfBody"));
  ASSERT_NE(body, nullptr);
  for (int i = 0; i < 10; ++i) dog.runtime.cycle();
  EXPECT_EQ(body->sensor_frames(), 0);
  EXPECT_EQ(dog.runtime.sensor_frames_withheld(), 10);

  dog.runtime.start();
  for (int i = 0; i < 20; ++i) dog.runtime.cycle();
  EXPECT_EQ(body->sensor_frames(), 20);  // each Notify asserts ready again: one frame per cycle
  EXPECT_EQ(dog.runtime.sensor_frames_withheld(), 10);

  dog.runtime.stop();  // DoStop deasserts
  for (int i = 0; i < 10; ++i) dog.runtime.cycle();
  EXPECT_EQ(body->sensor_frames(), 20);
  EXPECT_EQ(dog.runtime.sensor_frames_withheld(), 20);
}

TEST(OpenrFlowControl, OneCommandBufferPerReadyKeepsTheEffectorFed) {
  test::EmulatedDog dog;
  dog.run_s(10.0);
  const long cycles = static_cast<long>(dog.runtime.cycles());
  // The first buffer goes out with the first frame; then one per Ready, one per cycle.
  EXPECT_NEAR(dog.body->command_buffers(), cycles, 1);
  EXPECT_LE(dog.runtime.effector_underruns(), 1);  // only the very first cycle, before any pose was known
  EXPECT_EQ(dog.body->link().latest_health().command_underruns, 0);
}

TEST(OpenrStartUp, MotorPowerThenJointGainsInOrderWhileHoldingTheFoundPose) {
  test::EmulatedDog dog;
  const sim::JointAngles found = dog.world.sensors().reading.joint_angles_rad;
  dog.run_s(0.25);  // power and gains only: the dog must not have moved
  for (int j = 0; j < ers7::kJointCount; ++j) {
    EXPECT_NEAR(dog.world.sensors().reading.joint_angles_rad[static_cast<std::size_t>(j)],
                found[static_cast<std::size_t>(j)], 0.05)
        << ers7::kJointNames[j];
  }
  dog.run_until_running();
  ASSERT_EQ(dog.body->state(), openr::kRunning);

  const auto& runtime = dog.runtime;
  const long power_on = first_index(runtime, CallKind::kMotorPowerOn);
  const long first_buffer = first_index(runtime, CallKind::kCommandBuffer);
  ASSERT_GE(power_on, 0);
  ASSERT_GE(first_buffer, 0);
  long previous_enable = -1;
  const int order[] = {0, 1,  2,  3,  4,  5,  6,  7,  8,
                       9, 10, 11, 12, 13, 14, 15, 16, 17};  // legs first, then head, tail, mouth
  for (const int joint : order) {
    const long set = first_index(runtime, CallKind::kSetJointGain, joint);
    const long enable = first_index(runtime, CallKind::kEnableJointGain, joint);
    ASSERT_GE(set, 0) << ers7::kJointNames[joint];
    ASSERT_GE(enable, 0) << ers7::kJointNames[joint];
    EXPECT_LT(power_on, enable) << "motor power before the gains of " << ers7::kJointNames[joint];
    // SetJointGain on a disabled gain sets nothing (Level2 Reference Guide): enable first.
    EXPECT_LT(enable, set) << "enabling before the gain values of " << ers7::kJointNames[joint];
    EXPECT_LT(first_buffer, enable) << "a holding command is queued before " << ers7::kJointNames[joint]
                                    << " engages";
    EXPECT_GT(enable, previous_enable) << ers7::kJointNames[joint] << " out of order";
    previous_enable = enable;
  }
  // A leg group per cycle: the last gain goes on five cycles after the first.
  const auto& calls = runtime.calls();
  EXPECT_EQ(calls[static_cast<std::size_t>(first_index(runtime, CallKind::kEnableJointGain, 17))].cycle -
                calls[static_cast<std::size_t>(first_index(runtime, CallKind::kEnableJointGain, 0))].cycle,
            5);
  EXPECT_TRUE(runtime.power().motor_power);
}

// The on-robot body's safety rules on their own (robot/openr/safety.hpp): the fall detector,
// the nearest key pose, the ramp and the power limits. They need no OPEN-R and no simulator,
// so they also run as a 32-bit program, as on the dog (test/m32).
#include <gtest/gtest.h>

#include <cmath>

#include "safety.hpp"

using namespace klopfdog;
using namespace klopfdog::openr;

namespace {
constexpr double kG = 9.81;
}

TEST(FallDetector, TwelveTiltedSamplesMakeAFall) {
  FallDetector detector;
  for (int i = 0; i < FallDetector::kFallSamples - 1; ++i)
    EXPECT_FALSE(detector.add_sample(kG, 0.0, 0.0)) << i;
  EXPECT_TRUE(detector.add_sample(kG, 0.0, 0.0));
  EXPECT_TRUE(detector.fallen());
}

TEST(FallDetector, AnUprightSampleStartsTheCountAgain) {
  FallDetector detector;
  for (int i = 0; i < FallDetector::kFallSamples - 1; ++i) detector.add_sample(0.0, kG, 0.0);
  detector.add_sample(0.0, 0.0, kG);
  for (int i = 0; i < FallDetector::kFallSamples - 1; ++i)
    EXPECT_FALSE(detector.add_sample(0.0, kG, 0.0)) << i;
  EXPECT_TRUE(detector.add_sample(0.0, kG, 0.0));
}

TEST(FallDetector, WeakForceSaysNothingAndUprightForASecondRecovers) {
  FallDetector detector;
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(detector.add_sample(1.0, 1.0, 0.0)) << "free fall is no tilt";
  for (int i = 0; i < FallDetector::kFallSamples; ++i) detector.add_sample(-kG, 0.0, 0.0);
  ASSERT_TRUE(detector.fallen());
  for (int i = 0; i < FallDetector::kUprightSamples - 1; ++i) detector.add_sample(0.0, 0.0, kG);
  EXPECT_FALSE(detector.upright_again());
  detector.add_sample(0.0, 0.0, kG);
  EXPECT_TRUE(detector.upright_again());
  EXPECT_TRUE(detector.fallen()) << "fallen until reset";
  detector.reset();
  EXPECT_FALSE(detector.fallen());
}

TEST(SafetyPoses, NearestKeyPoseOfEachPostureIsItself) {
  const motion::KeyPose poses[3] = {motion::kPoseStand, motion::kPoseSit, motion::kPoseLie};
  for (motion::KeyPose pose : poses) {
    const motion::Pose joints = motion::key_pose(pose);
    EXPECT_EQ(nearest_key_pose(joints.joints), pose);
  }
  EXPECT_EQ(motion_holding(motion::kPoseSit), motion::kSit);
  EXPECT_EQ(motion_holding(motion::kPoseLie), motion::kLie);
  EXPECT_EQ(motion_holding(motion::kPoseStand), motion::kStand);
  EXPECT_EQ(motion_holding(motion::kPoseCrouch), motion::kStand);
}

TEST(SafetyPoses, RampMovesEachJointByAtMostTheStep) {
  double current[ers7::kJointCount] = {};
  double target[ers7::kJointCount];
  for (int j = 0; j < ers7::kJointCount; ++j) target[j] = (j % 2 ? 0.25 : -0.25);
  int steps = 0;
  while (!ramp_toward(current, target, 0.1)) {
    ++steps;
    ASSERT_LT(steps, 10);
  }
  EXPECT_EQ(steps, 2);
  for (int j = 0; j < ers7::kJointCount; ++j) EXPECT_DOUBLE_EQ(current[j], target[j]) << j;
}

TEST(PowerLimits, TheDefaults) {
  const PowerLimits limits = default_power_limits();
  EXPECT_EQ(limits.battery_low_percent, 20);
  EXPECT_EQ(limits.battery_critical_percent, 10);
  EXPECT_NEAR(limits.over_temperature_c, 60.0, 1e-9);
}

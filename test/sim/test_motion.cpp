// The motion module on its own: limits, smoothness and the route between motions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "klopfdog/robot/motion.hpp"

namespace klopfdog::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool within_limits(const double targets[ers7::kJointCount], int* bad_joint) {
  for (int j = 0; j < ers7::kJointCount; ++j) {
    const double low = ers7::kJointLimits[j].min_deg * kPi / 180.0 - 1e-12;
    const double high = ers7::kJointLimits[j].max_deg * kPi / 180.0 + 1e-12;
    if (targets[j] < low || targets[j] > high) {
      *bad_joint = j;
      return false;
    }
  }
  return true;
}

double largest_step(const double a[ers7::kJointCount], const double b[ers7::kJointCount]) {
  double largest = 0.0;
  for (int j = 0; j < ers7::kJointCount; ++j) largest = std::max(largest, std::fabs(a[j] - b[j]));
  return largest;
}

// Runs `from` until settled or running, then requests `to` and runs 6 s more,
// checking limits and smoothness on every frame.
double sweep(Motion from, Motion to) {
  MotionGenerator generator(from);
  double previous[ers7::kJointCount];
  double targets[ers7::kJointCount];
  generator.next_frame(previous);
  double largest = 0.0;
  for (int frame = 0; frame < 1000; ++frame) {
    if (frame == 250) generator.request(to);
    generator.next_frame(targets);
    int bad = -1;
    EXPECT_TRUE(within_limits(targets, &bad))
        << motion_name(from) << "->" << motion_name(to) << " joint " << bad;
    largest = std::max(largest, largest_step(previous, targets));
    std::copy(targets, targets + ers7::kJointCount, previous);
  }
  return largest;
}

TEST(Motion, EveryTransitionStaysInLimitsAndSmooth) {
  double largest = 0.0;
  for (int from = 0; from < kMotionCount; ++from)
    for (int to = 0; to < kMotionCount; ++to) largest = std::max(largest, sweep(Motion(from), Motion(to)));
  std::printf("largest per-frame change over all transitions: %.4f rad\n", largest);
  EXPECT_LE(largest, kMaxFrameChangeRad);
}

TEST(Motion, KeyPosesAreInsideTheLimitsWithoutClamping) {
  for (int p = 0; p < kKeyPoseCount; ++p) {
    const Pose pose = key_pose(KeyPose(p));
    for (int j = 0; j < ers7::kJointCount; ++j)
      EXPECT_NE(pose.joints[j], clamp_to_limit(j, pose.joints[j] + 10.0)) << "pose " << p << " joint " << j;
  }
}

TEST(Motion, InverseKinematicsInvertsForwardKinematics) {
  for (int leg = 0; leg < ers7::kLegCount; ++leg) {
    double rotor = 0.0;
    double knee = 0.0;
    ASSERT_TRUE(leg_inverse_kinematics(leg, 0.02, 0.11, &rotor, &knee));
    double u = 0.0;
    double w = 0.0;
    leg_forward_kinematics(leg, rotor, knee, &u, &w);
    EXPECT_NEAR(u, 0.02, 1e-9);
    EXPECT_NEAR(w, 0.11, 1e-9);
  }
  double rotor = 0.0;
  double knee = 0.0;
  EXPECT_FALSE(leg_inverse_kinematics(0, 0.2, 0.2, &rotor, &knee));
}

TEST(Motion, PosturesSettleAndWalksRun) {
  for (int m = 0; m < kMotionCount; ++m) {
    MotionGenerator generator(kStand);
    generator.request(Motion(m));
    double targets[ers7::kJointCount];
    for (int frame = 0; frame < 500; ++frame) generator.next_frame(targets);
    const bool walk = m == kWalkForward || m == kWalkBackward;
    EXPECT_EQ(generator.phase(), walk ? kRunning : kSettled) << motion_name(Motion(m));
    EXPECT_EQ(generator.current(), Motion(m));
    EXPECT_NEAR(generator.time_in_motion_s(), 500 * kFrameSeconds, 1e-9);
  }
}

TEST(Motion, SittingDogStandsBeforeItWalks) {
  MotionGenerator generator(kSit);
  generator.request(kWalkForward);
  const Pose stand = key_pose(kPoseStand);
  double targets[ers7::kJointCount];
  bool passed_stand = false;
  for (int frame = 0; frame < 500; ++frame) {
    generator.next_frame(targets);
    if (largest_step(targets, stand.joints) < 1e-12) passed_stand = true;
    if (generator.walking()) {
      EXPECT_TRUE(passed_stand) << "the gait began before the stand pose, frame " << frame;
      EXPECT_EQ(generator.last_key_pose(), kPoseStand);
      return;
    }
    EXPECT_EQ(generator.phase(), kTransitioning);
  }
  FAIL() << "never started walking";
}

TEST(Motion, LeavingAWalkWindsDownToStandFirst) {
  MotionGenerator generator(kWalkForward);
  double targets[ers7::kJointCount];
  for (int frame = 0; frame < 200; ++frame) generator.next_frame(targets);
  generator.request(kSit);
  const Pose stand = key_pose(kPoseStand);
  bool passed_stand = false;
  for (int frame = 0; frame < 500 && !generator.settled(); ++frame) {
    generator.next_frame(targets);
    if (largest_step(targets, stand.joints) < 1e-12) passed_stand = true;
    if (generator.last_key_pose() == kPoseSitHalf) {
      EXPECT_TRUE(passed_stand);
    }
  }
  EXPECT_TRUE(generator.settled());
  EXPECT_TRUE(passed_stand);
}

TEST(Motion, SitToLieGoesThroughStand) {
  MotionGenerator generator(kSit);
  generator.request(kLie);
  double targets[ers7::kJointCount];
  bool reached_stand = false;
  for (int frame = 0; frame < 1000 && !generator.settled(); ++frame) {
    generator.next_frame(targets);
    if (generator.last_key_pose() == kPoseStand) reached_stand = true;
  }
  EXPECT_TRUE(generator.settled());
  EXPECT_TRUE(reached_stand);
}

TEST(Motion, StandPoseIsTheGaitAtZeroStride) {
  MotionGenerator generator(kStand);
  double targets[ers7::kJointCount];
  generator.next_frame(targets);
  const Pose stand = key_pose(kPoseStand);
  EXPECT_LT(largest_step(targets, stand.joints), 1e-12);
  EXPECT_TRUE(generator.settled());
}

}  // namespace
}  // namespace klopfdog::motion

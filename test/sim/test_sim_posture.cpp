// Standing, sitting, lying and standing up again, on the real ODE dog.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim_fixtures.hpp"

namespace klopfdog::sim::testing {
namespace {

constexpr double kRearX = -0.1;  // the torso's rear edge, torso frame

TEST(SimModel, MassIsTheErs7s) {
  DrivenDog dog;
  EXPECT_NEAR(dog.world.total_mass_kg(), ers7::kMass, 0.03);
}

TEST(SimModel, ServosTrackTheStandPose) {
  DrivenDog dog;
  dog.run(0.5);
  const WorldSample& now = dog.world.sensors();
  const auto stand = motion::key_pose(motion::kPoseStand);
  for (int j = 0; j < ers7::kJointCount; ++j)
    EXPECT_NEAR(now.reading.joint_angles_rad[j], stand.joints[j], 0.08) << ers7::kJointNames[j];
}

TEST(SimModel, JointSignsPutTheLyingPawsWhereTheMotionModuleSays) {
  // Lying, the front paws reach forward and the hind legs stretch back (motion.hpp's
  // sign conventions); a flipped rotor or knee would put them under the body.
  DrivenDog dog(motion::kLie);
  dog.run(1.0);
  const WorldSample& now = dog.world.sensors();
  for (int leg = 0; leg < ers7::kLegCount; ++leg) {
    const Vec3 paw = in_torso_frame(now, now.paw_positions[leg]);
    const bool front = leg < ers7::kLeftBack;
    const bool left = leg == ers7::kLeftFront || leg == ers7::kLeftBack;
    EXPECT_NEAR(paw.x, front ? 0.195 : -0.195, 0.02) << "paw " << leg;
    EXPECT_GT(left ? paw.y : -paw.y, ers7::kShoulderLateral) << "paw " << leg << " abducted outward";
  }
}

// The mouth and the tail are kinematic: their angles follow the targets at the small
// servo's 6 rad/s (no body, no gravity), a limp one stays put; the neck's pan and nod
// (one universal joint) turn the camera as the two hinges did.
TEST(SimModel, KinematicTailAndMouthFollowAtServoSpeedAndTheNeckTurnsTheCamera) {
  DrivenDog dog;
  dog.run(0.5);
  const JointAngles before = dog.world.sensors().reading.joint_angles_rad;
  JointAngles targets = before;
  targets[ers7::kTailPan] = 0.6;
  targets[ers7::kMouth] = -0.5;
  targets[ers7::kNeckPan] = 0.5;
  dog.world.set_joint_targets(targets);
  dog.world.step_frame();
  // One 8 ms frame at 6 rad/s: 48 mrad at the most.
  EXPECT_NEAR(dog.world.sensors().reading.joint_angles_rad[ers7::kTailPan], before[ers7::kTailPan] + 0.048,
              1e-9);
  EXPECT_NEAR(dog.world.sensors().reading.joint_angles_rad[ers7::kMouth], before[ers7::kMouth] - 0.048, 1e-9);
  for (int i = 0; i < 40; ++i) dog.world.step_frame();
  const WorldSample& now = dog.world.sensors();
  EXPECT_DOUBLE_EQ(now.reading.joint_angles_rad[ers7::kTailPan], 0.6);
  EXPECT_DOUBLE_EQ(now.reading.joint_angles_rad[ers7::kMouth], -0.5);
  EXPECT_NEAR(now.reading.joint_angles_rad[ers7::kNeckPan], 0.5, 0.05);
  const double heading = std::atan2(now.camera.forward.y, now.camera.forward.x) -
                         std::atan2(now.torso.rotation[3], now.torso.rotation[0]);
  EXPECT_NEAR(heading, 0.5, 0.08) << "the camera looks where the neck pans";
  dog.world.set_joint_limp(ers7::kTailPan, true);
  targets[ers7::kTailPan] = -0.6;
  dog.world.set_joint_targets(targets);
  for (int i = 0; i < 10; ++i) dog.world.step_frame();
  EXPECT_DOUBLE_EQ(dog.world.sensors().reading.joint_angles_rad[ers7::kTailPan], 0.6)
      << "a limp tail stays put";
}

TEST(SimPosture, StandsSixtySecondsWithoutFalling) {
  DrivenDog dog;
  const double start_height = dog.world.sensors().torso.position.z;
  double lowest = 1.0;
  double least_upright = 1.0;
  dog.run(60.0, [&](const WorldSample& f) {
    lowest = std::min(lowest, f.torso.position.z);
    least_upright = std::min(least_upright, uprightness(f));
  });
  const WorldSample& end = dog.world.sensors();
  std::printf("stand: start height %.3f m, lowest %.3f m, least upright %.4f, moved %.4f m\n", start_height,
              lowest, least_upright, std::hypot(end.torso.position.x, end.torso.position.y));
  EXPECT_GT(start_height, 0.12);
  EXPECT_GT(lowest, start_height - 0.02);
  EXPECT_GT(least_upright, 0.98);
  EXPECT_LT(std::hypot(end.torso.position.x, end.torso.position.y), 0.05);
  for (int leg = 0; leg < ers7::kLegCount; ++leg) EXPECT_TRUE(end.reading.paw_contact[leg]) << "paw " << leg;
}

TEST(SimPosture, SitLowersTheRearHoldsStillAndStandsUpAgain) {
  DrivenDog dog;
  dog.run(1.0);
  const double standing_rear = torso_point_height(dog.world.sensors(), kRearX, 0.0);
  const double standing_front = torso_point_height(dog.world.sensors(), -kRearX, 0.0);
  dog.generator.request(motion::kSit);
  dog.run(4.0);
  ASSERT_TRUE(dog.generator.settled());
  const WorldSample sat = dog.world.sensors();
  const double sitting_rear = torso_point_height(sat, kRearX, 0.0);
  const double sitting_front = torso_point_height(sat, -kRearX, 0.0);
  std::printf("sit: rear %.3f -> %.3f m, front %.3f -> %.3f m, pitch %.1f deg\n", standing_rear, sitting_rear,
              standing_front, sitting_front, pitch(sat) * 180 / 3.14159265);
  EXPECT_LT(sitting_rear, standing_rear - 0.04);
  EXPECT_GT(sitting_front, standing_front - 0.03);
  EXPECT_GT(pitch(sat), 0.25);

  double largest_drift = 0.0;  // holds still: the torso stays put for 5 s of sitting
  dog.run(5.0, [&](const WorldSample& f) {
    const double dx = f.torso.position.x - sat.torso.position.x;
    const double dy = f.torso.position.y - sat.torso.position.y;
    const double dz = f.torso.position.z - sat.torso.position.z;
    largest_drift = std::max(largest_drift, std::sqrt(dx * dx + dy * dy + dz * dz));
  });
  EXPECT_LT(largest_drift, 0.01);

  dog.generator.request(motion::kStand);
  dog.run(3.0);
  ASSERT_TRUE(dog.generator.settled());
  const WorldSample stood = dog.world.sensors();
  EXPECT_NEAR(torso_point_height(stood, kRearX, 0.0), standing_rear, 0.015);
  EXPECT_GT(uprightness(stood), 0.98);
}

TEST(SimPosture, LiesDownAndGetsUpAgain) {
  DrivenDog dog;
  dog.run(1.0);
  const double standing_height = dog.world.sensors().torso.position.z;
  dog.generator.request(motion::kLie);
  double least_upright = 1.0;
  dog.run(5.0, [&](const WorldSample& f) { least_upright = std::min(least_upright, uprightness(f)); });
  ASSERT_TRUE(dog.generator.settled());
  const double lying_height = dog.world.sensors().torso.position.z;
  dog.generator.request(motion::kStand);
  dog.run(4.0, [&](const WorldSample& f) { least_upright = std::min(least_upright, uprightness(f)); });
  std::printf("lie: torso %.3f -> %.3f -> %.3f m, least upright %.3f\n", standing_height, lying_height,
              dog.world.sensors().torso.position.z, least_upright);
  EXPECT_LT(lying_height, 0.07);
  EXPECT_GT(least_upright, 0.9);
  EXPECT_NEAR(dog.world.sensors().torso.position.z, standing_height, 0.015);
}

TEST(SimPosture, StartsLyingWhenPlacedLying) {
  DrivenDog dog(motion::kLie);
  dog.run(2.0);
  EXPECT_LT(dog.world.sensors().torso.position.z, 0.07);
  EXPECT_GT(uprightness(dog.world.sensors()), 0.97);
}

}  // namespace
}  // namespace klopfdog::sim::testing

// A dog at rest is not integrated: it rests only when nothing moves it, stays exactly
// put while it rests, and moves again on new targets, a limp joint or a wall.
#include <gtest/gtest.h>

#include "sim_fixtures.hpp"

namespace klopfdog::sim::testing {
namespace {

// Frames until the world says it is at rest, or -1 within `limit_s`.
int frames_until_rest(DrivenDog& dog, double limit_s) {
  const int limit = static_cast<int>(limit_s / motion::kFrameSeconds);
  for (int i = 1; i <= limit; ++i) {
    dog.frame();
    if (dog.world.at_rest()) return i;
  }
  return -1;
}

TEST(SimRest, AStandingDogComesToRestAndStaysExactlyPut) {
  DrivenDog dog;
  const int frames = frames_until_rest(dog, 1.0);
  ASSERT_GT(frames, 0) << "a standing dog never came to rest in 1 s";
  EXPECT_GE(frames, 12) << "rest needs a whole window of stillness";
  const WorldSample rested = dog.world.sensors();
  const double time_at_rest = dog.world.time_s();
  dog.run(5.0);
  const WorldSample& later = dog.world.sensors();
  EXPECT_TRUE(dog.world.at_rest());
  EXPECT_EQ(dog.world.resting_frames(), 625);
  EXPECT_NEAR(dog.world.time_s() - time_at_rest, 5.0, 1e-9);
  for (int j = 0; j < ers7::kJointCount; ++j)
    EXPECT_EQ(later.reading.joint_angles_rad[j], rested.reading.joint_angles_rad[j]);
  EXPECT_EQ(later.torso.position.x, rested.torso.position.x);
  EXPECT_EQ(later.torso.position.z, rested.torso.position.z);
  for (int leg = 0; leg < ers7::kLegCount; ++leg)
    EXPECT_TRUE(later.reading.paw_contact[leg]) << "paw " << leg;
  // A resting body feels gravity only.
  EXPECT_NEAR(later.reading.accelerometer_mps2[0], rested.torso.rotation[6] * 9.81, 1e-9);
  EXPECT_NEAR(later.reading.accelerometer_mps2[2], rested.torso.rotation[8] * 9.81, 1e-9);
}

TEST(SimRest, NewTargetsWakeTheDogAndItWalks) {
  DrivenDog dog;
  ASSERT_GT(frames_until_rest(dog, 1.0), 0);
  const double x0 = dog.world.sensors().torso.position.x;
  dog.generator.request(motion::kWalkForward);
  dog.frame();
  EXPECT_FALSE(dog.world.at_rest());
  dog.run(3.0, [&](const WorldSample&) { EXPECT_FALSE(dog.world.at_rest()) << "a walking dog rested"; });
  EXPECT_GT(dog.world.sensors().torso.position.x - x0, 0.2);
  dog.generator.request(motion::kStand);
  EXPECT_GT(frames_until_rest(dog, 3.0), 0) << "the dog did not rest again after walking";
}

TEST(SimRest, ALimpJointWakesTheDogAndKeepsItAwake) {
  DrivenDog dog;
  ASSERT_GT(frames_until_rest(dog, 1.0), 0);
  const double knee = dog.world.sensors().reading.joint_angles_rad[ers7::kLeftFrontKnee];
  dog.world.set_joint_limp(ers7::kNeckTilt, true);
  dog.world.set_joint_limp(ers7::kLeftFrontKnee, true);
  dog.run(2.0, [&](const WorldSample&) { EXPECT_FALSE(dog.world.at_rest()) << "rested with a limp joint"; });
  EXPECT_GT(std::fabs(dog.world.sensors().reading.joint_angles_rad[ers7::kLeftFrontKnee] - knee), 0.05)
      << "the limp knee did not give under the dog's weight";
  dog.world.set_joint_limp(ers7::kNeckTilt, false);
  dog.world.set_joint_limp(ers7::kLeftFrontKnee, false);
  EXPECT_GT(frames_until_rest(dog, 3.0), 0);
}

TEST(SimRest, AWallWakesTheDog) {
  DrivenDog dog;
  ASSERT_GT(frames_until_rest(dog, 1.0), 0);
  dog.world.add_wall({{0.5, 0, 0.25}});
  EXPECT_FALSE(dog.world.at_rest());
}

TEST(SimRest, ATrainersHandsDoNotMoveTheDog) {
  DrivenDog dog;
  ASSERT_GT(frames_until_rest(dog, 1.0), 0);
  dog.world.trainer().press(hal::TouchSensor::kHead);
  dog.world.trainer().hold_hand_at_chest();
  dog.world.trainer().show_ball_in_front(0.3);
  dog.run(1.0);
  EXPECT_TRUE(dog.world.at_rest());
  const WorldSample& f = dog.world.sensors();
  EXPECT_GT(f.reading.head_touch, 0) << "the sensors go on while at rest";
  EXPECT_LT(f.reading.chest_distance_m, kChestHandThresholdM);
}

}  // namespace
}  // namespace klopfdog::sim::testing

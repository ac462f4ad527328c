// Trainer presses, the chest IR rule, and the other sensors, on the real ODE dog.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "sim_fixtures.hpp"

namespace klopfdog::sim::testing {
namespace {

const int kOnThreshold[hal::kTouchSensorCount - 1] = {ers7::kHeadTouchOn, ers7::kBackFrontTouchOn,
                                                      ers7::kBackMiddleTouchOn, ers7::kBackRearTouchOn};

int touch(const WorldSample& f, int sensor) {
  return hal::touch_reading(f.reading, hal::TouchSensor(sensor));
}

TEST(SimSensors, EachPressReadsOnItsOwnSensorOnly) {
  DrivenDog dog;
  dog.run(0.2);
  for (int s = 0; s < hal::kTouchSensorCount; ++s) {
    dog.world.trainer().press(hal::TouchSensor(s));
    dog.run(0.1);
    const WorldSample& f = dog.world.sensors();
    for (int other = 0; other < hal::kTouchSensorCount; ++other) {
      if (other == s && hal::TouchSensor(s) == hal::TouchSensor::kChin) {
        EXPECT_EQ(touch(f, other), 1) << "the chin switch closes";
      } else if (other == s) {
        EXPECT_GE(touch(f, other), 40);
        EXPECT_LE(touch(f, other), 60);
        EXPECT_GE(touch(f, other), kOnThreshold[other]);
      } else {
        EXPECT_EQ(touch(f, other), 0) << "pressing " << s << " shows on " << other;
      }
    }
    EXPECT_GT(f.reading.chest_distance_m, kChestHandThresholdM) << "pressing " << s << " shows on the chest";
    dog.world.trainer().release(hal::TouchSensor(s));
    dog.run(0.1);
    for (int other = 0; other < hal::kTouchSensorCount; ++other)
      EXPECT_EQ(touch(dog.world.sensors(), other), 0);
  }
}

TEST(SimSensors, HandAtTheChestReadsCloseAndNothingElse) {
  DrivenDog dog;
  dog.run(0.2);
  dog.world.trainer().hold_hand_at_chest();
  dog.run(0.1);
  const WorldSample& f = dog.world.sensors();
  EXPECT_EQ(f.chest_ir_hit, RayHit::kHand);
  EXPECT_LT(f.reading.chest_distance_m, kChestHandThresholdM);
  EXPECT_GE(f.reading.chest_distance_m, ers7::kChestIrMinMm / 1000.0);
  for (int s = 0; s < hal::kTouchSensorCount; ++s) EXPECT_EQ(touch(f, s), 0);
  dog.world.trainer().remove_hand();
  dog.run(0.1);
  EXPECT_GT(dog.world.sensors().reading.chest_distance_m, kChestHandThresholdM);
  EXPECT_NE(dog.world.sensors().chest_ir_hit, RayHit::kHand);
}

// The chest IR's lowest reading over a run, without a hand, in metres.
double lowest_chest_ir(DrivenDog& dog, double seconds) {
  double lowest = ers7::kChestIrMaxMm / 1000.0;
  dog.run(seconds, [&](const WorldSample& f) {
    lowest = std::min(lowest, f.reading.chest_distance_m);
    EXPECT_NE(f.chest_ir_hit, RayHit::kHand);
  });
  return lowest;
}

TEST(SimSensors, NoPostureFakesAHandAtTheChest) {
  for (motion::Motion posture : {motion::kStand, motion::kSit, motion::kLie}) {
    DrivenDog dog(posture);
    const double lowest = lowest_chest_ir(dog, 3.0);
    std::printf("%s: lowest chest IR %.0f mm\n", motion::motion_name(posture), lowest * 1000.0);
    EXPECT_GT(lowest, kChestHandThresholdM) << motion::motion_name(posture);
  }
  DrivenDog dog;  // and every transition between them
  double lowest = ers7::kChestIrMaxMm / 1000.0;
  for (motion::Motion next : {motion::kSit, motion::kLie, motion::kStand, motion::kLie, motion::kSit}) {
    dog.generator.request(next);
    lowest = std::min(lowest, lowest_chest_ir(dog, 4.0));
  }
  std::printf("transitions: lowest chest IR %.0f mm\n", lowest * 1000.0);
  EXPECT_GT(lowest, kChestHandThresholdM);
}

TEST(SimSensors, WalkingIntoAWallDoesNotFakeAHand) {
  DrivenDog dog;
  dog.world.add_wall({{0.45, 0.0, 0.25}, {0.05, 1.0, 0.25}, 0.0});
  dog.generator.request(motion::kWalkForward);
  const double lowest = lowest_chest_ir(dog, 10.0);
  const WorldSample& f = dog.world.sensors();
  std::printf("wall: lowest chest IR %.0f mm, torso at x %.3f m, chest sees %d\n", lowest * 1000.0,
              f.torso.position.x, static_cast<int>(f.chest_ir_hit));
  EXPECT_GT(f.torso.position.x, 0.15) << "the dog reached the wall";
  EXPECT_LT(f.torso.position.x, 0.40);
  EXPECT_GT(lowest, kChestHandThresholdM);
}

TEST(SimSensors, StandingDogRestsOnFourPawsAndFeelsGravity) {
  DrivenDog dog;
  dog.run(1.0);
  const WorldSample& f = dog.world.sensors();
  for (int leg = 0; leg < ers7::kLegCount; ++leg) EXPECT_TRUE(f.reading.paw_contact[leg]);
  EXPECT_NEAR(f.reading.accelerometer_mps2[2], 9.81, 0.3);
  EXPECT_NEAR(f.reading.accelerometer_mps2[0], 0.0,
              0.8);  // the heavy head pitches the torso down by about 3 degrees
  EXPECT_NEAR(f.reading.accelerometer_mps2[1], 0.0, 0.3);
  EXPECT_NEAR(f.camera.forward.z, 0.0, 0.3) << "the nose camera looks roughly level";
  EXPECT_GT(f.camera.position.x, f.torso.position.x + 0.15);
  EXPECT_EQ(f.chest_ir_hit, RayHit::kFloor);
}

TEST(SimSensors, BallShowsMovesAndHides) {
  DrivenDog dog;
  Trainer& trainer = dog.world.trainer();
  EXPECT_FALSE(dog.world.sensors().ball_visible);
  trainer.show_ball_in_front(0.3);
  dog.run(0.1);
  const WorldSample& f = dog.world.sensors();
  EXPECT_TRUE(f.ball_visible);
  EXPECT_NEAR(f.ball_position.x, f.torso.position.x + 0.3, 0.01);
  EXPECT_NEAR(f.ball_position.z, kBallRadius, 1e-9);
  trainer.move_ball({0.5, 0.1, 0.04});
  EXPECT_NEAR(dog.world.sensors().ball_position.y, 0.1, 1e-12);
  trainer.hide_ball();
  dog.run(0.1);
  EXPECT_FALSE(dog.world.sensors().ball_visible);
  EXPECT_LT(dog.world.sensors().ball_position.z, -10.0);
}

}  // namespace
}  // namespace klopfdog::sim::testing

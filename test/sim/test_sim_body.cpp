// The simulated ERS-7 behind the HAL: lifecycle, frames, stimuli from the trainer's
// hands, actions, on real ODE + OSMesa + OpenCV.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_body_fixture.hpp"

using namespace klopfdog;
using hal::Stimulus;
using test::RunningBody;

TEST(SimBody, LifecycleGatesTheFramePath) {
  sim::SimBody body(sim::SimBodyConfig{});
  hal::SensorUpdate frame;
  EXPECT_EQ(body.health(), hal::Health::kUnconfigured);
  EXPECT_FALSE(body.read_update(frame));
  body.configure();
  EXPECT_EQ(body.health(), hal::Health::kConfigured);
  EXPECT_FALSE(body.read_update(frame)) << "no frames before start";
  body.command(actions::kForward);
  actions::ActionEvent event;
  ASSERT_TRUE(body.poll_event(event));
  EXPECT_EQ(event.kind, actions::kRefused);
  EXPECT_EQ(event.reason, actions::kNotRunning);
  body.start();
  EXPECT_EQ(body.health(), hal::Health::kRunning);
  EXPECT_TRUE(body.read_update(frame));
  body.stop();
  EXPECT_EQ(body.health(), hal::Health::kStopped);
  EXPECT_FALSE(body.read_update(frame));
  body.start();
  EXPECT_TRUE(body.read_update(frame));
  body.shutdown();
  EXPECT_EQ(body.health(), hal::Health::kShutDown);
}

TEST(SimBody, FramesComeEvery32msWithFourSamples) {
  RunningBody dog;
  hal::SensorUpdate first;
  dog.body.read_update(first);
  hal::SensorUpdate second;
  dog.body.read_update(second);
  EXPECT_EQ(second.utime - first.utime, 32000);
  EXPECT_EQ(second.frame_number - first.frame_number, 4);
  EXPECT_EQ(second.sample_count, 4);
  EXPECT_NEAR(second.latest().accelerometer_mps2[2], 9.81, 1.0) << "standing still: gravity on z";
  int paws = 0;
  for (bool p : second.latest().paw_contact) paws += p;
  EXPECT_EQ(paws, 4);
}

TEST(SimBody, EachTrainerPressShowsOnItsOwnStimulusOnly) {
  struct Case {
    sim::TouchSensor sensor;
    Stimulus stimulus;
  };
  const Case cases[] = {{sim::TouchSensor::kHead, Stimulus::kHead},
                        {sim::TouchSensor::kBackFront, Stimulus::kBackFront},
                        {sim::TouchSensor::kBackMiddle, Stimulus::kBackMiddle},
                        {sim::TouchSensor::kBackRear, Stimulus::kBackRear},
                        {sim::TouchSensor::kChin, Stimulus::kChin}};
  RunningBody dog;
  dog.run_s(0.5);
  for (const auto& c : cases) {
    dog.forget();
    dog.body.trainer().press(c.sensor);
    dog.run_s(0.2);
    EXPECT_EQ(dog.stimulus(c.stimulus), 1.0);
    for (int s = 0; s < hal::kStimulusCount; ++s) {
      const auto which = static_cast<Stimulus>(s);
      const bool back = which == Stimulus::kBack &&
                        (c.stimulus == Stimulus::kBackFront || c.stimulus == Stimulus::kBackMiddle ||
                         c.stimulus == Stimulus::kBackRear);
      if (which != c.stimulus && !back) {
        EXPECT_FALSE(dog.was_ever_on(which)) << hal::kStimulusNames[static_cast<std::size_t>(s)];
      }
    }
    dog.body.trainer().release(c.sensor);
    dog.run_s(0.2);
    EXPECT_EQ(dog.stimulus(c.stimulus), 0.0);
  }
}

TEST(SimBody, AHandAtTheChestIsTheChestStimulus) {
  RunningBody dog;
  dog.run_s(0.5);
  dog.body.trainer().hold_hand_at_chest();
  dog.run_s(0.2);
  EXPECT_EQ(dog.stimulus(Stimulus::kChest), 1.0);
  dog.body.trainer().remove_hand();
  dog.run_s(0.2);
  EXPECT_EQ(dog.stimulus(Stimulus::kChest), 0.0);
}

TEST(SimBody, PostureNeverFakesAChestStimulus) {
  RunningBody dog;
  dog.run_s(4.0, actions::kSit);
  EXPECT_EQ(dog.frame.posture, hal::Posture::kSitting);
  dog.run_s(4.0, actions::kStand);
  EXPECT_FALSE(dog.was_ever_on(Stimulus::kChest)) << "sitting down and standing up";

  sim::SimBodyConfig lying;
  lying.initial_motion = motion::kLie;
  RunningBody lying_dog(lying);
  lying_dog.run_s(3.0);
  EXPECT_EQ(lying_dog.frame.posture, hal::Posture::kLying);
  lying_dog.run_s(5.0, actions::kStand);
  EXPECT_EQ(lying_dog.frame.posture, hal::Posture::kStanding) << "a dog started lying gets up";
  EXPECT_FALSE(lying_dog.was_ever_on(Stimulus::kChest)) << "lying, and getting up";
}

TEST(SimBody, WalkingUpToAWallNeverFakesAChestStimulus) {
  RunningBody dog;
  sim::WallBox wall;
  wall.centre = {dog.body.ground_truth().torso.position.x + 0.6, 0.0, 0.25};
  wall.half_extents = {0.05, 1.0, 0.25};
  dog.body.world().add_wall(wall);
  dog.run_s(12.0, actions::kForward);
  const double nose_to_wall = wall.centre.x - 0.05 - dog.body.ground_truth().torso.position.x;
  EXPECT_LT(nose_to_wall, 0.35) << "the dog must actually reach the wall";
  EXPECT_FALSE(dog.was_ever_on(Stimulus::kChest));
}

TEST(SimBody, TheBallInFrontIsSeenAndAHiddenOneIsNot) {
  RunningBody dog;
  dog.run_s(0.5);
  dog.body.trainer().show_ball_in_front(0.35, 0.0, 0.2);
  dog.run_s(0.2);
  EXPECT_EQ(dog.stimulus(Stimulus::kBall), 1.0);
  EXPECT_TRUE(dog.frame.ball.seen);
  EXPECT_NEAR(dog.frame.ball.x, 0.5, 0.15) << "straight ahead";
  dog.body.trainer().hide_ball();
  dog.run_s(0.2);
  EXPECT_EQ(dog.stimulus(Stimulus::kBall), 0.0);
  EXPECT_GT(dog.body.ground_truth().skipped_renders, 0) << "a hidden ball is never rendered";
}

TEST(SimBody, ForwardBackwardAndSitMoveTheDogAsCommanded) {
  RunningBody dog;
  dog.run_s(0.5);
  const double x0 = dog.body.ground_truth().torso.position.x;
  dog.run_s(5.0, actions::kForward);
  dog.run_s(2.0);
  const double x1 = dog.body.ground_truth().torso.position.x;
  EXPECT_GT(x1 - x0, 0.4);
  EXPECT_EQ(dog.count(actions::kStarted, actions::kForward), 1);
  EXPECT_EQ(dog.count(actions::kFinished, actions::kForward), 1);
  dog.run_s(5.0, actions::kBackward);
  dog.run_s(2.0);
  EXPECT_LT(dog.body.ground_truth().torso.position.x - x1, -0.4);
  dog.run_s(0.1, actions::kSit);
  dog.run_s(4.0);
  EXPECT_EQ(dog.frame.posture, hal::Posture::kSitting);
  EXPECT_EQ(dog.count(actions::kFinished, actions::kSit), 1);
  EXPECT_EQ(dog.frame.action, actions::kSit);
}

// The simulated ERS-7 behind the HAL: lifecycle, sensor updates, stimuli from the trainer's
// hands, actions, on real ODE + OSMesa + OpenCV.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim_body_fixture.hpp"

using namespace klopfdog;
using hal::Stimulus;
using test::RunningBody;

TEST(SimBody, LifecycleGatesTheUpdates) {
  sim::SimBody body(sim::SimBodyConfig{});
  hal::SensorUpdate update;
  EXPECT_EQ(body.health(), hal::Health::kUnconfigured);
  EXPECT_FALSE(body.read_update(update));
  ASSERT_TRUE(body.configure().ok());
  EXPECT_EQ(body.health(), hal::Health::kConfigured);
  EXPECT_FALSE(body.read_update(update)) << "no updates before start";
  body.command(actions::kForward);
  actions::ActionEvent event;
  ASSERT_TRUE(body.poll_event(event));
  EXPECT_EQ(event.kind, actions::kRefused);
  EXPECT_EQ(event.reason, actions::kNotRunning);
  ASSERT_TRUE(body.start().ok());
  EXPECT_EQ(body.health(), hal::Health::kRunning);
  EXPECT_TRUE(body.read_update(update));
  ASSERT_TRUE(body.stop().ok());
  EXPECT_EQ(body.health(), hal::Health::kStopped);
  EXPECT_FALSE(body.read_update(update));
  ASSERT_TRUE(body.start().ok());
  EXPECT_TRUE(body.read_update(update));
  ASSERT_TRUE(body.shutdown().ok());
  EXPECT_EQ(body.health(), hal::Health::kShutDown);
  EXPECT_FALSE(body.read_update(update));
}

// Each transition asked for in a state it may not start from is refused, names the
// state, and leaves the body as it was.
void expect_refused(const hal::Result& result, const sim::SimBody& body, hal::Health stays,
                    const std::string& says) {
  EXPECT_EQ(result.code, hal::ResultCode::kFailure);
  EXPECT_NE(result.reason.find(says), std::string::npos) << result.reason;
  EXPECT_EQ(body.health(), stays);
}

TEST(SimBody, TransitionsInTheWrongStateAreRefused) {
  sim::SimBody body(sim::SimBodyConfig{});
  expect_refused(body.start(), body, hal::Health::kUnconfigured, "cannot start a body that is unconfigured");
  expect_refused(body.stop(), body, hal::Health::kUnconfigured, "cannot stop a body that is unconfigured");
  ASSERT_TRUE(body.configure().ok());
  expect_refused(body.configure(), body, hal::Health::kConfigured,
                 "cannot configure a body that is configured");
  expect_refused(body.stop(), body, hal::Health::kConfigured, "cannot stop a body that is configured");
  ASSERT_TRUE(body.start().ok());
  expect_refused(body.start(), body, hal::Health::kRunning, "cannot start a body that is running");
  expect_refused(body.configure(), body, hal::Health::kRunning, "cannot configure a body that is running");
  ASSERT_TRUE(body.stop().ok());
  expect_refused(body.stop(), body, hal::Health::kStopped, "cannot stop a body that is stopped");
  ASSERT_TRUE(body.shutdown().ok());
  expect_refused(body.shutdown(), body, hal::Health::kShutDown, "cannot shut down a body that is shut down");
  expect_refused(body.start(), body, hal::Health::kShutDown, "cannot start a body that is shut down");
  expect_refused(body.configure(), body, hal::Health::kShutDown, "cannot configure a body that is shut down");
}

TEST(SimBody, ShutdownStopsARunningBodyAndNeedsNoConfigure) {
  sim::SimBody running(sim::SimBodyConfig{});
  ASSERT_TRUE(running.configure().ok());
  ASSERT_TRUE(running.start().ok());
  ASSERT_TRUE(running.shutdown().ok());
  EXPECT_EQ(running.health(), hal::Health::kShutDown);
  sim::SimBody never_configured(sim::SimBodyConfig{});
  ASSERT_TRUE(never_configured.shutdown().ok());
  EXPECT_EQ(never_configured.health(), hal::Health::kShutDown);
}

TEST(SimBody, ABadConfigurationIsAFailureAndTheBodyStaysUnconfigured) {
  sim::SimBodyConfig config;
  config.camera_fps = 0;
  sim::SimBody body(config);
  expect_refused(body.configure(), body, hal::Health::kUnconfigured, "camera_fps must be 1..240, not 0");
  hal::SensorUpdate update;
  EXPECT_FALSE(body.read_update(update));
  expect_refused(body.start(), body, hal::Health::kUnconfigured, "cannot start a body that is unconfigured");
}

TEST(SimBody, AFallenBodyStops) {
  sim::SimBodyConfig config;
  config.fall_tilt_cos = 2.0;  // upright already counts as fallen
  sim::SimBody body(config);
  ASSERT_TRUE(body.configure().ok());
  ASSERT_TRUE(body.start().ok());
  hal::SensorUpdate update;
  ASSERT_TRUE(body.read_update(update));
  ASSERT_EQ(body.health(), hal::Health::kFault);
  EXPECT_EQ(body.fault(), "the dog has fallen over");
  ASSERT_TRUE(body.stop().ok());
  EXPECT_EQ(body.health(), hal::Health::kStopped);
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
    hal::TouchSensor sensor;
    Stimulus stimulus;
  };
  const Case cases[] = {{hal::TouchSensor::kHead, Stimulus::kHead},
                        {hal::TouchSensor::kBackFront, Stimulus::kBackFront},
                        {hal::TouchSensor::kBackMiddle, Stimulus::kBackMiddle},
                        {hal::TouchSensor::kBackRear, Stimulus::kBackRear},
                        {hal::TouchSensor::kChin, Stimulus::kChin}};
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

// A resting dog's camera sees one view again and again: its sighting holds without a
// render, and the first change of the view (the ball moved) is rendered and seen.
TEST(SimBody, AStillViewIsSeenOnceAndAMovedBallIsSeenAgain) {
  RunningBody dog;
  dog.body.trainer().show_ball_in_front(0.35, 0.0, 0.2);
  dog.run_s(1.0);
  ASSERT_TRUE(dog.body.world().at_rest());
  const hal::BallSighting still = dog.frame.ball;
  ASSERT_TRUE(still.seen);
  const int renders = dog.body.ground_truth().renders;
  const int repeated = dog.body.ground_truth().repeated_views;
  dog.run_s(2.0);
  EXPECT_EQ(dog.body.ground_truth().renders, renders) << "a view seen before was rendered again";
  EXPECT_GE(dog.body.ground_truth().repeated_views - repeated, 55) << "2 s at 30 frames a second";
  EXPECT_EQ(dog.frame.ball.x, still.x);
  EXPECT_EQ(dog.frame.ball.pixel_count, still.pixel_count);
  dog.body.trainer().show_ball_in_front(0.35, 0.08, 0.2);  // to the dog's left: the left of the picture
  dog.run_s(0.1);
  EXPECT_GT(dog.body.ground_truth().renders, renders);
  EXPECT_TRUE(dog.frame.ball.seen);
  EXPECT_LT(dog.frame.ball.x, still.x - 0.05);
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

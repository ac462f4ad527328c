// Raw frames to stimuli, and the calibration file.
#include <gtest/gtest.h>

#include "calibration_file.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/robot/stimuli.hpp"

using namespace klopfdog;
using hal::Stimulus;

namespace {
hal::SensorUpdate frame_with(void (*edit)(hal::SensorSample&)) {
  hal::SensorUpdate frame;
  frame.sample_count = 4;
  for (auto& sample : frame.samples) edit(sample);
  return frame;
}
double value(const hal::Stimuli& s, Stimulus which) { return s[static_cast<std::size_t>(which)]; }
}  // namespace

TEST(Stimuli, NothingPressedIsAllZero) {
  hal::StimulusDeriver deriver(hal::Calibration{});
  const auto& s = deriver.derive(frame_with([](hal::SensorSample&) {}));
  for (double v : s) EXPECT_EQ(v, 0.0);
}

TEST(Stimuli, EachTouchReadsOnItsOwnStimulus) {
  struct Case {
    void (*press)(hal::SensorSample&);
    Stimulus expected;
  };
  const Case cases[] = {
      {[](hal::SensorSample& s) { s.head_touch = 40; }, Stimulus::kHead},
      {[](hal::SensorSample& s) { s.back_front_touch = 40; }, Stimulus::kBackFront},
      {[](hal::SensorSample& s) { s.back_middle_touch = 40; }, Stimulus::kBackMiddle},
      {[](hal::SensorSample& s) { s.back_rear_touch = 40; }, Stimulus::kBackRear},
      {[](hal::SensorSample& s) { s.chin = true; }, Stimulus::kChin},
      {[](hal::SensorSample& s) { s.chest_distance_m = 0.10; }, Stimulus::kChest},
  };
  for (const auto& c : cases) {
    hal::StimulusDeriver deriver(hal::Calibration{});
    const auto& s = deriver.derive(frame_with(c.press));
    for (int i = 0; i < hal::kStimulusCount; ++i) {
      const bool back_too = i == static_cast<int>(Stimulus::kBack) &&
                            (c.expected == Stimulus::kBackFront || c.expected == Stimulus::kBackMiddle ||
                             c.expected == Stimulus::kBackRear);
      const bool on = i == static_cast<int>(c.expected) || back_too;
      EXPECT_EQ(s[static_cast<std::size_t>(i)], on ? 1.0 : 0.0)
          << hal::kStimulusNames[static_cast<std::size_t>(i)];
    }
  }
}

TEST(Stimuli, TouchHysteresisFollowsTheOnAndOffThresholds) {
  hal::StimulusDeriver deriver(hal::Calibration{});  // back middle: on 14, off 10
  auto frame = frame_with([](hal::SensorSample& s) { s.back_middle_touch = 13; });
  EXPECT_EQ(value(deriver.derive(frame), Stimulus::kBackMiddle), 0.0);
  frame.samples[3].back_middle_touch = 14;
  EXPECT_EQ(value(deriver.derive(frame), Stimulus::kBackMiddle), 1.0);
  frame.samples[3].back_middle_touch = 11;
  EXPECT_EQ(value(deriver.derive(frame), Stimulus::kBackMiddle), 1.0) << "still on above off";
  frame.samples[3].back_middle_touch = 9;
  EXPECT_EQ(value(deriver.derive(frame), Stimulus::kBackMiddle), 0.0);
}

TEST(Stimuli, ChestNeedsTwoCloseSamplesAndFollowsThePosture) {
  hal::Calibration calibration;
  calibration.chest_hand_below_m[static_cast<std::size_t>(hal::Posture::kLying)] = 0.0;  // off while lying
  hal::StimulusDeriver deriver(calibration);
  auto frame = frame_with([](hal::SensorSample& s) { s.chest_distance_m = 0.3; });
  frame.samples[3].chest_distance_m = 0.05;  // one short reading
  EXPECT_EQ(value(deriver.derive(frame), Stimulus::kChest), 0.0);
  frame.samples[2].chest_distance_m = 0.05;
  EXPECT_EQ(value(deriver.derive(frame), Stimulus::kChest), 1.0);
  frame.posture = hal::Posture::kLying;
  EXPECT_EQ(value(deriver.derive(frame), Stimulus::kChest), 0.0);
}

TEST(Stimuli, BallNeedsTheMinimumArea) {
  hal::Calibration calibration;
  calibration.ball.min_area = 0.01;
  hal::StimulusDeriver deriver(calibration);
  hal::SensorUpdate frame;
  frame.sample_count = 1;
  frame.ball = {true, 0.5, 0.5, 0.005};
  EXPECT_EQ(value(deriver.derive(frame), Stimulus::kBall), 0.0);
  frame.ball.area = 0.02;
  EXPECT_EQ(value(deriver.derive(frame), Stimulus::kBall), 1.0);
}

TEST(Calibration, ShippedSimulatorFileLoads) {
  const auto c = hal::load_calibration(std::string(KLOPFDOG_CONFIG_DIR) + "/calibration/sim-ers7.yaml");
  EXPECT_EQ(c.robot, "sim-ers7");
  EXPECT_EQ(c.back_middle.on, 14);
  EXPECT_EQ(c.back_middle.off, 10);
  EXPECT_EQ(c.ball.colour.cr_min, 150);
}

TEST(Calibration, BadFilesNameLineAndKey) {
  const auto expect = [](const std::string& text, int line, const std::string& key) {
    try {
      hal::parse_calibration(text, "robot.yaml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const core::ConfigError& error) {
      EXPECT_EQ(error.line(), line) << error.what();
      EXPECT_EQ(error.key(), key) << error.what();
    }
  };
  expect("touch:\n  head: {on: 9, off: 20}\n", 2, "touch.head.off");
  expect("touch:\n  nose: {on: 9}\n", 2, "touch.nose");
  expect("chest:\n  hand_below_m: {standing: 2.0}\n", 2, "chest.hand_below_m.standing");
  expect("ball: {cr: [200, 100]}\n", 1, "ball.cr");
  expect("ball: {cr: [150, 230], colour: pink}\n", 1, "ball.colour");
  expect("robot: x\nlights: on\n", 2, "lights");
  // Keys are words, each once; the robot's name is a word too (none of these may escape
  // as a YAML conversion error).
  expect("[touch]: {}\n", 1, "");
  expect("touch:\n  head: {on: 9}\n  head: {on: 8}\n", 3, "touch.head");
  expect("touch:\n  head: {[1]: 2}\n", 2, "touch.head");
  expect("robot: {name: x}\n", 1, "robot");
  expect("chest:\n  hand_below_m: {standing: 0.1, standing: 0.2}\n", 2, "chest.hand_below_m.standing");
}

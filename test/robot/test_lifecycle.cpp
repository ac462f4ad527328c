// What hal.hpp defines for every body: the lifecycle's one transition table
// (hal::check_transition: each transition from each state, allowed or refused with
// its reason), its results, a fault and its reason, and the one list of touch sensors.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "klopfdog/robot/hal.hpp"

using namespace klopfdog;
using hal::Health;
using hal::Transition;

namespace {

constexpr Health kStates[] = {Health::kUnconfigured, Health::kConfigured, Health::kRunning,
                              Health::kStopped,      Health::kFault,      Health::kShutDown};

bool allowed(Transition transition, Health now) {
  switch (transition) {
    case Transition::kConfigure: return now == Health::kUnconfigured;
    case Transition::kStart: return now == Health::kConfigured || now == Health::kStopped;
    case Transition::kStop: return now == Health::kRunning || now == Health::kFault;
    case Transition::kShutdown: return now != Health::kShutDown;
  }
  return false;
}

}  // namespace

TEST(Lifecycle, EachTransitionStartsOnlyFromItsStates) {
  for (const Transition transition :
       {Transition::kConfigure, Transition::kStart, Transition::kStop, Transition::kShutdown}) {
    for (const Health now : kStates) {
      const hal::Result result = hal::check_transition(transition, now);
      SCOPED_TRACE(std::string(hal::transition_name(transition)) + " from " + hal::health_name(now));
      if (allowed(transition, now)) {
        EXPECT_TRUE(result.ok());
        EXPECT_EQ(result.code, hal::ResultCode::kSuccess);
        EXPECT_EQ(result.reason, "");
      } else {
        EXPECT_FALSE(result.ok());
        EXPECT_EQ(result.code, hal::ResultCode::kFailure);
        EXPECT_EQ(result.reason, std::string("cannot ") + hal::transition_name(transition) +
                                     " a body that is " + hal::health_name(now));
      }
    }
  }
}

TEST(Lifecycle, ResultsSayWhatTheyAre) {
  EXPECT_TRUE(hal::Result::success().ok());
  const hal::Result failure = hal::Result::failure("camera fps 0..30");
  EXPECT_EQ(failure.code, hal::ResultCode::kFailure);
  EXPECT_EQ(failure.reason, "camera fps 0..30");
  EXPECT_FALSE(failure.ok());
  const hal::Result error = hal::Result::error("eventfd failed");
  EXPECT_EQ(error.code, hal::ResultCode::kError);
  EXPECT_FALSE(error.ok());
  EXPECT_STREQ(hal::result_code_name(hal::ResultCode::kSuccess), "success");
  EXPECT_STREQ(hal::result_code_name(hal::ResultCode::kFailure), "failure");
  EXPECT_STREQ(hal::result_code_name(hal::ResultCode::kError), "error");
}

// One list of touch sensors, in SensorSample's order, with the trainer commands' names.
TEST(TouchSensors, NamesParseBackAndOthersAreRefused) {
  const char* const names[] = {"head", "back_front", "back_middle", "back_rear", "chin"};
  ASSERT_EQ(hal::kTouchSensorCount, 5);
  for (int t = 0; t < hal::kTouchSensorCount; ++t) {
    const auto sensor = static_cast<hal::TouchSensor>(t);
    EXPECT_STREQ(hal::touch_sensor_name(sensor), names[t]);
    hal::TouchSensor parsed = hal::TouchSensor::kCount;
    ASSERT_TRUE(hal::parse_touch_sensor(names[t], &parsed));
    EXPECT_EQ(parsed, sensor);
  }
  hal::TouchSensor untouched = hal::TouchSensor::kChin;
  for (const char* other : {"", "back", "Head", "chest", "head "}) {
    EXPECT_FALSE(hal::parse_touch_sensor(other, &untouched)) << other;
    EXPECT_EQ(untouched, hal::TouchSensor::kChin) << "left alone";
  }
}

// Each touch sensor's field, named by hal::TouchSensor: set one, and only it reads.
TEST(TouchSensors, EachReadingIsItsOwnField) {
  for (int t = 0; t < hal::kTouchSensorCount; ++t) {
    hal::SensorSample sample;
    const auto sensor = static_cast<hal::TouchSensor>(t);
    hal::set_touch_reading(sample, sensor, 47);
    for (int other = 0; other < hal::kTouchSensorCount; ++other) {
      const int expected = other != t ? 0 : sensor == hal::TouchSensor::kChin ? 1 : 47;
      EXPECT_EQ(hal::touch_reading(sample, static_cast<hal::TouchSensor>(other)), expected)
          << "set " << hal::touch_sensor_name(sensor) << ", read "
          << hal::touch_sensor_name(static_cast<hal::TouchSensor>(other));
    }
  }
  hal::SensorSample sample;
  hal::set_touch_reading(sample, hal::TouchSensor::kBackRear, 52);
  EXPECT_EQ(sample.back_rear_touch, 52);
  hal::set_touch_reading(sample, hal::TouchSensor::kChin, 1);
  EXPECT_TRUE(sample.chin);
  hal::set_touch_reading(sample, hal::TouchSensor::kChin, 0);
  EXPECT_FALSE(sample.chin) << "the chin switch opens again";
}

namespace {
// A body whose next update finds the fault it is given.
class FaultingBody : public hal::Body {
 public:
  explicit FaultingBody(std::string why) : why_(std::move(why)) {}
  bool read_update(hal::SensorUpdate&) noexcept override {
    set_fault(why_.c_str());
    return true;
  }
  void command(actions::Action) noexcept override {}
  bool poll_event(actions::ActionEvent&) noexcept override { return false; }

 protected:
  hal::Result on_configure() override { return hal::Result::success(); }
  hal::Result on_start() override { return hal::Result::success(); }
  hal::Result on_stop() override { return hal::Result::success(); }
  hal::Result on_shutdown() override { return hal::Result::success(); }

 private:
  std::string why_;
};
}  // namespace

// The fault's reason lives in room the body reserved (the update path allocates nothing;
// test/sim's AFallAllocatesNothing counts it): a longer reason is cut to that room.
TEST(Lifecycle, AFaultKeepsItsReasonUpToTheReservedRoomAndStartClearsIt) {
  const std::string long_reason(300, 'x');
  FaultingBody body(long_reason);
  ASSERT_TRUE(body.configure().ok());
  ASSERT_TRUE(body.start().ok());
  hal::SensorUpdate update;
  ASSERT_TRUE(body.read_update(update));
  EXPECT_EQ(body.health(), Health::kFault);
  EXPECT_EQ(body.fault(), long_reason.substr(0, hal::Body::kFaultCapacity));
  ASSERT_TRUE(body.stop().ok());
  ASSERT_TRUE(body.start().ok());
  EXPECT_EQ(body.fault(), "");
  EXPECT_EQ(body.health(), Health::kRunning);
}

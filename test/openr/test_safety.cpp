// Safety on the emulator: health reaches the link, the chest-button pause, the
// emergency stop, getting up from lying, and a fall.
#include <gtest/gtest.h>

#include <cmath>

#include "emulated_dog.hpp"

using namespace klopfdog;
using openr_host::CallKind;

namespace {

int count_refused(openr::LinkMailbox& link, actions::Block reason) {
  int n = 0;
  actions::ActionEvent event;
  while (link.take_action_event(&event)) n += event.kind == actions::kRefused && event.reason == reason;
  return n;
}

void drain_events(openr::LinkMailbox& link) {
  actions::ActionEvent event;
  while (link.take_action_event(&event)) {
  }
}

double distance_m(const sim::Vec3& a, const sim::Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

TEST(OpenrHealth, BatteryAndTemperatureReachTheLinksHealthReport) {
  test::EmulatedDog dog;
  dog.runtime.set_battery_percent(42);
  dog.runtime.set_temperature_c(47.5);
  dog.run_s(0.5);
  openr::HealthReport health = dog.body->link().latest_health();
  EXPECT_EQ(health.battery_percent, 42);
  EXPECT_NEAR(health.temperature_c, 47.5, 0.06);  // OPowerStatus carries 0.1 K
  EXPECT_FALSE(health.battery_low);
  EXPECT_FALSE(health.over_temperature);

  dog.runtime.set_battery_percent(15);
  dog.runtime.set_temperature_c(61.0);
  dog.run_s(0.1);  // a change is reported at once, not only every 256 ms
  health = dog.body->link().latest_health();
  EXPECT_EQ(health.battery_percent, 15);
  EXPECT_TRUE(health.battery_low);
  EXPECT_TRUE(health.over_temperature);
}

TEST(OpenrHealth, CriticalBatterySitsTheDogDownAndRefusesActions) {
  test::EmulatedDog dog;
  dog.run_until_running();
  dog.run_s(1.5);
  dog.runtime.set_battery_percent(8);
  dog.run_s(3.0);
  EXPECT_EQ(dog.body->state(), openr::kHaltedForPower);
  EXPECT_EQ(dog.body->executor().motion().last_key_pose(), motion::kPoseSit);
  drain_events(dog.body->link());
  dog.command(actions::kForward);
  dog.run_s(0.1);
  EXPECT_EQ(count_refused(dog.body->link(), actions::kNotRunning), 1);
}

TEST(OpenrPause, TheChestButtonIsNoticedAndTheDogResumesOnlyThroughPowerUp) {
  test::EmulatedDog dog;
  dog.run_until_running();
  dog.run_s(1.5);
  const std::size_t calls_before_pause = dog.runtime.calls().size();

  dog.runtime.press_pause_button();
  dog.run_s(0.1);
  EXPECT_EQ(dog.body->state(), openr::kPausedByButton);
  EXPECT_TRUE(dog.body->link().latest_health().paused);
  EXPECT_FALSE(dog.runtime.power().motor_power);
  drain_events(dog.body->link());
  dog.command(actions::kForward);
  dog.run_s(1.0);
  EXPECT_EQ(count_refused(dog.body->link(), actions::kPaused), 1);

  const std::size_t calls_at_release = dog.runtime.calls().size();
  dog.runtime.press_pause_button();
  dog.run_s(0.1);
  EXPECT_EQ(dog.body->state(), openr::kPoweringUp);
  drain_events(dog.body->link());
  dog.command(actions::kForward);  // refused until the dog is up again
  dog.run_s(0.1);
  EXPECT_EQ(count_refused(dog.body->link(), actions::kPaused), 1);
  dog.run_until_running();
  EXPECT_EQ(dog.body->state(), openr::kRunning);

  // After the pause: motor power off when noticed; after the release: power on, then every gain again.
  const auto& calls = dog.runtime.calls();
  bool off_noticed = false;
  for (std::size_t i = calls_before_pause; i < calls_at_release; ++i)
    off_noticed |= calls[i].kind == CallKind::kMotorPowerOff;
  EXPECT_TRUE(off_noticed);
  long power_on = -1;
  int gains_enabled = 0;
  for (std::size_t i = calls_at_release; i < calls.size(); ++i) {
    if (calls[i].kind == CallKind::kMotorPowerOn && power_on < 0) power_on = static_cast<long>(i);
    if (calls[i].kind == CallKind::kEnableJointGain) {
      EXPECT_GT(static_cast<long>(i), power_on) << "a gain before motor power";
      ++gains_enabled;
    }
  }
  EXPECT_GE(power_on, 0);
  EXPECT_EQ(gains_enabled, ers7::kJointCount);
}

TEST(OpenrEmergencyStop, HaltsWithinOne32msFrameAndHoldsUntilResumed) {
  test::EmulatedDog dog;
  dog.run_until_running();
  dog.run_commanding_s(2.0, actions::kForward);
  ASSERT_TRUE(dog.body->executor().motion().walking());

  dog.post(openr::kCommandEmergencyStop);
  dog.runtime.cycle();  // the object takes the stop with this frame; the buffer it sends now is frozen
  const sim::JointAngles frozen = dog.port.targets();
  EXPECT_EQ(dog.body->state(), openr::kEmergencyStopped);
  EXPECT_TRUE(dog.body->link().latest_health().emergency_stop);
  for (int i = 0; i < 30; ++i) {
    dog.runtime.cycle();
    ASSERT_EQ(dog.port.targets(), frozen) << "joint targets moved " << (i + 1) * 32 << " ms after the stop";
  }
  const sim::Vec3 stopped_at = dog.torso().position;
  drain_events(dog.body->link());
  dog.run_commanding_s(1.0, actions::kForward);
  EXPECT_GE(count_refused(dog.body->link(), actions::kEmergencyStop), 5);
  EXPECT_LT(distance_m(dog.torso().position, stopped_at), 0.02);

  dog.post(openr::kCommandResume);
  dog.run_commanding_s(2.0, actions::kForward);
  EXPECT_EQ(dog.body->state(), openr::kRunning);
  EXPECT_GT(distance_m(dog.torso().position, stopped_at), 0.1);
}

TEST(OpenrStartUp, ADogStartedLyingGetsUp) {
  test::EmulatedDog dog({.initial = motion::kLie});
  EXPECT_LT(dog.torso().position.z, 0.07);
  dog.run_s(6.0);
  EXPECT_EQ(dog.body->state(), openr::kRunning);
  EXPECT_EQ(dog.body->executor().motion().last_key_pose(), motion::kPoseStand);
  EXPECT_GT(dog.torso().position.z, 0.12);
  EXPECT_GT(dog.torso().rotation[8], 0.95);  // upright
}

TEST(OpenrFall, AFallIsDetectedAndTheMotorsHalt) {
  test::EmulatedDog dog;
  dog.run_until_running();
  dog.run_s(1.0);
  // A shove: a block rises under the dog's right side and rolls it over.
  const sim::Vec3 p = dog.torso().position;
  dog.world.add_wall({{p.x, p.y - 0.09, 0.0}, {0.2, 0.05, 0.16}, 0.0});
  dog.run_s(2.0);
  ASSERT_LT(dog.torso().rotation[8], 0.5) << "the shove did not tip the dog over";
  EXPECT_EQ(dog.body->state(), openr::kFallen);
  EXPECT_TRUE(dog.body->link().latest_health().fallen);
  for (int j = 0; j < ers7::kJointCount; ++j)
    EXPECT_FALSE(dog.runtime.power().gain[static_cast<std::size_t>(j)].enabled);
  drain_events(dog.body->link());
  dog.command(actions::kStand);
  dog.run_s(0.1);
  EXPECT_EQ(count_refused(dog.body->link(), actions::kFallen), 1);
}

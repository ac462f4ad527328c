// The link over a real loopback socket (the authenticated protocol, docs/protocol.md),
// and actions on the emulator against the simulator's own backend (SimBody).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

// The PC's side first, then the dog's (the SDK's headers).
#include "../ers7/robot_client.hpp"

#include "../support/sdk_after_sockets.hpp"

#include "emulated_dog.hpp"
#include "klopfdog/sim/sim_body.hpp"

using namespace klopfdog;

TEST(OpenrLinkSocket, CommandsInAndFramesOutThroughTheAntEndpoint) {
  openr::LinkConfig config = openr::default_link_config();
  const auto key = test::test_key();
  std::copy(key.begin(), key.end(), config.key);
  config.key_size = static_cast<int>(key.size());
  KlopfBody::use_link_config(config);
  test::EmulatedDog dog;
  dog.runtime.poll_network(0);
  const int port = dog.runtime.bound_port(openr::kLinkPort);
  ASSERT_GT(port, 0);
  test::RobotClient pc(port, key);
  ASSERT_TRUE(pc.connected());
  const auto cycle = [&] {
    dog.runtime.poll_network(1);
    dog.runtime.cycle();
  };
  ASSERT_TRUE(pc.handshake(cycle));
  dog.runtime.set_battery_percent(77);
  dog.run_until_running();
  auto received = pc.receive();
  for (int i = 0; i < 60; ++i) {
    if (i % 3 == 0) pc.command(actions::kForward);
    cycle();
    const auto more = pc.receive();
    received.sensors.insert(received.sensors.end(), more.sensors.begin(), more.sensors.end());
    received.events.insert(received.events.end(), more.events.begin(), more.events.end());
    received.health.insert(received.health.end(), more.health.begin(), more.health.end());
  }
  EXPECT_EQ(dog.body->executor().current(), actions::kForward);
  EXPECT_TRUE(dog.body->executor().motion().walking());
  EXPECT_GE(received.sensors.size(), 55u);  // a sensor frame every 32 ms
  EXPECT_GE(received.events.size(), 1u);    // "started forward"
  bool battery_seen = false;
  for (const auto& h : received.health) battery_seen |= h.report.battery_percent == 77;
  EXPECT_TRUE(battery_seen);

  pc.command(actions::kNone, openr::kCommandEmergencyStop);
  for (int i = 0; i < 3; ++i) cycle();
  EXPECT_EQ(dog.body->state(), openr::kEmergencyStopped);
}

// The same commands, on the emulator and on SimBody: the dog moves the same way.
namespace {

struct Outcome {
  double forward_m;  // along the starting heading
  double height_m;
  double pitch_sin;  // the torso's forward axis, world z component: nose up is positive
};

Outcome outcome_of(const sim::BodyState& start, const sim::BodyState& end) {
  const double hx = start.rotation[0], hy = start.rotation[3];
  return {(end.position.x - start.position.x) * hx + (end.position.y - start.position.y) * hy, end.position.z,
          end.rotation[6]};
}

Outcome on_emulator(actions::Action action, double seconds) {
  test::EmulatedDog dog;
  dog.run_until_running();
  dog.run_s(1.0);
  const sim::BodyState start = dog.torso();
  dog.run_commanding_s(seconds, action);
  dog.run_s(1.5);
  return outcome_of(start, dog.torso());
}

Outcome on_sim_body(actions::Action action, double seconds) {
  sim::SimBodyConfig config;
  config.camera = false;
  sim::SimBody body(config);
  hal::Result result = body.configure();
  if (result.ok()) result = body.start();
  if (!result.ok()) throw std::runtime_error(result.reason);  // fails the test that asked
  hal::SensorUpdate frame;
  const auto run = [&](double s, actions::Action a) {
    const int cycles = static_cast<int>(s * 1000.0 / ers7::kSensorUpdateMs + 0.5);
    for (int i = 0; i < cycles; ++i) {
      if (a != actions::kNone && i % 3 == 0) body.command(a);
      body.read_update(frame);
    }
  };
  run(1.0, actions::kNone);
  const sim::BodyState start = body.ground_truth().torso;
  run(seconds, action);
  run(1.5, actions::kNone);
  return outcome_of(start, body.ground_truth().torso);
}

}  // namespace

TEST(OpenrEmulatorActions, ForwardAndBackwardWalkAsOnTheSimBackend) {
  for (const auto action : {actions::kForward, actions::kBackward}) {
    const Outcome emulated = on_emulator(action, 4.0);
    const Outcome simulated = on_sim_body(action, 4.0);
    const double sign = action == actions::kForward ? 1.0 : -1.0;
    EXPECT_GT(sign * simulated.forward_m, 0.3) << actions::action_name(action);
    EXPECT_GT(sign * emulated.forward_m, 0.3) << actions::action_name(action);
    EXPECT_NEAR(emulated.forward_m, simulated.forward_m, 0.25 * std::abs(simulated.forward_m))
        << actions::action_name(action);
  }
}

TEST(OpenrEmulatorActions, SitAndStandAsOnTheSimBackend) {
  const Outcome emulated_sit = on_emulator(actions::kSit, 2.0);
  const Outcome simulated_sit = on_sim_body(actions::kSit, 2.0);
  EXPECT_NEAR(emulated_sit.pitch_sin, simulated_sit.pitch_sin, 0.05);
  EXPECT_GT(emulated_sit.pitch_sin, 0.25);  // nose up about 22 degrees: sin 22 = 0.37
  EXPECT_NEAR(emulated_sit.height_m, simulated_sit.height_m, 0.01);
  const Outcome emulated_stand = on_emulator(actions::kStand, 2.0);
  const Outcome simulated_stand = on_sim_body(actions::kStand, 2.0);
  EXPECT_NEAR(emulated_stand.height_m, simulated_stand.height_m, 0.01);
  EXPECT_GT(emulated_stand.height_m, 0.12);
  EXPECT_NEAR(emulated_stand.forward_m, 0.0, 0.03);
}

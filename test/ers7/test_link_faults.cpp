// The ers7 backend (Ers7Body) against the emulated dog in wall-clock time over real
// loopback sockets, directly or through the fault-injecting proxy: driving the dog,
// the camera stream and the ball detector at the default setting, a lossy link, a cut
// link and the watchdog, restarts of either side, and bad input from third parties.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "crc32.hpp"
#include "fault_proxy.hpp"
#include "klopfdog/robot/stimuli.hpp"
#include "robot_client.hpp"
#include "wall_dog.hpp"

using namespace klopfdog;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

ers7_link::Ers7BodyConfig pc_config(int port, const std::vector<std::uint8_t>& key, int camera_fps = 0) {
  ers7_link::Ers7BodyConfig config;
  config.port = port;
  config.key = key;
  config.camera_fps = camera_fps;
  return config;
}

// The controller's loop: reads every frame, commands `action` every 96 ms, as a brain does.
struct Controller {
  explicit Controller(ers7_link::Ers7Body& b) : body(b) {}
  ers7_link::Ers7Body& body;
  long frames = 0;
  long ball_frames = 0;
  long commands = 0;
  hal::SensorUpdate last;

  void run(std::chrono::milliseconds how_long, actions::Action action) {
    const auto until = Clock::now() + how_long;
    auto next_command = Clock::now();
    while (Clock::now() < until) {
      body.wait_for_update(10ms);
      while (body.read_update(last)) {
        ++frames;
        ball_frames += last.ball.seen;
      }
      if (action != actions::kNone && Clock::now() >= next_command) {
        body.command(action);
        ++commands;
        next_command += 96ms;
      }
    }
  }
};

// The PC's side as the body process has it: the backend, configured and started on
// `port`, and the controller that drives it.
struct Pc {
  explicit Pc(ers7_link::Ers7BodyConfig config) : body(std::move(config)), controller(body) {
    must(body.configure());
    must(body.start());
  }
  // A fixture cannot ASSERT: a transition that did not succeed fails the test by throwing.
  static void must(const hal::Result& result) {
    if (!result.ok())
      throw std::runtime_error(std::string(hal::result_code_name(result.code)) + ": " + result.reason);
  }
  Pc(int port, const std::vector<std::uint8_t>& key) : Pc(pc_config(port, key)) {}
  ers7_link::Ers7Body body;
  Controller controller;
};

bool walking(test::EmulatedDog& d) { return d.body->executor().motion().walking(); }
bool running(test::EmulatedDog& d) { return d.body->state() == openr::kRunning; }

}  // namespace

TEST(Ers7Link, TheBackendDrivesTheDogAndSeesTheBallAtTheDefaultCameraSetting) {
  const auto key = test::test_key();
  test::WallDog dog(key, /*camera=*/true);
  ASSERT_TRUE(dog.wait_until(running, 8s));
  dog.with([](test::EmulatedDog& d) {
    d.world.trainer().show_ball_in_front(0.4, 0.0, 0.2);
  });  // held up to the nose
  ers7_link::Ers7BodyConfig config = pc_config(dog.port(), key);
  config.camera_fps = 8;  // the defaults: 8 fps of layer H halved, its 159 pixel rows (the 160th is the tag)
  Pc pc(config);
  auto& [body, controller] = pc;
  const long bytes_before = dog.with([](test::EmulatedDog& d) { return d.body->transport().bytes_sent(); });
  const auto started = Clock::now();
  controller.run(3s, actions::kNone);
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
  const long bytes =
      dog.with([](test::EmulatedDog& d) { return d.body->transport().bytes_sent(); }) - bytes_before;
  const auto health = body.link_health();
  EXPECT_EQ(health.state, ers7_link::LinkState::kUp);
  EXPECT_EQ(health.camera_width, 104);
  EXPECT_EQ(health.camera_height, 79);
  EXPECT_GE(controller.frames, 80) << "a frame every 32 ms";
  EXPECT_GE(health.camera_images, 18) << "about 8 images a second";
  EXPECT_GE(health.balls_seen, health.camera_images - 2)
      << "the detector finds the ball in the 104 x 79 images";
  EXPECT_TRUE(controller.last.ball.seen);
  hal::StimulusDeriver deriver{hal::Calibration{}};
  EXPECT_EQ(deriver.derive(controller.last)[static_cast<std::size_t>(hal::Stimulus::kBall)], 1.0)
      << "the ball stimulus, as the brain gets it (area " << controller.last.ball.area << ")";
  const double mbit_per_s = bytes * 8e-6 / seconds;
  std::printf("robot -> PC at the default camera setting: %.0f B/s = %.2f Mbit/s (%ld images)\n",
              bytes / seconds, mbit_per_s, static_cast<long>(health.camera_images));
  EXPECT_LT(mbit_per_s, 2.0) << "within 802.11b's practical budget";
  EXPECT_GT(mbit_per_s, 1.0);

  controller.run(1500ms, actions::kForward);
  EXPECT_TRUE(dog.with(walking)) << "the dog walks on the PC's command";
  const auto after = body.link_health();
  EXPECT_GT(after.round_trip_ms, 0.0);
  // Each command went out once: from the caller's thread, or, when the session was busy
  // with a camera chunk or a heartbeat, from the network thread.
  EXPECT_GE(controller.commands, 14);
  EXPECT_EQ(after.commands_sent_at_once + after.commands_sent_later, controller.commands);
  EXPECT_GE(after.commands_sent_at_once, 1) << "the caller sends a command itself when the session is free";
}

// The robot's battery and temperature, set on the stand-in, reach the PC's link
// health (which the body process publishes on LINK_HEALTH).
TEST(Ers7Link, TheRobotsBatteryAndTemperatureReachThePc) {
  const auto key = test::test_key();
  test::WallDog dog(key);
  ASSERT_TRUE(dog.wait_until(running, 8s));
  Pc pc(dog.port(), key);
  auto& [body, controller] = pc;
  controller.run(700ms, actions::kNone);
  EXPECT_EQ(body.link_health().robot_report.battery_percent, 100);
  EXPECT_FALSE(body.link_health().robot_report.battery_low);
  dog.with([](test::EmulatedDog& d) {
    d.runtime.set_battery_percent(7);
    d.runtime.set_temperature_c(61.5);
  });
  controller.run(800ms, actions::kNone);
  const auto health = body.link_health();
  EXPECT_EQ(health.robot_report.battery_percent, 7);
  EXPECT_NEAR(health.robot_report.temperature_c, 61.5, 0.06);  // the robot reads 0.1 K steps
  EXPECT_TRUE(health.robot_report.battery_low);
  EXPECT_TRUE(health.robot_report.over_temperature);
}

TEST(Ers7Link, ALossyLinkDropsDuplicatesDelaysAndReordersFramesAndTheSessionHolds) {
  const auto key = test::test_key();
  test::WallDog dog(key);
  test::FaultProxy proxy(dog.port());
  ASSERT_TRUE(dog.wait_until(running, 8s));
  Pc pc(proxy.port(), key);
  auto& [body, controller] = pc;
  controller.run(500ms, actions::kNone);
  ASSERT_EQ(body.link_health().state, ers7_link::LinkState::kUp);
  // The PC sends about 20 frames a second, the dog over 40: more duplicates towards the dog, so that some
  // surely come.
  proxy.set_faults({0.05, 0.15, 0.05, 20ms}, {0.05, 0.05, 0.05, 20ms});
  controller.run(3s, actions::kForward);
  EXPECT_TRUE(dog.with(walking)) << "commands get through a lossy link";
  const auto health = body.link_health();
  EXPECT_EQ(health.connects, 1) << "no reconnect: losses are not failures";
  EXPECT_GT(health.frames_lost, 0);
  EXPECT_GT(health.rejected_replayed, 0) << "duplicates are dropped";
  EXPECT_GE(health.round_trip_ms, 40.0) << "20 ms each way";
  EXPECT_GE(controller.frames, 70);
  const long robot_replayed =
      dog.with([](test::EmulatedDog& d) { return d.body->transport().rejected(openr::kRejectReplayed); });
  EXPECT_GT(robot_replayed, 0);
  const auto to_robot = proxy.counts(0), to_pc = proxy.counts(1);
  EXPECT_GT(to_robot.dropped + to_robot.duplicated + to_robot.reordered, 0);
  EXPECT_GT(to_pc.dropped + to_pc.duplicated + to_pc.reordered, 10);
}

TEST(Ers7Link, ACutLinkHaltsTheDogWithin500msAndItCarriesOnAfterReconnecting) {
  const auto key = test::test_key();
  test::WallDog dog(key);
  test::FaultProxy proxy(dog.port());
  ASSERT_TRUE(dog.wait_until(running, 8s));
  Pc pc(proxy.port(), key);
  auto& [body, controller] = pc;
  controller.run(2s, actions::kForward);
  ASSERT_TRUE(dog.with(walking));
  const auto cut_at = Clock::now();
  proxy.cut();  // out of range: nothing passes either way
  controller.run(1500ms, actions::kForward);
  const auto marks = dog.marks();
  auto halted = Clock::time_point::max(), stood = Clock::time_point::max();
  for (const auto& m : marks) {
    if (m.at > cut_at && m.action == actions::kStop && halted == Clock::time_point::max()) halted = m.at;
    if (m.at > cut_at && !m.walking && stood == Clock::time_point::max()) stood = m.at;
  }
  ASSERT_NE(halted, Clock::time_point::max()) << "the watchdog must halt the dog";
  const auto halt_ms = std::chrono::duration<double, std::milli>(halted - cut_at).count();
  const auto stand_ms = std::chrono::duration<double, std::milli>(stood - cut_at).count();
  std::printf("cut: halt commanded after %.0f ms, the walk ended after %.0f ms\n", halt_ms, stand_ms);
  EXPECT_LE(halt_ms, 500.0);
  EXPECT_GE(halt_ms, 300.0)
      << "not before the last valid frame (at most 100 ms before the cut) is 448 ms old";
  EXPECT_FALSE(dog.with(walking));
  EXPECT_TRUE(dog.with([](test::EmulatedDog& d) { return d.body->link().latest_health().link_silent; }));

  proxy.restore();
  controller.run(3500ms, actions::kForward);
  const auto health = body.link_health();
  EXPECT_EQ(health.state, ers7_link::LinkState::kUp);
  EXPECT_GE(health.reconnects, 1);
  EXPECT_TRUE(dog.with(walking)) << "the dog carries on after reconnecting";
}

TEST(Ers7Link, ARestartOfTheRobotOrOfThePcIsSurvived) {
  const auto key = test::test_key();
  auto dog = std::make_unique<test::WallDog>(key);
  test::FaultProxy proxy(dog->port());
  ASSERT_TRUE(dog->wait_until(running, 8s));
  {
    Pc pc(proxy.port(), key);
    auto& [body, controller] = pc;
    controller.run(1s, actions::kForward);
    ASSERT_TRUE(dog->with(walking));
    // The robot reboots: a new object, a new port behind the same address.
    dog.reset();
    dog = std::make_unique<test::WallDog>(key);
    proxy.set_upstream(dog->port());
    proxy.drop_connections();
    ASSERT_TRUE(dog->wait_until(running, 8s));
    const long frames_before = controller.frames;
    controller.run(3s, actions::kForward);
    EXPECT_GE(body.link_health().reconnects, 1);
    EXPECT_GT(controller.frames, frames_before + 30);
    EXPECT_LT(controller.last.frame_number, 2000) << "the rebooted robot's frame counter";
    EXPECT_TRUE(dog->with(walking));
  }
  // The PC's body process restarts: a new session with the same dog.
  Pc pc(proxy.port(), key);
  auto& [body, controller] = pc;
  controller.run(2s, actions::kBackward);
  EXPECT_EQ(dog->with([](test::EmulatedDog& d) { return d.body->transport().sessions(); }), 2);
  EXPECT_EQ(dog->with([](test::EmulatedDog& d) { return d.body->executor().current(); }), actions::kBackward);
}

namespace {

// A third process that sends `bytes` to the proxy's injection port: an attacker on the Wi-Fi.
int send_from_third_process(int port, const std::vector<std::uint8_t>& bytes) {
  std::string hex;
  char two[3];
  for (auto b : bytes) std::snprintf(two, sizeof two, "%02x", b), hex += two;
  const std::string command = "python3 -c \"import socket,sys; s=socket.create_connection(('127.0.0.1'," +
                              std::to_string(port) +
                              ")); s.sendall(bytes.fromhex(sys.argv[1])); s.close()\" " + hex;
  return std::system(command.c_str());
}

std::vector<std::uint8_t> with_crc(std::vector<std::uint8_t> frame) {
  const std::uint32_t crc = protocol::crc32(frame.data(), frame.size() - protocol::kCrcBytes);
  for (int i = 0; i < 4; ++i)
    frame[frame.size() - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  return frame;
}

}  // namespace

TEST(Ers7Link, BadInputIsRejectedAndCountedAndNeitherSideFalters) {
  const auto key = test::test_key();
  test::WallDog dog(key);
  test::FaultProxy proxy(dog.port());
  ASSERT_TRUE(dog.wait_until(running, 8s));
  Pc pc(proxy.port(), key);
  auto& [body, controller] = pc;
  controller.run(1500ms, actions::kForward);
  ASSERT_TRUE(dog.with(walking));
  const auto rejected = [&](openr::RejectReason r) {
    return dog.with([r](test::EmulatedDog& d) { return d.body->transport().rejected(r); });
  };

  // What an attacker can make: a genuine command captured on the air...
  std::vector<std::uint8_t> genuine;
  for (const auto& f : proxy.captured_to_robot()) {
    if (f.size() > 3 && f[3] == protocol::kCommand) genuine = f;
  }
  ASSERT_FALSE(genuine.empty());
  // ...replayed as it was, altered to "sit" (CRC fixed), forged with a guessed key, sent without a MAC.
  std::vector<std::uint8_t> altered = genuine;
  altered[protocol::kHeaderBytes + 1] = actions::kSit;
  altered = with_crc(altered);
  protocol::Command sit{};
  sit.command.kind = openr::kCommandAction;
  sit.command.action = actions::kSit;
  ers7_link::Frame f{};
  const protocol::BuiltinMac mac;
  const std::uint8_t guessed_key[protocol::kKeyBytes] = {};
  const int forged_size = protocol::seal_frame(
      f.data(), protocol::kCommand, protocol::encode_command(sit, f.data() + protocol::kHeaderBytes),
      genuine[8] + 1000u, protocol::kToRobot, guessed_key, mac);
  const std::vector<std::uint8_t> forged(f.begin(), f.begin() + forged_size);
  const int bare_size = protocol::seal_frame(f.data(), protocol::kCommand,
                                             protocol::encode_command(sit, f.data() + protocol::kHeaderBytes),
                                             genuine[8] + 1001u, protocol::kToRobot, nullptr, mac);
  const std::vector<std::uint8_t> unauthenticated(f.begin(), f.begin() + bare_size);
  std::vector<std::uint8_t> oversized = {'K', 'D', 1, protocol::kCommand, 0xff, 0xff, 0, 0, 1, 0, 0, 0};
  std::vector<std::uint8_t> truncated(genuine.begin(), genuine.begin() + 20);
  std::vector<std::uint8_t> garbage(300);
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<std::uint8_t>(i * 37 + 11);
  std::vector<std::uint8_t> damaged = genuine;
  damaged[protocol::kHeaderBytes] ^= 0x40;

  ASSERT_EQ(send_from_third_process(proxy.injection_port(), forged), 0)
      << "python3 is needed for the third process";
  for (const auto& bytes : {genuine, altered, unauthenticated, oversized, garbage, damaged, truncated}) {
    proxy.inject_to_robot(bytes);
    controller.run(100ms, actions::kForward);
  }
  controller.run(1s, actions::kForward);
  // Under load a walk can be between steps at one instant: give the real PC up to 2 s more.
  for (int i = 0; i < 20 && !dog.with(walking); ++i) controller.run(100ms, actions::kForward);
  EXPECT_GE(rejected(openr::kRejectReplayed), 1) << "the replayed capture";
  EXPECT_GE(rejected(openr::kRejectUnauthenticated), 3) << "the forgery, the altered frame, the bare one";
  EXPECT_GE(rejected(openr::kRejectMalformed), 2) << "garbage, the oversized header";
  EXPECT_GE(rejected(openr::kRejectCrc), 1) << "the damaged frame (or the truncated one)";
  EXPECT_TRUE(dog.with(walking)) << "the dog kept obeying the real PC";
  EXPECT_EQ(dog.with([](test::EmulatedDog& d) { return d.body->executor().current(); }), actions::kForward)
      << "no forged sit was carried out";
  EXPECT_EQ(body.link_health().connects, 1) << "the session survived";
  EXPECT_GE(body.link_health().robot_rejected, 5) << "the robot reports its count";

  // The PC's side gets the same treatment from a fake robot on the air.
  for (const auto& bytes : {garbage, oversized, forged, genuine}) proxy.inject_to_pc(bytes);
  controller.run(500ms, actions::kForward);
  const auto health = body.link_health();
  EXPECT_GE(health.rejected(), 3);
  EXPECT_EQ(health.state, ers7_link::LinkState::kUp);
  EXPECT_EQ(health.connects, 1);
}

TEST(Ers7Link, APcWithoutTheKeyIsRefusedAndDisconnected) {
  const auto key = test::test_key();
  test::WallDog dog(key);
  test::RobotClient stranger(dog.port(), test::test_key(99));
  ASSERT_TRUE(stranger.connected());
  EXPECT_FALSE(stranger.handshake([] { std::this_thread::sleep_for(5ms); }))
      << "the robot's proof does not check out";
  // The stranger ignores that and answers anyway with a made-up proof.
  ers7_link::Frame f{};
  protocol::Response response{};
  const protocol::BuiltinMac mac;
  const int size = protocol::seal_frame(
      f.data(), protocol::kResponse, protocol::encode_response(response, f.data() + protocol::kHeaderBytes),
      0, protocol::kToRobot, nullptr, mac);
  stranger.send_raw(f.data(), size);
  EXPECT_TRUE(stranger.closed_by_robot([] { std::this_thread::sleep_for(10ms); }, 100));
  EXPECT_GE(dog.with([](test::EmulatedDog& d) {
    return d.body->transport().rejected(openr::kRejectUnauthenticated);
  }),
            1);
  EXPECT_EQ(dog.with([](test::EmulatedDog& d) { return d.body->transport().sessions(); }), 0);
  // And the real PC gets in afterwards.
  Pc pc(dog.port(), key);
  auto& [body, controller] = pc;
  controller.run(1500ms, actions::kNone);
  EXPECT_EQ(body.link_health().state, ers7_link::LinkState::kUp);
}

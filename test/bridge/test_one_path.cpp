// The one path, body loop and brain service, in one process on LCM's memq:// queue:
// the same classes `klopfdog body` and `klopfdog brain` run, without the network.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "klopfdog/bridge/body_loop.hpp"
#include "klopfdog/bridge/brain_service.hpp"
#include "klopfdog/core/config_file.hpp"
#include "lcm_test_support.hpp"

namespace klopfdog {
namespace {

// A body whose ball is always in view: a brain whose US for forward is the ball
// commands forward at every step.
class BallInView final : public hal::Body {
 public:
  BallInView() {
    EXPECT_TRUE(configure().ok());
    EXPECT_TRUE(start().ok());
  }
  bool read_update(hal::SensorUpdate& update) noexcept override {
    update.utime = ++updates * 32'000;
    update.frame_number = updates * 4;
    update.sample_count = 1;
    update.ball = {true, 0.5, 0.5, 0.05};
    return true;
  }
  void command(actions::Action action) noexcept override { commands.push_back(action); }
  bool poll_event(actions::ActionEvent&) noexcept override { return false; }

  long long updates = 0;
  std::vector<actions::Action> commands;

 protected:
  hal::Result on_configure() override { return hal::Result::success(); }
  hal::Result on_start() override { return hal::Result::success(); }
  hal::Result on_stop() override { return hal::Result::success(); }
  hal::Result on_shutdown() override { return hal::Result::success(); }
};

core::BrainConfig natural() { return core::load_brain_config(test::config_path("natural.yaml")); }

TEST(OnePath, TheBodyLoopAndTheBrainServiceTrainTogetherOnMemq) {
  bridge::LcmTransport transport("memq://");
  const bridge::Channels channels("memq_dog");
  bridge::BrainService brain(transport, channels, natural());
  BallInView body;
  bridge::BodyLoop loop(body, transport, channels, hal::Calibration{}, bridge::Pace::kLockstep, {});
  const auto start = std::chrono::steady_clock::now();
  for (int n = 1; n <= 30; ++n) {
    ASSERT_TRUE(loop.step());
    loop.pace(start, n, nullptr);
    EXPECT_TRUE(loop.link().acked()) << "update " << n << " was not acked";
  }
  EXPECT_EQ(body.updates, 30);
  EXPECT_EQ(brain.runner().active().steps(), 11) << "the first update steps, then every third (96 ms)";
  ASSERT_FALSE(body.commands.empty());
  EXPECT_EQ(body.commands.back(), actions::kForward);
  EXPECT_FALSE(loop.watchdog_tripped());
  EXPECT_EQ(brain.counters().received, 30);
  EXPECT_EQ(brain.counters().dropped(), 0);
}

// A loop paced by the robot waits on the robot's update descriptor beside LCM's; built
// without it (a body not yet configured has none) it would wake only for LCM traffic or
// its 40 ms timeout, as `klopfdog body --backend ers7` once did, so it is refused.
TEST(OnePath, ALoopPacedByTheRobotNeedsTheRobotsDescriptor) {
  bridge::LcmTransport transport("memq://");
  const bridge::Channels channels("memq_dog");
  BallInView body;
  bridge::BodyLoop::Hooks hooks;
  hooks.update_waiting = [] { return false; };
  EXPECT_THROW(bridge::BodyLoop(body, transport, channels, hal::Calibration{}, bridge::Pace::kRobot, hooks),
               std::invalid_argument);
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  hooks.update_fd = pipe_fds[0];
  EXPECT_NO_THROW(
      bridge::BodyLoop(body, transport, channels, hal::Calibration{}, bridge::Pace::kRobot, hooks));
  hooks.update_waiting = nullptr;
  EXPECT_THROW(bridge::BodyLoop(body, transport, channels, hal::Calibration{}, bridge::Pace::kRobot, hooks),
               std::invalid_argument);
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
}

TEST(OnePath, ACommandInTheSamePollAsTheFirstHeartbeatAfterATripIsObeyed) {
  bridge::LcmTransport transport("memq://");
  const bridge::Channels channels("memq_dog");
  BallInView body;
  bridge::BodyLoop loop(body, transport, channels, hal::Calibration{}, bridge::Pace::kFast, {});
  std::this_thread::sleep_for(bridge::kBrainWatchdog + std::chrono::milliseconds(50));
  ASSERT_TRUE(loop.step());
  ASSERT_TRUE(loop.watchdog_tripped());
  ASSERT_EQ(body.commands.back(), actions::kStop);

  // The brain is back: its command and then its ack, both waiting for one poll.
  bridge::Publisher brain_side(transport);
  lcmt_action_command command;
  bridge::prepare(command);
  command.utime = loop.last_update().utime;
  command.frame_number = loop.last_update().frame_number;
  command.action = static_cast<std::int8_t>(actions::kSit);
  command.action_name = "sit";
  lcmt_heartbeat ack;
  bridge::prepare(ack);
  ack.process = "brain";
  ack.utime = loop.last_update().utime;
  ack.last_frame_number = loop.last_update().frame_number;
  ack.state = lcmt_heartbeat::STATE_RUNNING;
  ack.watchdog = lcmt_heartbeat::WATCHDOG_NONE;
  ASSERT_TRUE(brain_side.publish(channels.action_command, command));
  ASSERT_TRUE(brain_side.publish(channels.brain_heartbeat, ack));
  ASSERT_EQ(transport.handle(0), 2);

  EXPECT_EQ(body.commands.back(), actions::kSit) << "the returning brain's first command was ignored";
  EXPECT_FALSE(loop.watchdog_tripped());
}

TEST(OnePath, ThePublishFailuresAreCountedInTheHeartbeat) {
  bridge::LcmTransport transport("memq://");
  bridge::Publisher small(transport, 16);  // too small for any heartbeat
  lcmt_heartbeat beat;
  bridge::prepare(beat);
  beat.process = "brain";
  EXPECT_FALSE(small.publish("X", beat));
  EXPECT_FALSE(small.publish("X", beat));
  EXPECT_EQ(small.failures(), 2);

  const bridge::Channels channels("memq_dog");
  bridge::BrainService brain(transport, channels, natural());
  lcmt_heartbeat heard;
  bool got = false;
  bridge::Inbox<lcmt_heartbeat> inbox(&transport, channels.brain_heartbeat, [&](const lcmt_heartbeat& h) {
    heard = h;
    got = true;
  });
  brain.heartbeat(lcmt_heartbeat::STATE_RUNNING);
  transport.handle(0);
  ASSERT_TRUE(got);
  EXPECT_EQ(heard.publish_failures, 0);
}

}  // namespace
}  // namespace klopfdog

// The body (the simulated dog) and the brain as separate processes over real LCM:
// a trainer conditions the dog through TRAINER_COMMAND, and then the button alone
// makes the dog act; the body's watchdog stops the dog when the brain falls silent;
// the brain keeps what it learned when the body restarts.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <optional>

#include "../bridge/lcm_test_support.hpp"

using namespace klopfdog;
using namespace std::chrono_literals;

namespace {

std::string body_binary() { return std::string(KLOPFDOG_BIN_DIR) + "/klopfdog-body"; }

// The person at the dog: watches the body's frames and heartbeats, and acts
// through trainer commands, timed by the body's own clock.
class Trainer : public test::BodyWatcher {
 public:
  explicit Trainer(const std::string& url)
      : BodyWatcher(url),
        body_heartbeats_(&transport(), channels().body_heartbeat,
                         [this](const lcmt_heartbeat& h) { body_heartbeat_ = h; }) {}

  // Lets `seconds` of the body's time pass.
  bool wait_body_s(double seconds) {
    if (!wait_for([this] { return frame().has_value(); })) return false;
    const double until = body_time_s() + seconds;
    return wait_for([&] { return body_time_s() >= until; });
  }
  void send(std::int8_t kind, const char* sensor = "") {
    lcmt_trainer_command command;
    command.utime = frame() ? frame()->utime : 0;
    command.schema_version = lcmt_trainer_command::SCHEMA_VERSION;
    command.kind = kind;
    command.sensor = sensor;
    command.ball_position[0] = command.ball_position[1] = command.ball_position[2] = 0.0;
    publisher().publish(channels().trainer_command, command);
  }
  void press(const char* sensor) { send(lcmt_trainer_command::KIND_PRESS, sensor); }
  void release(const char* sensor) { send(lcmt_trainer_command::KIND_RELEASE, sensor); }
  void hand_at_chest(bool on) {
    send(on ? lcmt_trainer_command::KIND_HAND_AT_CHEST : lcmt_trainer_command::KIND_HAND_AWAY);
  }
  // Puts the hand at the chest and keeps it there until the body's frames show it, saying
  // so again every 100 ms: at fast pace the body floods the group with its frames, and one
  // trainer command can be lost among them (saying it again is what a hand that stays does).
  [[nodiscard]] bool hold_hand_at_chest() {
    for (int attempt = 0; attempt < 50; ++attempt) {
      hand_at_chest(true);
      if (wait_for([&] { return stimulus_on("chest"); }, 100ms)) return true;
    }
    return false;
  }

  // Whether the body's latest frame shows `stimulus` (a name of hal::kStimulusNames) on.
  bool stimulus_on(const char* stimulus) const {
    if (!frame()) return false;
    for (int i = 0; i < 8; ++i)
      if (frame()->stimulus_names[i] == stimulus) return frame()->stimuli[i] > 0.5;
    return false;
  }

  // A person's pairing: the button, then the US 0.2 s after the body felt the button,
  // both held about a second. The gap is counted from the frame that shows the button,
  // not from when it was sent: the brain learns only from a CS that leads the US by one
  // to tau brain steps (96..480 ms), and a trainer that lags the body by a few frames
  // would otherwise send the US into the same step as the button.
  // Returns false when the body never showed the button or the US.
  [[nodiscard]] bool pair(const char* button, const char* us_stimulus, const std::function<void(bool)>& us) {
    press(button);
    const bool button_felt = wait_for([&] { return stimulus_on(button); });
    wait_body_s(0.2);
    us(true);
    const bool us_felt = wait_for([&] { return stimulus_on(us_stimulus); });
    wait_body_s(1.0);
    us(false);
    release(button);
    wait_body_s(2.5);
    return button_felt && us_felt;
  }

  const std::optional<lcmt_heartbeat>& body_heartbeat() const { return body_heartbeat_; }

 private:
  std::optional<lcmt_heartbeat> body_heartbeat_;
  bridge::Inbox<lcmt_heartbeat> body_heartbeats_;
};

constexpr std::int8_t kSitting = static_cast<std::int8_t>(hal::Posture::kSitting);

test::Child start_brain(const std::string& url) {
  return test::Child(
      {test::brain_binary(), "--config", test::config_path("natural-training.yaml"), "--lcm-url", url});
}
test::Child start_body(const std::string& url, const char* pace = "lockstep") {
  return test::Child({body_binary(), "--backend", "sim", "--pace", pace, "--no-camera", "--lcm-url", url});
}

}  // namespace

TEST(BodyBrain, ATrainerConditionsTheDogOverLcmAndTheButtonAloneWorks) {
  const auto url = test::test_url(7711);
  Trainer person(url);
  auto brain = start_brain(url);
  // Wall pace: a person's timing is in wall time. In lockstep the body runs some 25 times
  // faster than real time, so a trainer descheduled for 10 ms under load lets a quarter
  // of a second of the dog's life pass, which can push a US out of the CS's window.
  auto body = start_body(url, "wall");
  ASSERT_TRUE(brain.started() && body.started());
  ASSERT_TRUE(person.wait_body_s(1.0)) << "no frames from the body";

  person.press("back_middle");  // before training the button does nothing
  person.wait_body_s(1.5);
  EXPECT_NE(person.posture(), kSitting);
  EXPECT_NE(person.action(), actions::kSit);
  person.release("back_middle");
  person.wait_body_s(1.0);

  // back_middle with the chin (sit), three times.
  for (int i = 0; i < 3; ++i)
    ASSERT_TRUE(person.pair("back_middle", "chin",
                            [&](bool on) { on ? person.press("chin") : person.release("chin"); }));
  // back_rear with a hand at the chest (backward), three times; this also stands the dog up.
  for (int i = 0; i < 3; ++i)
    ASSERT_TRUE(person.pair("back_rear", "chest", [&](bool on) { person.hand_at_chest(on); }));
  ASSERT_NE(person.posture(), kSitting);

  person.press("back_middle");  // the button alone
  EXPECT_TRUE(person.wait_for([&] { return person.posture() == kSitting; }))
      << "back_middle alone should make the dog sit";
  person.release("back_middle");
  person.wait_body_s(1.0);

  person.press("back_rear");
  EXPECT_TRUE(person.wait_for([&] { return person.action() == actions::kBackward; }))
      << "back_rear alone should make the dog walk backward";
  person.release("back_rear");
  EXPECT_TRUE(brain.running());
  EXPECT_TRUE(body.running());
}

TEST(BodyBrain, TheBodyStopsTheDogWhenTheBrainFallsSilent) {
  const auto url = test::test_url(7712);
  Trainer person(url);
  auto brain = start_brain(url);
  auto body = start_body(url, "wall");
  ASSERT_TRUE(person.wait_body_s(1.0));
  ASSERT_TRUE(person.hold_hand_at_chest()) << "the body never felt the hand at its chest";
  // The backward US: the brain keeps selecting backward.
  ASSERT_TRUE(person.wait_for([&] { return person.action() == actions::kBackward; }, 5s));
  brain.signal(SIGKILL);
  brain.wait();
  const auto killed = std::chrono::steady_clock::now();
  ASSERT_TRUE(person.wait_for(
      [&] {
        return person.body_heartbeat() &&
               person.body_heartbeat()->watchdog == lcmt_heartbeat::WATCHDOG_TRIPPED;
      },
      3s));
  const auto tripped_after = std::chrono::steady_clock::now() - killed;
  EXPECT_LT(tripped_after, 900ms) << "500 ms of silence, then the next frame";
  EXPECT_TRUE(person.wait_for([&] { return person.action() == actions::kStop; }, 2s));
  EXPECT_TRUE(person.wait_body_s(2.0));
  EXPECT_NE(person.frame()->posture, static_cast<std::int8_t>(hal::Posture::kWalking))
      << "the dog stands still";
}

// In every pace the body stops the dog after 500 ms of the brain's silence (here a
// brain that hangs: SIGSTOP), and when the brain comes back (SIGCONT) the watchdog
// clears and the dog obeys the brain again. Deadlines only, generous ones.
class Watchdog : public ::testing::TestWithParam<const char*> {
 protected:
  static int port_for(const std::string& pace) {
    return pace == "lockstep" ? 7716 : pace == "fast" ? 7717 : 7718;
  }
  static bool tripped(const Trainer& person) {
    return person.body_heartbeat() && person.body_heartbeat()->watchdog == lcmt_heartbeat::WATCHDOG_TRIPPED;
  }
  static bool ok(const Trainer& person) {
    return person.body_heartbeat() && person.body_heartbeat()->watchdog == lcmt_heartbeat::WATCHDOG_OK;
  }
};

TEST_P(Watchdog, StopsTheDogWhenTheBrainHangsAndClearsWhenItComesBack) {
  const std::string pace = GetParam();
  const auto url = test::test_url(port_for(pace));
  Trainer person(url);
  auto brain = start_brain(url);
  auto body = start_body(url, pace.c_str());
  ASSERT_TRUE(brain.started() && body.started());
  ASSERT_TRUE(person.wait_body_s(1.0)) << "no frames from the body";
  ASSERT_TRUE(person.hold_hand_at_chest()) << pace << ": the body never felt the hand at its chest";
  // The backward US: the brain keeps selecting backward.
  ASSERT_TRUE(person.wait_for([&] { return person.action() == actions::kBackward; }))
      << "the brain never made the dog walk backward";
  ASSERT_TRUE(person.wait_for([&] { return ok(person); })) << "the watchdog is not OK with the brain talking";

  brain.signal(SIGSTOP);
  ASSERT_TRUE(person.wait_for([&] { return tripped(person); }, 10s))
      << pace << ": the watchdog never tripped";
  EXPECT_NE(person.body_heartbeat()->text.find("brain silent"), std::string::npos)
      << person.body_heartbeat()->text;
  EXPECT_TRUE(person.wait_for([&] { return person.action() == actions::kStop; }, 10s))
      << pace << ": the dog was not stopped";
  ASSERT_TRUE(person.wait_body_s(2.0)) << pace << ": the body stopped sending frames while the brain hung";
  EXPECT_NE(person.posture(), static_cast<std::int8_t>(hal::Posture::kWalking)) << "the dog stands still";
  EXPECT_TRUE(tripped(person)) << "the watchdog cleared with the brain still silent";

  brain.signal(SIGCONT);
  EXPECT_TRUE(person.wait_for([&] { return ok(person); })) << pace << ": the watchdog did not clear";
  EXPECT_TRUE(person.wait_for([&] { return person.action() == actions::kBackward; }))
      << pace << ": the dog does not obey the brain again";
  EXPECT_TRUE(brain.running());
  EXPECT_TRUE(body.running());
}

INSTANTIATE_TEST_SUITE_P(EveryPace, Watchdog, ::testing::Values("lockstep", "fast", "wall"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return std::string(info.param);
                         });

TEST(BodyBrain, TheBrainKeepsWhatItLearnedWhenTheBodyRestarts) {
  const auto url = test::test_url(7713);
  Trainer person(url);
  auto brain = start_brain(url);
  {
    auto body = start_body(url, "wall");  // a person's timing, as in the first test
    ASSERT_TRUE(person.wait_body_s(1.0));
    for (int i = 0; i < 3; ++i)
      ASSERT_TRUE(person.pair("back_middle", "chin",
                              [&](bool on) { on ? person.press("chin") : person.release("chin"); }));
    body.signal(SIGTERM);
    EXPECT_EQ(body.wait(), 0);
  }
  Trainer fresh(url);  // forgets the old body's frames
  auto body = start_body(url);
  ASSERT_TRUE(fresh.wait_body_s(1.0));
  ASSERT_NE(fresh.posture(), kSitting);
  fresh.press("back_middle");
  EXPECT_TRUE(fresh.wait_for([&] { return fresh.posture() == kSitting; }))
      << "the brain learned back_middle -> sit before the body restarted";
  EXPECT_TRUE(brain.running());
}

// Garbage on every channel the body listens to is counted and dropped; the body keeps
// running and still obeys valid trainer commands.
TEST(BodyBrain, TheBodySurvivesMalformedMessagesOnEveryChannelItHears) {
  const auto url = test::test_url(7714);
  Trainer person(url);
  // Wall pace: a fast body floods the group with its own frames (every LCM socket on
  // it receives them), and the garbage would be lost to UDP among them (3 of 36 in
  // 4 of 6 runs on an idle machine), which says nothing about how the body drops it.
  auto body = start_body(url, "wall");
  ASSERT_TRUE(person.wait_body_s(0.5));
  bridge::LcmTransport sender(url);
  const bridge::Channels channels;
  lcmt_action_command command;
  bridge::prepare(command);
  command.schema_version = lcmt_action_command::SCHEMA_VERSION;
  command.action = 99;  // decodes, but is no action: invalid
  std::vector<std::uint8_t> valid(static_cast<std::size_t>(command.getEncodedSize()));
  command.encode(valid.data(), 0, static_cast<int>(valid.size()));
  const std::vector<std::uint8_t> noise(300, 0xA5);
  const std::vector<std::uint8_t> huge(20000, 0x11);
  long sent = 0;
  for (const auto& channel : {channels.action_command, channels.brain_heartbeat, channels.trainer_command}) {
    for (int i = 0; i < 5; ++i) {
      lcm_publish(sender.lcm(), channel.c_str(), noise.data(),
                  static_cast<unsigned>(noise.size()));  // wrong type
      lcm_publish(sender.lcm(), channel.c_str(), valid.data(),
                  static_cast<unsigned>(valid.size() / 2));  // truncated
      lcm_publish(sender.lcm(), channel.c_str(), huge.data(),
                  static_cast<unsigned>(huge.size()));  // oversized
      sent += 3;
      // Each round is counted before the next is sent, so the socket's buffer never
      // holds more than one: a burst of rounds overflows it whenever the body is not
      // scheduled for a while, and that is UDP's loss, not the body's.
      ASSERT_TRUE(person.wait_for(
          [&] {
            const auto& h = person.body_heartbeat();
            return h && h->dropped_malformed + h->dropped_invalid >= sent;
          },
          5s))
          << "a round of garbage on " << channel << " was not all counted: sent " << sent << ", counted "
          << (person.body_heartbeat()
                  ? person.body_heartbeat()->dropped_malformed + person.body_heartbeat()->dropped_invalid
                  : -1);
    }
  }
  lcm_publish(sender.lcm(), channels.action_command.c_str(), valid.data(),
              static_cast<unsigned>(valid.size()));
  ++sent;
  ASSERT_TRUE(person.wait_for(
      [&] {
        const auto& h = person.body_heartbeat();
        return h && h->dropped_malformed + h->dropped_invalid >= sent;
      },
      10s))
      << "the body's heartbeat counts every dropped message: " << person.body_heartbeat()->dropped_malformed
      << " malformed, " << person.body_heartbeat()->dropped_invalid << " invalid, sent " << sent;
  EXPECT_GE(person.body_heartbeat()->dropped_invalid, 1);
  EXPECT_TRUE(body.running());
  person.press("back_front");  // a valid trainer command still works
  EXPECT_TRUE(
      person.wait_for([&] { return person.frame() && person.frame()->samples[3].back_front_touch > 0; }, 5s));
}

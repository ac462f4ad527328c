// The real `klopfdog brain` process over real LCM: garbage on its channel, a body
// that restarts, conditioning in lockstep, weights on disk, exit codes, and an
// lcm-logger recording replayed bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "klopfdog/bridge/body_link.hpp"
#include "lcm_test_support.hpp"

namespace klopfdog {
namespace {

using namespace std::chrono_literals;
using test::Child;
using test::ScriptedBody;
using test::Session;

const char* const kConfig = "natural-training.yaml";  // back_front is the CS; chin the US of sit

Child start_brain(const std::string& url, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{test::brain_binary(), "--config", test::config_path(kConfig), "--lcm-url",
                                url};
  args.insert(args.end(), extra.begin(), extra.end());
  return Child(args);
}

// Runs frames in lockstep; fails the test on a missing ack.
void run(ScriptedBody& body, const std::vector<lcmt_sensor_frame>& frames) {
  for (const auto& frame : frames) ASSERT_TRUE(body.step(frame)) << "no ack for frame " << frame.frame_number;
}

// The actions (other than none) the brain commanded for frames in [from_utime, until_utime).
std::vector<std::string> actions_between(const ScriptedBody& body, std::int64_t from_utime,
                                         std::int64_t until_utime) {
  std::vector<std::string> names;
  for (const auto& c : body.commands) {
    if (c.utime >= from_utime && c.utime < until_utime && c.action_name != "none")
      names.push_back(c.action_name);
  }
  return names;
}

bool only(const std::vector<std::string>& names, const std::string& name) {
  if (names.empty()) return false;
  for (const auto& n : names) {
    if (n != name) return false;
  }
  return true;
}

// Six pairings of back_front with chin 0.2 s later, then back_front alone.
Session conditioning_session(std::int64_t start_utime = 0) {
  Session session(start_utime);
  for (int i = 0; i < 6; ++i) session.pairing(test::stimulus("back_front"), test::stimulus("chin"), 0.2);
  session.probe(test::stimulus("back_front"));
  return session;
}

TEST(BrainProcess, GarbageOnItsChannelIsCountedDroppedAndSurvived) {
  const auto url = test::test_url(7731);
  ScriptedBody body(url);
  auto brain = start_brain(url);
  ASSERT_TRUE(body.wait_for_brain());
  ASSERT_TRUE(body.step(test::make_frame(0, 0)));

  const auto good = test::make_frame(32000, 4);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(good.getEncodedSize()));
  good.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  body.publish_raw(bytes.data(), bytes.size() / 2);  // truncated
  body.publish_raw(bytes.data(), 5);                 // shorter than a fingerprint
  auto longer = bytes;
  longer.resize(bytes.size() + 64, 0);
  body.publish_raw(longer.data(), longer.size());  // bytes left over
  std::vector<std::uint8_t> huge(20000, 0x5A);
  body.publish_raw(huge.data(), huge.size());  // oversized
  std::vector<std::uint8_t> fragmented(90000, 0x33);
  body.publish_raw(fragmented.data(), fragmented.size());  // oversized, and LCM sends it in fragments
  std::vector<std::uint8_t> noise(700);
  for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<std::uint8_t>(i * 37 + 11);
  body.publish_raw(noise.data(), noise.size());  // wrong type
  lcmt_heartbeat heartbeat;
  bridge::prepare(heartbeat);
  heartbeat.process = "body";
  body.publish_on_sensor_channel(heartbeat);  // a valid message of another type
  const int malformed = 7;

  auto nan_frame = good;
  nan_frame.stimuli[2] = std::nan("");
  auto new_schema = good;
  new_schema.schema_version = 2;
  auto bad_names = good;
  bad_names.stimulus_names[0] = "tail";
  auto bad_posture = good;
  bad_posture.posture = 42;
  for (const auto* frame : {&nan_frame, &new_schema, &bad_names, &bad_posture})
    body.publish_on_sensor_channel(*frame);
  const int invalid = 4;

  ASSERT_TRUE(body.step(good)) << "the brain stopped answering valid frames";
  ASSERT_TRUE(body.wait_until(
      [&] {
        return body.heartbeat()->dropped_malformed == malformed &&
               body.heartbeat()->dropped_invalid == invalid;
      },
      2s))
      << "malformed " << body.heartbeat()->dropped_malformed << ", invalid "
      << body.heartbeat()->dropped_invalid;
  EXPECT_EQ(body.heartbeat()->messages_received, 2 + malformed + invalid);
  EXPECT_EQ(body.heartbeat()->last_frame_number, 4);
  ASSERT_TRUE(body.step(test::make_frame(96000, 12)));
  EXPECT_TRUE(brain.running());
  brain.signal(SIGTERM);
  EXPECT_EQ(brain.wait(), 0);
}

TEST(BrainProcess, ConditionsAndKeepsItsWeightsWhenTheBodyRestarts) {
  const auto url = test::test_url(7732);
  ScriptedBody body(url);
  auto brain = start_brain(url);
  ASSERT_TRUE(body.wait_for_brain());
  auto session = conditioning_session();
  ASSERT_NO_FATAL_FAILURE(run(body, session.frames));
  const auto probe_from = session.frames.end()[-94].utime;
  EXPECT_TRUE(only(actions_between(body, probe_from, INT64_MAX), "sit"))
      << "the button alone does not make the dog sit";
  // Exactly one brain state and one command per step, numbered without gaps.
  ASSERT_EQ(body.states.size(), body.commands.size());
  for (std::size_t i = 0; i < body.states.size(); ++i) {
    ASSERT_EQ(body.states[i].step, static_cast<std::int64_t>(i));
    ASSERT_EQ(body.commands[i].step, static_cast<std::int64_t>(i));
  }
  EXPECT_FALSE(body.events.empty());
  const auto before = body.states.back();
  EXPECT_GT(before.net_weight[1][2], 0.3);  // sit <- back_front

  // The body restarts: time starts again at 0. The brain keeps its weights.
  const auto states_before_restart = body.states.size();
  body.commands.clear();
  Session again(0);
  again.probe(test::stimulus("back_front"));
  ASSERT_NO_FATAL_FAILURE(run(body, again.frames));
  const auto& first = body.states[states_before_restart];
  EXPECT_EQ(first.restarted, 1);
  EXPECT_EQ(first.net_weight, before.net_weight);
  EXPECT_EQ(first.excitatory, before.excitatory);
  EXPECT_EQ(first.inhibitory, before.inhibitory);
  EXPECT_TRUE(only(actions_between(body, 0, INT64_MAX), "sit")) << "conditioning lost across the restart";
  EXPECT_TRUE(brain.running());
  brain.signal(SIGTERM);
  EXPECT_EQ(brain.wait(), 0);
}

// The body's watchdog stops the dog after 500 ms without a brain heartbeat; an idle
// brain (a paused body) must keep talking.
TEST(BrainProcess, HeartbeatsWhileIdle) {
  const auto url = test::test_url(7735);
  int heartbeats = 0;
  bridge::LcmTransport transport(url);
  bridge::Inbox<lcmt_heartbeat> inbox(&transport, bridge::Channels().brain_heartbeat,
                                      [&](const lcmt_heartbeat& h) { heartbeats += h.process == "brain"; });
  auto brain = start_brain(url);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (heartbeats == 0 && std::chrono::steady_clock::now() < deadline) transport.handle(10);
  ASSERT_GT(heartbeats, 0);
  heartbeats = 0;
  const auto until = std::chrono::steady_clock::now() + 1s;
  while (std::chrono::steady_clock::now() < until) transport.handle(10);
  EXPECT_GE(heartbeats, 5) << "silent for too long while idle";
  brain.signal(SIGTERM);
  EXPECT_EQ(brain.wait(), 0);
}

// The body's side as the body process uses it: lockstep on the brain's acks, the
// commands handled before each ack, trainer commands validated, and the watchdog's
// measure of the brain's silence once the brain dies.
TEST(BrainProcess, BodyLinkRunsInLockstepAndNoticesASilentBrain) {
  const auto url = test::test_url(7736);
  bridge::LcmTransport transport(url);
  const bridge::Channels channels;
  std::vector<lcmt_action_command> commands;
  int trainer_commands = 0;
  bridge::BodyLink link(transport, channels,
                        {[&](const lcmt_action_command& c) { commands.push_back(c); },
                         [&](const lcmt_trainer_command&) { ++trainer_commands; }});
  auto brain = start_brain(url);
  ASSERT_TRUE(link.wait_for_ack(std::chrono::milliseconds(0)) == false);
  while (!link.brain_heard()) link.handle(10);

  hal::SensorUpdate frame;
  frame.sample_count = 4;
  for (int n = 0; n < 300; ++n) {
    frame.utime = n * 32000;
    frame.frame_number = n * 4;
    hal::Stimuli stimuli{};
    stimuli[static_cast<int>(hal::Stimulus::kBackFront)] = n % 90 < 36 ? 1.0 : 0.0;
    stimuli[static_cast<int>(hal::Stimulus::kChin)] = n % 90 >= 6 && n % 90 < 38 ? 1.0 : 0.0;
    ASSERT_TRUE(link.publish_update(frame, stimuli));
    ASSERT_TRUE(link.wait_for_ack(2s)) << "no ack for frame " << frame.frame_number;
    if (n % 3 == 0) {  // a step frame: its command came before its ack
      ASSERT_FALSE(commands.empty());
      ASSERT_EQ(commands.back().frame_number, frame.frame_number);
    }
  }
  EXPECT_EQ(commands.size(), 100u);
  EXPECT_EQ(commands.back().action_name, "sit");  // chin, the US of sit, is on at the last frame

  bridge::Publisher trainer(transport);
  lcmt_trainer_command press;
  bridge::prepare(press);
  press.kind = lcmt_trainer_command::KIND_PRESS;
  press.sensor = "back_rear";
  trainer.publish(channels.trainer_command, press);
  press.sensor = "tail";  // no such sensor: dropped
  trainer.publish(channels.trainer_command, press);
  lcm_publish(transport.lcm(), channels.trainer_command.c_str(), "abc", 3);  // not a message at all
  for (int i = 0; i < 50 && link.counters().malformed() < 1; ++i) link.handle(10);
  EXPECT_EQ(trainer_commands, 1);
  EXPECT_EQ(link.counters().invalid, 1);
  EXPECT_EQ(link.counters().malformed(), 1);
  EXPECT_TRUE(
      link.publish_heartbeat(frame.utime, lcmt_heartbeat::STATE_RUNNING, lcmt_heartbeat::WATCHDOG_OK, ""));

  EXPECT_FALSE(link.brain_silent());
  brain.signal(SIGKILL);
  brain.wait();
  const auto start = std::chrono::steady_clock::now();
  while (!link.brain_silent() && std::chrono::steady_clock::now() - start < 2s) link.handle(10);
  EXPECT_TRUE(link.brain_silent());
  const auto noticed_after = std::chrono::steady_clock::now() - start;
  EXPECT_LT(noticed_after, 700ms);
  EXPECT_GE(link.brain_silence(), bridge::kBrainWatchdog);
}

TEST(BrainProcess, SavesWeightsAtExitAndStartsFromThem) {
  const auto dir = test::temp_dir("weights");
  const auto weights = (dir / "brain.weights").string();
  const auto url = test::test_url(7733);
  {
    ScriptedBody body(url);
    auto brain = start_brain(url, {"--weights", weights, "--save-every", "5"});
    ASSERT_TRUE(body.wait_for_brain());
    auto session = conditioning_session();
    ASSERT_NO_FATAL_FAILURE(run(body, session.frames));
    EXPECT_TRUE(std::filesystem::exists(weights)) << "not saved every 5 s of message time";
    brain.signal(SIGINT);
    EXPECT_EQ(brain.wait(), 0);
  }
  ScriptedBody body(url);
  auto brain = start_brain(url, {"--weights", weights});
  ASSERT_TRUE(body.wait_for_brain());
  Session probe(0);
  probe.probe(test::stimulus("back_front"));
  ASSERT_NO_FATAL_FAILURE(run(body, probe.frames));
  EXPECT_TRUE(only(actions_between(body, 0, INT64_MAX), "sit")) << "did not start from the saved weights";
  brain.signal(SIGTERM);
  EXPECT_EQ(brain.wait(), 0);
  std::filesystem::remove_all(dir);
}

TEST(BrainProcess, RefusesABadConfigOrWeightsFileWithExitTwo) {
  const auto dir = test::temp_dir("bad");
  const auto config = (dir / "bad.yaml").string();
  std::ofstream(config)
      << "model: klopf1988\ninputs: [back_front, tail]\nneurons:\n  - {action: sit, us: back_front}\n";
  std::string output;
  EXPECT_EQ(test::run_command(test::brain_binary() + " --config " + config, &output), 2);
  EXPECT_NE(output.find(config + ":2"), std::string::npos) << output;
  EXPECT_NE(output.find("tail"), std::string::npos) << output;

  const auto weights = (dir / "bad.weights").string();
  std::ofstream(weights) << "klopfdog-weights 1\nmodel klopf1988\ngarbage\n";
  EXPECT_EQ(test::run_command(
                test::brain_binary() + " --config " + test::config_path(kConfig) + " --weights " + weights,
                &output),
            2);
  EXPECT_NE(output.find(weights), std::string::npos) << output;
  EXPECT_EQ(test::run_command(
                test::brain_binary() + " --config " + test::config_path(kConfig) + " --dog 'a b'", &output),
            2);
  std::filesystem::remove_all(dir);
}

// A session recorded by lcm-logger, replayed into a fresh brain: the same brain
// states, bit for bit.
TEST(BrainProcess, ReplayOfARecordedSessionIsExact) {
  const auto dir = test::temp_dir("replay");
  const auto log = (dir / "session.lcmlog").string();
  const auto url = test::test_url(7734);
  ScriptedBody body(url, "rex");
  Child logger({"/usr/bin/lcm-logger", "--lcm-url=" + url, "-f", log});
  ASSERT_TRUE(logger.started());
  // The logger is listening once something we publish shows up in its file (it flushes every 100 ms).
  bridge::LcmTransport probe_transport(url);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!(std::filesystem::exists(log) && std::filesystem::file_size(log) > 0)) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "lcm-logger records nothing";
    lcm_publish(probe_transport.lcm(), "LOGGER_PROBE", "x", 1);
    std::this_thread::sleep_for(20ms);
  }
  auto brain = start_brain(url, {"--dog", "rex"});
  ASSERT_TRUE(body.wait_for_brain());
  auto session = conditioning_session(1'000'000);
  for (const auto& frame : session.frames) {
    ASSERT_TRUE(body.step(frame));
    // Lockstep alone runs at ~15 000 frames a second, bursts a starved lcm-logger can
    // lose on a loaded machine (its socket buffer overflows). The body's real rate is
    // one frame per 32 ms; a little pacing keeps the recording whole.
    std::this_thread::sleep_for(500us);
  }
  body.publish_raw("junk", 4);  // recorded and refused by the replay as live
  ASSERT_TRUE(body.step(test::make_frame(40'000'000, 99999)));
  brain.signal(SIGTERM);
  EXPECT_EQ(brain.wait(), 0);
  body.drain(300ms);
  logger.signal(SIGINT);
  EXPECT_EQ(logger.wait(), 0);

  std::string output;
  const auto replay =
      test::brain_binary() + " --config " + test::config_path(kConfig) + " --dog rex --replay " + log;
  const auto frames_sent = std::to_string(session.frames.size() + 2);  // + the junk and the last frame
  EXPECT_EQ(test::run_command(replay + " --check", &output), 0)
      << output << "(" << frames_sent << " sensor-channel messages were sent and " << body.states.size()
      << " brain states received: fewer in the log means lcm-logger lost messages)";
  EXPECT_NE(output.find(std::to_string(body.states.size()) + " brain states"), std::string::npos) << output;
  EXPECT_NE(output.find("identical"), std::string::npos) << output;
  EXPECT_EQ(test::run_command(replay, &output), 0);
  EXPECT_EQ(output.rfind("step,m:forward", 0), 0u) << output.substr(0, 200);

  // A different brain (another config) cannot reproduce it: the check is real.
  EXPECT_EQ(test::run_command(test::brain_binary() + " --config " +
                                  test::config_path("natural-training-paper.yaml") + " --dog rex --replay " +
                                  log + " --check",
                              &output),
            1)
      << output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace klopfdog

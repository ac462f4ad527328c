// `klopfdog brain --replay LOG --check` and the library under it: a log with nothing
// to check against is refused, every action command and brain state must match
// byte for byte, and a study session recorded by an older build (test/bridge/data,
// schema version 1) still replays.
#include <lcm/eventlog.h>

#include <filesystem>
#include <functional>
#include <string>

#include "klopfdog/bridge/brain_node.hpp"
#include "klopfdog/bridge/brain_replay.hpp"
#include "klopfdog/core/config_file.hpp"
#include "lcm_test_support.hpp"

namespace klopfdog {
namespace {

const std::string kOldStudyLog = std::string(KLOPFDOG_BRIDGE_DATA_DIR) + "/study-session-v1.lcmlog";
constexpr int kOldLogFrames = 219;  // test/bridge/data/README.md
constexpr int kOldLogAnswers = 76;  // brain states, and as many action commands

// One event of a log, copied out of LCM's buffers.
struct LogEvent {
  std::int64_t timestamp;
  std::string channel;
  std::vector<std::uint8_t> data;
};

std::vector<LogEvent> read_events(const std::string& path) {
  std::vector<LogEvent> events;
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "r");
  if (!log) return events;
  while (lcm_eventlog_event_t* e = lcm_eventlog_read_next_event(log)) {
    const auto* data = static_cast<const std::uint8_t*>(e->data);
    events.push_back({e->timestamp, std::string(e->channel, static_cast<std::size_t>(e->channellen)),
                      std::vector<std::uint8_t>(data, data + e->datalen)});
    lcm_eventlog_free_event(e);
  }
  lcm_eventlog_destroy(log);
  return events;
}

void write_events(const std::string& path, const std::vector<LogEvent>& events) {
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "w");
  ASSERT_NE(log, nullptr) << path;
  for (std::size_t i = 0; i < events.size(); ++i) {
    lcm_eventlog_event_t e{};
    e.eventnum = static_cast<std::int64_t>(i);
    e.timestamp = events[i].timestamp;
    e.channellen = static_cast<std::int32_t>(events[i].channel.size());
    e.datalen = static_cast<std::int32_t>(events[i].data.size());
    e.channel = const_cast<char*>(events[i].channel.c_str());
    e.data = const_cast<std::uint8_t*>(events[i].data.data());
    ASSERT_EQ(lcm_eventlog_write_event(log, &e), 0);
  }
  lcm_eventlog_destroy(log);
}

template <class Message>
std::vector<std::uint8_t> encoded(const Message& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

// A plain brain's session: the old log's sensor frames, each followed by what a
// live `klopfdog brain --config` publishes for it, in the live order.
class SessionWriter final : public bridge::BrainSink {
 public:
  void stimulus_event(const lcmt_stimulus_event& m) noexcept override { add("STIMULUS_EVENT", encoded(m)); }
  void brain_state(const lcmt_brain_state& m) noexcept override { add("BRAIN_STATE", encoded(m)); }
  void action_command(const lcmt_action_command& m) noexcept override { add("ACTION_COMMAND", encoded(m)); }
  void add(const std::string& channel, std::vector<std::uint8_t> data) {
    events.push_back({static_cast<std::int64_t>(events.size()), channel, std::move(data)});
  }
  std::vector<LogEvent> events;
};

std::vector<LogEvent> plain_session(const char* config_name) {
  const auto config = core::load_brain_config(test::config_path(config_name));
  SessionWriter writer;
  bridge::BrainNode brain(config, writer);
  for (const auto& event : read_events(kOldStudyLog)) {
    if (event.channel != "SENSOR_FRAME") continue;
    writer.add(event.channel, event.data);
    lcmt_sensor_frame frame;
    if (frame.decode(event.data.data(), 0, static_cast<int>(event.data.size())) >= 0) brain.on_update(frame);
  }
  return writer.events;
}

std::vector<LogEvent> without(std::vector<LogEvent> events, const std::string& channel) {
  std::erase_if(events, [&](const LogEvent& e) { return e.channel == channel; });
  return events;
}

// Changes the action of the `index`th action command (counted from 0) to `action`.
std::vector<LogEvent> with_command_altered(std::vector<LogEvent> events, int index, std::int8_t action,
                                           const char* name) {
  for (auto& event : events) {
    if (event.channel != "ACTION_COMMAND" || index-- != 0) continue;
    lcmt_action_command command;
    EXPECT_GE(command.decode(event.data.data(), 0, static_cast<int>(event.data.size())), 0);
    EXPECT_NE(command.action, action) << "the alteration would change nothing";
    command.action = action;
    command.action_name = name;
    event.data = encoded(command);
    return events;
  }
  ADD_FAILURE() << "the log has too few action commands";
  return events;
}

int count(const std::vector<LogEvent>& events, const std::string& channel) {
  return static_cast<int>(
      std::count_if(events.begin(), events.end(), [&](const LogEvent& e) { return e.channel == channel; }));
}

class Replay : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::temp_dir("replay-check"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string log_of(const std::vector<LogEvent>& events, const std::string& name) {
    const auto path = (dir_ / name).string();
    write_events(path, events);
    return path;
  }
  // `klopfdog brain ... --replay LOG --check`: its exit code, and what it said in `output`.
  int check_study(const std::string& log) {
    return test::run_command(test::brain_binary() + " --study-sets " + test::config_path("study-sets.yaml") +
                                 " --replay " + log + " --check",
                             &output);
  }
  int check_plain(const std::string& log) {
    return test::run_command(test::brain_binary() + " --config " +
                                 test::config_path("natural-training.yaml") + " --replay " + log + " --check",
                             &output);
  }

  std::filesystem::path dir_;
  std::string output;
  const bridge::Channels channels_;
  const core::StudySets sets_ = core::load_study_sets(test::config_path("study-sets.yaml"));
  const core::BrainConfig config_ = core::load_brain_config(test::config_path("natural-training.yaml"));
};

TEST_F(Replay, TheOldStudySessionHoldsWhatTheReadmeSays) {
  const auto events = read_events(kOldStudyLog);
  EXPECT_EQ(count(events, "SENSOR_FRAME"), kOldLogFrames);
  EXPECT_EQ(count(events, "BRAIN_STATE"), kOldLogAnswers);
  EXPECT_EQ(count(events, "ACTION_COMMAND"), kOldLogAnswers);
  EXPECT_GT(count(events, "BRAIN_HEARTBEAT"), 0);
  EXPECT_GT(count(events, "BODY_HEARTBEAT"), 0);
  EXPECT_EQ(count(events, "STUDY_TRIAL"), 4);
  EXPECT_EQ(count(events, "BRAIN_INSTALLED"), 5);
}

// Recorded at schema version 1 by an older build: today's brain reproduces every
// action command and brain state of it.
TEST_F(Replay, TheOldStudySessionReplaysBitForBit) {
  const auto result = bridge::replay_study_log(kOldStudyLog, sets_, channels_);
  EXPECT_EQ(result.frames, kOldLogFrames);
  EXPECT_EQ(result.frames_dropped, 0);
  EXPECT_EQ(result.recorded_states.size(), static_cast<std::size_t>(kOldLogAnswers));
  EXPECT_EQ(result.recorded_commands.size(), static_cast<std::size_t>(kOldLogAnswers));
  EXPECT_EQ(bridge::check_replay(result, channels_), "");

  ASSERT_EQ(check_study(kOldStudyLog), 0) << output;
  EXPECT_NE(
      output.find("76 brain states and 76 action commands from 219 sensor frames (0 dropped), identical"),
      std::string::npos)
      << output;
}

// Version 2 added publish_failures, a new layout: the fingerprint of a version-1
// heartbeat is not this type's, so every reader refuses it as another type rather
// than misreading its fields.
TEST_F(Replay, TheOldSessionsHeartbeatsAreRefusedAsAnotherType) {
  int heartbeats = 0;
  for (const auto& event : read_events(kOldStudyLog)) {
    if (event.channel != "BRAIN_HEARTBEAT" && event.channel != "BODY_HEARTBEAT") continue;
    ++heartbeats;
    lcmt_heartbeat heartbeat;
    bridge::prepare(heartbeat);
    const char* problem = nullptr;
    EXPECT_EQ(bridge::decode_checked(event.data.data(), event.data.size(), heartbeat, problem),
              bridge::Verdict::kWrongType)
        << event.channel << " " << heartbeats;
  }
  EXPECT_GT(heartbeats, 200);
  EXPECT_EQ(lcmt_heartbeat::SCHEMA_VERSION, 2);
}

// What reads a session's log (frames, brain states, marks) reads the old one as before.
TEST_F(Replay, TheOldSessionStillMakesTheStudyReportAndThePlot) {
  const std::string bin = KLOPFDOG_BIN_DIR;
  ASSERT_EQ(test::run_command(bin + "/klopfdog-study-report --power --out " + (dir_ / "report").string() +
                                  " " + kOldStudyLog,
                              &output),
            0)
      << output;
  EXPECT_NE(output.find("2 trials from 1 logs"), std::string::npos) << output;
  EXPECT_EQ(output.find("refused"), std::string::npos) << output;  // its marks are all good ones
  EXPECT_TRUE(std::filesystem::file_size(dir_ / "report" / "trials.csv") > 0);
  EXPECT_TRUE(std::filesystem::file_size(dir_ / "report" / "power.png") > 0);  // --power, as merge's
  const auto plot = (dir_ / "brain.png").string();
  ASSERT_EQ(test::run_command(bin + "/klopfdog-plot-brain --log " + kOldStudyLog + " --out " + plot, &output),
            0)
      << output;
  EXPECT_GT(std::filesystem::file_size(plot), 1000u);
}

TEST_F(Replay, AGoodPlainSessionPasses) {
  const auto events = plain_session("natural-training.yaml");
  ASSERT_GT(count(events, "ACTION_COMMAND"), 10);
  const auto log = log_of(events, "plain.lcmlog");
  const auto result = bridge::replay_log(log, config_, channels_, "", nullptr);
  EXPECT_EQ(result.replayed_commands.size(), result.recorded_commands.size());
  EXPECT_EQ(bridge::check_replay(result, channels_), "");
  EXPECT_EQ(check_plain(log), 0) << output;
  EXPECT_NE(output.find("identical to the log"), std::string::npos) << output;
}

TEST_F(Replay, AnEmptyLogIsRefused) {
  const auto log = log_of({}, "empty.lcmlog");
  EXPECT_EQ(bridge::check_replay(bridge::replay_log(log, config_, channels_, "", nullptr), channels_),
            "the log holds no sensor frames on SENSOR_FRAME: nothing to replay");
  EXPECT_EQ(check_plain(log), 1) << output;
  EXPECT_NE(output.find("no sensor frames on SENSOR_FRAME"), std::string::npos) << output;
}

// The frames of another dog's channels are not this one's: as good as none.
TEST_F(Replay, ALogOfAnotherDogHasNoSensorFramesForThisOne) {
  EXPECT_EQ(test::run_command(test::brain_binary() + " --config " +
                                  test::config_path("natural-training.yaml") + " --dog rex --replay " +
                                  log_of(plain_session("natural-training.yaml"), "p") + " --check",
                              &output),
            1);
  EXPECT_NE(output.find("no sensor frames on rex/SENSOR_FRAME"), std::string::npos) << output;
}

// Without brain states nothing checks the replay: a log of frames alone must not pass.
TEST_F(Replay, ALogWithoutBrainStatesIsRefused) {
  const auto plain =
      log_of(without(plain_session("natural-training.yaml"), "BRAIN_STATE"), "no-states.lcmlog");
  EXPECT_EQ(check_plain(plain), 1) << output;
  EXPECT_NE(output.find("no brain states on BRAIN_STATE"), std::string::npos) << output;

  const auto study = log_of(without(read_events(kOldStudyLog), "BRAIN_STATE"), "study-no-states.lcmlog");
  EXPECT_EQ(bridge::check_replay(bridge::replay_study_log(study, sets_, channels_), channels_),
            "the log holds no brain states on BRAIN_STATE: nothing to check the replay against");
  EXPECT_EQ(check_study(study), 1) << output;
  EXPECT_NE(output.find("no brain states"), std::string::npos) << output;
}

// The states all match; one command the brain did not give fails the check, named.
TEST_F(Replay, OneAlteredActionCommandFailsNamingIt) {
  const auto plain = log_of(with_command_altered(plain_session("natural-training.yaml"), 20,
                                                 lcmt_action_command::ACTION_BACKWARD, "backward"),
                            "plain-altered.lcmlog");
  EXPECT_EQ(check_plain(plain), 1) << output;
  EXPECT_NE(output.find("action command 20 differs: the log's is backward (2) at step 20"), std::string::npos)
      << output;

  const auto study =
      log_of(with_command_altered(read_events(kOldStudyLog), 30, lcmt_action_command::ACTION_STAND, "stand"),
             "study-altered.lcmlog");
  EXPECT_EQ(check_study(study), 1) << output;
  EXPECT_NE(output.find("action command 30 differs: the log's is stand (4)"), std::string::npos) << output;
}

TEST_F(Replay, AMissingActionCommandFails) {
  auto events = read_events(kOldStudyLog);
  const auto last = std::find_if(events.rbegin(), events.rend(),
                                 [](const LogEvent& e) { return e.channel == "ACTION_COMMAND"; });
  ASSERT_NE(last, events.rend());
  events.erase(std::next(last).base());
  const auto result = bridge::replay_study_log(log_of(events, "study-short.lcmlog"), sets_, channels_);
  EXPECT_EQ(bridge::check_replay(result, channels_), "the log holds 75 action commands, the replay made 76");
}

TEST_F(Replay, OneAlteredBrainStateFailsNamingIt) {
  auto events = read_events(kOldStudyLog);
  int index = 0;
  for (auto& event : events) {
    if (event.channel == "BRAIN_STATE" && index++ == 40) event.data.back() ^= 0x01;
  }
  ASSERT_GT(index, 40);
  EXPECT_EQ(check_study(log_of(events, "study-state.lcmlog")), 1) << output;
  EXPECT_NE(output.find("brain state 40 differs"), std::string::npos) << output;
}

}  // namespace
}  // namespace klopfdog

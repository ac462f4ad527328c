#include "klopfdog/bridge/brain_replay.hpp"

#include <lcm/eventlog.h>

#include <algorithm>
#include <memory>
#include <ostream>

#include "klopfdog/bridge/brain_runner.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/core/protocol.hpp"
#include "klopfdog/core/weights_file.hpp"

namespace klopfdog::bridge {

namespace {

template <class Message>
void append_encoded(EncodedMessages& to, const Message& message) {
  auto& bytes = to.emplace_back(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
}

// Keeps what a live brain would have published, encoded.
class RecordingSink final : public BrainSink {
 public:
  RecordingSink(ReplayResult& result, std::ostream* trace, const core::BrainConfig& config)
      : result_(result), trace_(trace), config_(config) {}
  void attach(const core::Network& network) { network_ = &network; }

  void stimulus_event(const lcmt_stimulus_event&) noexcept override {}
  void action_command(const lcmt_action_command& message) noexcept override {
    append_encoded(result_.replayed_commands, message);
  }
  void brain_state(const lcmt_brain_state& message) noexcept override {
    append_encoded(result_.replayed_states, message);
    if (trace_ && network_) core::write_trace_row(*trace_, message.step, *network_, config_);
  }

 private:
  ReplayResult& result_;
  std::ostream* trace_;
  const core::BrainConfig& config_;
  const core::Network* network_ = nullptr;
};

struct LogCloser {
  void operator()(lcm_eventlog_t* log) const { lcm_eventlog_destroy(log); }
};
struct EventFreer {
  void operator()(lcm_eventlog_event_t* event) const { lcm_eventlog_free_event(event); }
};

using Log = std::unique_ptr<lcm_eventlog_t, LogCloser>;
using Event = std::unique_ptr<lcm_eventlog_event_t, EventFreer>;

Log open_log(const std::string& path) {
  Log log(lcm_eventlog_create(path.c_str(), "r"));
  if (!log) throw ReplayError("cannot read the LCM log " + path);
  return log;
}

std::string channel_of(const lcm_eventlog_event_t& event) {
  return {event.channel, static_cast<std::size_t>(event.channellen)};
}

std::vector<std::uint8_t> bytes_of(const lcm_eventlog_event_t& event) {
  const auto* data = static_cast<const std::uint8_t*>(event.data);
  return {data, data + event.datalen};
}

// One accepted install of a study session: what was installed, after which frame.
struct Install {
  std::int64_t after_frame_number;
  lcmt_brain_select select;
};

// The accepted installs of a study session, in the order the brain made them.
std::vector<Install> installs_in(const std::string& path, const Channels& channels) {
  auto log = open_log(path);
  std::vector<Install> installs;
  lcmt_brain_installed answer;
  prepare(answer);
  while (Event event{lcm_eventlog_read_next_event(log.get())}) {
    const char* problem = nullptr;
    if (channel_of(*event) != channels.brain_installed ||
        decode_checked(event->data, static_cast<std::size_t>(event->datalen), answer, problem) !=
            Verdict::kAccepted ||
        !answer.accepted) {
      continue;
    }
    lcmt_brain_select select;
    prepare(select);
    select.utime = answer.utime;
    select.request = answer.request < 0 ? 0 : answer.request;
    select.set = answer.set;
    select.phase = answer.phase;
    select.action = answer.action;
    installs.push_back({answer.after_frame_number, select});
  }
  if (installs.empty())
    throw ReplayError("the log " + path + " holds no accepted BRAIN_INSTALLED: not a study session");
  return installs;
}

// The frame a recorded brain state or action command answers; -1 when it does not decode.
template <class Message>
std::int64_t frame_number_of(const lcm_eventlog_event_t& event) {
  Message message;
  return decode_recorded(event.data, event.datalen, message) ? message.frame_number : -1;
}

// A recorded brain state or action command of a study session and the frame it answers.
struct Answer {
  std::int64_t frame;
  std::vector<std::uint8_t> bytes;
};

// Only the answers to frames the log holds: a log cut while messages were in flight
// may end with a frame whose answers it missed, or answers whose frame it missed.
void keep_answers_up_to(std::vector<Answer>& answers, std::int64_t last_frame, EncodedMessages& to) {
  for (auto& answer : answers) {
    if (answer.frame <= last_frame) to.push_back(std::move(answer.bytes));
  }
}

}  // namespace

ReplayResult replay_study_log(const std::string& log_path, const core::StudySets& sets,
                              const Channels& channels) {
  const auto installs = installs_in(log_path, channels);
  const std::int64_t first_frame_after = installs.front().after_frame_number;
  ReplayResult result;
  RecordingSink sink(result, nullptr, sets.sets.front().training);
  BrainRunner brain(sets, sink);
  std::size_t next = 0;
  Inbox<lcmt_sensor_frame> frames(
      nullptr, channels.sensor_frame,
      [&](const lcmt_sensor_frame& f) {
        if (f.frame_number <= first_frame_after) return;
        for (; next < installs.size() && installs[next].after_frame_number < f.frame_number; ++next) {
          brain.select(installs[next].select);
        }
        brain.on_update(f);
      },
      {}, "klopfdog replay");
  for (; next < installs.size() && installs[next].after_frame_number <= first_frame_after; ++next) {
    brain.select(installs[next].select);
  }
  std::vector<Answer> states, commands;
  std::int64_t last_frame = -1;
  auto log = open_log(log_path);
  while (Event event{lcm_eventlog_read_next_event(log.get())}) {
    const auto channel = channel_of(*event);
    if (channel == channels.sensor_frame) {
      ++result.frames;
      if (!frames.accept(event->data, static_cast<std::size_t>(event->datalen))) ++result.frames_dropped;
      last_frame = std::max(last_frame, brain.active().last_frame_number());
    } else if (channel == channels.brain_state || channel == channels.action_command) {
      const bool state = channel == channels.brain_state;
      const auto frame =
          state ? frame_number_of<lcmt_brain_state>(*event) : frame_number_of<lcmt_action_command>(*event);
      if (frame > first_frame_after) (state ? states : commands).push_back({frame, bytes_of(*event)});
    }
  }
  keep_answers_up_to(states, last_frame, result.recorded_states);
  keep_answers_up_to(commands, last_frame, result.recorded_commands);
  return result;
}

ReplayResult replay_log(const std::string& log_path, const core::BrainConfig& config,
                        const Channels& channels, const std::string& weights_path, std::ostream* trace) {
  auto log = open_log(log_path);
  ReplayResult result;
  RecordingSink sink(result, trace, config);
  BrainRunner brain(config, sink);
  auto& network = brain.active().network();
  if (!weights_path.empty()) core::load_weights(network, config, weights_path);
  sink.attach(network);
  if (trace) core::write_trace_header(*trace, network, config);
  Inbox<lcmt_sensor_frame> frames(
      nullptr, channels.sensor_frame, [&](const lcmt_sensor_frame& f) { brain.on_update(f); }, {},
      "klopfdog replay");
  while (Event event{lcm_eventlog_read_next_event(log.get())}) {
    const auto channel = channel_of(*event);
    if (channel == channels.sensor_frame) {
      ++result.frames;
      if (!frames.accept(event->data, static_cast<std::size_t>(event->datalen))) ++result.frames_dropped;
    } else if (channel == channels.brain_state) {
      result.recorded_states.push_back(bytes_of(*event));
    } else if (channel == channels.action_command) {
      result.recorded_commands.push_back(bytes_of(*event));
    }
  }
  return result;
}

namespace {

// "step S, frame F" of an encoded brain state, for a reader looking for it in the log.
std::string describe_state(const std::vector<std::uint8_t>& bytes) {
  lcmt_brain_state state;
  if (!decode_recorded(bytes.data(), static_cast<std::int32_t>(bytes.size()), state))
    return "not a brain state";
  return "step " + std::to_string(state.step) + ", frame " + std::to_string(state.frame_number);
}

// "sit at step S, frame F" of an encoded action command.
std::string describe_command(const std::vector<std::uint8_t>& bytes) {
  lcmt_action_command command;
  if (!decode_recorded(bytes.data(), static_cast<std::int32_t>(bytes.size()), command))
    return "not an action command";
  return command.action_name + " (" + std::to_string(command.action) + ") at step " +
         std::to_string(command.step) + ", frame " + std::to_string(command.frame_number);
}

// "" when equal; otherwise the first message that differs, described from both sides.
std::string first_difference(const std::string& what, const EncodedMessages& replayed,
                             const EncodedMessages& recorded,
                             std::string (*describe)(const std::vector<std::uint8_t>&)) {
  const auto common = std::min(replayed.size(), recorded.size());
  for (std::size_t i = 0; i < common; ++i) {
    if (replayed[i] != recorded[i]) {
      return what + " " + std::to_string(i) + " differs: the log's is " + describe(recorded[i]) +
             ", the replay's " + describe(replayed[i]);
    }
  }
  if (replayed.size() != recorded.size()) {
    return "the log holds " + std::to_string(recorded.size()) + " " + what + "s, the replay made " +
           std::to_string(replayed.size());
  }
  return "";
}

}  // namespace

std::string check_replay(const ReplayResult& result, const Channels& channels) {
  if (result.frames == 0)
    return "the log holds no sensor frames on " + channels.sensor_frame + ": nothing to replay";
  if (result.recorded_states.empty())
    return "the log holds no brain states on " + channels.brain_state +
           ": nothing to check the replay against";
  auto difference =
      first_difference("brain state", result.replayed_states, result.recorded_states, describe_state);
  if (difference.empty()) {
    difference = first_difference("action command", result.replayed_commands, result.recorded_commands,
                                  describe_command);
  }
  return difference;
}

}  // namespace klopfdog::bridge

#include "klopfdog/bridge/brain_replay.hpp"

#include <lcm/eventlog.h>

#include <algorithm>
#include <memory>
#include <ostream>

#include "klopfdog/bridge/brain_node.hpp"
#include "klopfdog/bridge/study_brain.hpp"
#include "klopfdog/core/protocol.hpp"
#include "klopfdog/core/weights_file.hpp"

namespace klopfdog::bridge {

namespace {

// Keeps what a live brain would have published, encoded.
class RecordingSink final : public BrainSink {
 public:
  RecordingSink(ReplayResult& result, std::ostream* trace, const core::BrainConfig& config)
      : result_(result), trace_(trace), config_(config) {}
  void attach(const core::Network& network) { network_ = &network; }

  void stimulus_event(const lcmt_stimulus_event&) noexcept override {}
  void action_command(const lcmt_action_command&) noexcept override {}
  void brain_state(const lcmt_brain_state& message) noexcept override {
    auto& bytes = result_.replayed.emplace_back(static_cast<std::size_t>(message.getEncodedSize()));
    message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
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
    if (std::string(event->channel, static_cast<std::size_t>(event->channellen)) !=
            channels.brain_installed ||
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

std::int64_t frame_number_of_state(const lcm_eventlog_event_t& event) {
  lcmt_brain_state state;
  return state.decode(event.data, 0, event.datalen) >= 0 ? state.frame_number : -1;
}

}  // namespace

ReplayResult replay_study_log(const std::string& log_path, const core::StudySets& sets,
                              const Channels& channels) {
  const auto installs = installs_in(log_path, channels);
  const std::int64_t first_frame_after = installs.front().after_frame_number;
  ReplayResult result;
  RecordingSink sink(result, nullptr, sets.sets.front().training);
  StudyBrain brain(sets, sink);
  std::size_t next = 0;
  Inbox<lcmt_sensor_frame> frames(
      nullptr, channels.sensor_frame,
      [&](const lcmt_sensor_frame& f) {
        if (f.frame_number <= first_frame_after) return;
        for (; next < installs.size() && installs[next].after_frame_number < f.frame_number; ++next) {
          brain.select(installs[next].select);
        }
        brain.on_frame(f);
      },
      {}, "klopfdog replay");
  for (; next < installs.size() && installs[next].after_frame_number <= first_frame_after; ++next) {
    brain.select(installs[next].select);
  }
  // Only the states of frames the log holds: a log cut while messages were in flight
  // may end with a frame whose state it missed, or a state whose frame it missed.
  std::vector<std::pair<std::int64_t, std::vector<std::uint8_t>>> states;
  std::int64_t last_frame = -1;
  auto log = open_log(log_path);
  while (Event event{lcm_eventlog_read_next_event(log.get())}) {
    const std::string channel(event->channel, static_cast<std::size_t>(event->channellen));
    if (channel == channels.sensor_frame) {
      ++result.frames;
      if (!frames.accept(event->data, static_cast<std::size_t>(event->datalen))) ++result.frames_dropped;
      last_frame = std::max(last_frame, brain.active().last_frame_number());
    } else if (channel == channels.brain_state) {
      const auto frame = frame_number_of_state(*event);
      const auto* data = static_cast<const std::uint8_t*>(event->data);
      if (frame > first_frame_after)
        states.emplace_back(frame, std::vector<std::uint8_t>(data, data + event->datalen));
    }
  }
  for (auto& [frame, bytes] : states) {
    if (frame <= last_frame) result.recorded.push_back(std::move(bytes));
  }
  return result;
}

ReplayResult replay_log(const std::string& log_path, const core::BrainConfig& config,
                        const Channels& channels, const std::string& weights_path, std::ostream* trace) {
  auto log = open_log(log_path);
  ReplayResult result;
  RecordingSink sink(result, trace, config);
  BrainNode brain(config, sink);
  if (!weights_path.empty()) core::load_weights(brain.network(), config, weights_path);
  sink.attach(brain.network());
  if (trace) core::write_trace_header(*trace, brain.network(), config);
  Inbox<lcmt_sensor_frame> frames(
      nullptr, channels.sensor_frame, [&](const lcmt_sensor_frame& f) { brain.on_frame(f); }, {},
      "klopfdog replay");
  while (Event event{lcm_eventlog_read_next_event(log.get())}) {
    const std::string channel(event->channel, static_cast<std::size_t>(event->channellen));
    if (channel == channels.sensor_frame) {
      ++result.frames;
      if (!frames.accept(event->data, event->datalen)) ++result.frames_dropped;
    } else if (channel == channels.brain_state) {
      const auto* data = static_cast<const std::uint8_t*>(event->data);
      result.recorded.emplace_back(data, data + event->datalen);
    }
  }
  return result;
}

std::string compare_brain_states(const ReplayResult& result) {
  const auto common = std::min(result.replayed.size(), result.recorded.size());
  for (std::size_t i = 0; i < common; ++i) {
    if (result.replayed[i] != result.recorded[i]) return "brain state " + std::to_string(i) + " differs";
  }
  if (result.replayed.size() != result.recorded.size()) {
    return "the log holds " + std::to_string(result.recorded.size()) + " brain states, the replay made " +
           std::to_string(result.replayed.size());
  }
  return "";
}

}  // namespace klopfdog::bridge

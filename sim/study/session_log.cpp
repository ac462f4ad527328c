#include "klopfdog/study/session_log.hpp"

#include <lcm/eventlog.h>

#include <stdexcept>
#include <vector>

#include "klopfdog/bridge/brain_node.hpp"
#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/convert.hpp"

namespace klopfdog::study {

namespace {

class LogWriter {
 public:
  explicit LogWriter(const std::string& path) : log_(lcm_eventlog_create(path.c_str(), "w")) {
    if (!log_) throw std::runtime_error("cannot write the LCM log " + path);
  }
  ~LogWriter() { lcm_eventlog_destroy(log_); }
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  template <typename Message>
  void write(const std::string& channel, const Message& message) {
    buffer_.resize(static_cast<std::size_t>(message.getEncodedSize()));
    message.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
    lcm_eventlog_event_t event{};
    event.eventnum = next_++;
    event.timestamp = message.utime;
    event.channellen = static_cast<int32_t>(channel.size());
    event.datalen = static_cast<int32_t>(buffer_.size());
    event.channel = const_cast<char*>(channel.c_str());
    event.data = buffer_.data();
    if (lcm_eventlog_write_event(log_, &event) != 0) throw std::runtime_error("cannot write to the LCM log");
  }

 private:
  lcm_eventlog_t* log_;
  std::vector<unsigned char> buffer_;
  int64_t next_ = 0;
};

class LogSink final : public bridge::BrainSink {
 public:
  LogSink(LogWriter& log, const bridge::Channels& channels) : log_(log), channels_(channels) {}
  void stimulus_event(const lcmt_stimulus_event& m) noexcept override { write(channels_.stimulus_event, m); }
  void brain_state(const lcmt_brain_state& m) noexcept override { write(channels_.brain_state, m); }
  void action_command(const lcmt_action_command& m) noexcept override {
    selected_ = m.action;
    write(channels_.action_command, m);
  }
  int8_t last_action() const { return selected_; }

 private:
  template <typename Message>
  void write(const std::string& channel, const Message& m) noexcept {
    try {
      log_.write(channel, m);
    } catch (const std::exception&) {
      ++failed_writes_;
    }
  }
  LogWriter& log_;
  const bridge::Channels& channels_;
  int8_t selected_ = 0;
  long long failed_writes_ = 0;
};

}  // namespace

struct SessionLog::Parts {
  Parts(const std::string& path, const core::BrainConfig& brain, const std::string& dog)
      : channels(dog),
        log(path),
        sink(log, channels),
        brain_node(std::make_unique<bridge::BrainNode>(brain, sink)) {
    bridge::prepare(frame);
    bridge::prepare(trainer);
  }
  bridge::Channels channels;
  LogWriter log;
  LogSink sink;
  std::unique_ptr<bridge::BrainNode> brain_node;
  lcmt_sensor_frame frame;
  lcmt_trainer_command trainer;
  long long disagreements = 0;
};

SessionLog::SessionLog(const std::string& path, SimArena& arena, const core::BrainConfig& brain,
                       const std::string& dog, const std::string& about)
    : arena_(arena),
      study_channel_((dog.empty() ? std::string() : dog + "/") + "STUDY_TRIAL"),
      parts_(std::make_unique<Parts>(path, brain, dog)) {
  if (!about.empty()) mark(about);
}

void SessionLog::mark(const std::string& note) {
  auto m = parts_->trainer;
  m.utime = arena_.last_frame().utime;
  m.kind = lcmt_trainer_command::KIND_HAND_AWAY;  // unused here: only the note counts on this channel
  m.note = note.substr(0, 256);
  parts_->log.write(study_channel_, m);
}

std::int64_t SessionLog::last_frame_utime() const { return arena_.last_frame().utime; }

void SessionLog::install_brain(const core::BrainConfig& brain) {
  arena_.install_brain(brain);
  parts_->brain_node = std::make_unique<bridge::BrainNode>(brain, parts_->sink);
}

SessionLog::~SessionLog() = default;

void SessionLog::trainer(int kind, const std::string& sensor) {
  auto& m = parts_->trainer;
  m.utime = arena_.last_frame().utime;
  m.kind = static_cast<int8_t>(kind);
  m.sensor = sensor;
  const auto ball = arena_.body().ground_truth().ball_position;
  m.ball_position[0] = kind == lcmt_trainer_command::KIND_SHOW_BALL ? ball.x : 0.0;
  m.ball_position[1] = kind == lcmt_trainer_command::KIND_SHOW_BALL ? ball.y : 0.0;
  m.ball_position[2] = kind == lcmt_trainer_command::KIND_SHOW_BALL ? ball.z : 0.0;
  parts_->log.write(parts_->channels.trainer_command, m);
}

void SessionLog::press(Touch t) {
  arena_.press(t);
  trainer(lcmt_trainer_command::KIND_PRESS, touch_name(t));
}
void SessionLog::release(Touch t) {
  arena_.release(t);
  trainer(lcmt_trainer_command::KIND_RELEASE, touch_name(t));
}
void SessionLog::hold_hand_at_chest() {
  arena_.hold_hand_at_chest();
  trainer(lcmt_trainer_command::KIND_HAND_AT_CHEST, "");
}
void SessionLog::remove_hand() {
  arena_.remove_hand();
  trainer(lcmt_trainer_command::KIND_HAND_AWAY, "");
}
void SessionLog::show_ball(const BallPlacement& placement) {
  arena_.show_ball(placement);
  trainer(lcmt_trainer_command::KIND_SHOW_BALL, "");
}
void SessionLog::hide_ball() {
  arena_.hide_ball();
  trainer(lcmt_trainer_command::KIND_HIDE_BALL, "");
}

const Observation& SessionLog::advance() {
  const auto& now = arena_.advance();
  bridge::to_message(arena_.last_frame(), now.stimuli, parts_->frame);
  parts_->log.write(parts_->channels.sensor_frame, parts_->frame);
  parts_->brain_node->on_frame(parts_->frame);
  if (parts_->brain_node->last_frame_stepped()) {
    const int selected = parts_->brain_node->state().selected;
    if (selected != now.selected) ++parts_->disagreements;
  }
  return now;
}

long long SessionLog::disagreements() const { return parts_->disagreements; }

}  // namespace klopfdog::study

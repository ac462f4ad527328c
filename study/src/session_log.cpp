#include "klopfdog/study/session_log.hpp"

#include <lcm/eventlog.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/validate.hpp"

namespace klopfdog::study {

namespace {

// One LCM event log, written at PATH.partial until finish() renames it.
class LogWriter {
 public:
  LogWriter(std::string path, LogMirror* mirror)
      : mirror_(mirror),
        path_(std::move(path)),
        partial_(path_ + ".partial"),
        log_(lcm_eventlog_create(partial_.c_str(), "w")) {
    if (!log_) throw std::runtime_error("cannot write the LCM log " + partial_);
  }
  ~LogWriter() {
    if (log_) lcm_eventlog_destroy(log_);
  }
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // False when the event could not be written (counted; finish() reports it).
  template <typename Message>
  bool write(const std::string& channel, const Message& message) noexcept {
    const int size = message.getEncodedSize();
    if (!log_ || size < 0) return failed();
    if (buffer_.size() < static_cast<std::size_t>(size)) return failed();  // reserved at the start: see below
    message.encode(buffer_.data(), 0, size);
    if (mirror_) mirror_->written(channel, buffer_.data(), size);
    lcm_eventlog_event_t event{};
    event.eventnum = next_++;
    event.timestamp = message.utime;
    event.channellen = static_cast<int32_t>(channel.size());
    event.datalen = size;
    event.channel = const_cast<char*>(channel.c_str());
    event.data = buffer_.data();
    return lcm_eventlog_write_event(log_, &event) == 0 || failed();
  }

  void finish() {
    if (!log_) return;
    lcm_eventlog_destroy(log_);
    log_ = nullptr;
    if (failures_ > 0) {
      throw std::runtime_error(std::to_string(failures_) + " messages could not be written to " + partial_ +
                               " (kept there)");
    }
    if (std::rename(partial_.c_str(), path_.c_str()) != 0)
      throw std::runtime_error("cannot move " + partial_ + " to " + path_);
  }
  long long failures() const { return failures_; }

 private:
  bool failed() {
    ++failures_;
    return false;
  }
  LogMirror* mirror_;
  std::string path_, partial_;
  lcm_eventlog_t* log_;
  std::vector<unsigned char> buffer_ = std::vector<unsigned char>(64 * 1024);  // the largest message fits
  int64_t next_ = 0;
  long long failures_ = 0;
};

std::int8_t kind_of(TrainerAct::Kind kind) {
  switch (kind) {
    case TrainerAct::Kind::kPress: return lcmt_trainer_command::KIND_PRESS;
    case TrainerAct::Kind::kRelease: return lcmt_trainer_command::KIND_RELEASE;
    case TrainerAct::Kind::kHandAtChest: return lcmt_trainer_command::KIND_HAND_AT_CHEST;
    case TrainerAct::Kind::kHandAway: return lcmt_trainer_command::KIND_HAND_AWAY;
    case TrainerAct::Kind::kShowBall: return lcmt_trainer_command::KIND_SHOW_BALL;
    case TrainerAct::Kind::kHideBall: return lcmt_trainer_command::KIND_HIDE_BALL;
  }
  return lcmt_trainer_command::KIND_HAND_AWAY;
}

}  // namespace

struct SessionLog::Parts final : ChannelRecorder {
  Parts(const std::string& path, const std::string& dog, LogMirror* mirror)
      : channels(dog), log(path, mirror) {
    bridge::prepare(trainer);
  }
  void sensor_update(const lcmt_sensor_frame& m) noexcept override { log.write(channels.sensor_frame, m); }
  void stimulus_event(const lcmt_stimulus_event& m) noexcept override {
    log.write(channels.stimulus_event, m);
  }
  void brain_state(const lcmt_brain_state& m) noexcept override { log.write(channels.brain_state, m); }
  void action_command(const lcmt_action_command& m) noexcept override {
    log.write(channels.action_command, m);
  }

  bridge::Channels channels;
  LogWriter log;
  lcmt_trainer_command trainer;
};

SessionLog::SessionLog(const std::string& path, Arena& arena, const std::string& dog,
                       const std::string& about, LogMirror* mirror)
    : ArenaWrapper(arena), parts_(std::make_unique<Parts>(path, dog, mirror)) {
  if (!inner_.record(parts_.get()))
    throw std::invalid_argument("this arena's messages cannot be recorded here");
  if (!about.empty()) mark(about);
}

SessionLog::~SessionLog() { inner_.record(nullptr); }

void SessionLog::finish() {
  inner_.record(nullptr);
  parts_->log.finish();
}

long long SessionLog::failed_writes() const { return parts_->log.failures(); }

void SessionLog::mark(const std::string& note) {
  auto m = parts_->trainer;
  m.utime = last_update_utime();
  m.kind = lcmt_trainer_command::KIND_HAND_AWAY;  // unused here: only the note counts on this channel
  m.sensor.clear();                               // a mark is no press: a valid trainer command
  m.note = note.substr(0, 256);
  parts_->log.write(parts_->channels.study_trial, m);
}

void SessionLog::trainer(int kind, const std::string& sensor) {
  auto& m = parts_->trainer;
  m.utime = last_update_utime();
  m.kind = static_cast<int8_t>(kind);
  m.sensor = sensor;
  const bool shown = kind == lcmt_trainer_command::KIND_SHOW_BALL;
  const auto& ball = inner_.observation().ball_m;
  for (int k = 0; k < 3; ++k) m.ball_position[k] = shown ? ball[static_cast<std::size_t>(k)] : 0.0;
  parts_->log.write(parts_->channels.trainer_command, m);
}

// The act as the body would hear it from a trainer on TRAINER_COMMAND.
void SessionLog::act(const TrainerAct& act) {
  inner_.act(act);
  using Kind = TrainerAct::Kind;
  const bool touch = act.kind == Kind::kPress || act.kind == Kind::kRelease;
  trainer(kind_of(act.kind), touch ? hal::touch_sensor_name(act.touch) : "");
}

}  // namespace klopfdog::study

// One participant's session of the web study: the simulated dog with its brain (the
// one brain path, in process), at 1x real time on a thread of its own, the paper's
// study (section 6) run on it step by step, and the live view sent out 15 times a
// second. Everything the dog and the brain do and every trial mark go into the
// session's LCM log (the format study-console writes) and, the same bytes, onto the
// LCM channels under the session's own dog name.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "klopfdog/robot/hal.hpp"

namespace klopfdog::web {

// What a participant's page asks of the session (validated by the server).
struct Command {
  enum class Kind { kPress, kRelease, kChest, kBall, kConsent, kBegin, kGiveUp, kTask, kReleaseAll };
  Kind kind = Kind::kReleaseAll;
  hal::TouchSensor touch = hal::TouchSensor::kHead;
  bool on = false;                      // kChest, kBall
  double ahead_m = 0.45, left_m = 0.0;  // kBall, when on
};

// One picture of the session, as the page gets it: the state as JSON text and the two
// views as JPEG, each led by its kind byte (1 nose camera, 2 third-person view).
struct LiveFrame {
  std::string state_json;
  std::vector<unsigned char> camera_jpeg, outside_jpeg;
};

struct SessionSetup {
  std::string invite;    // the participant's token: names the log
  int participant = 0;   // 0, 1, ...: the subject number; its parity orders the two sets
  std::string dog;       // the channels' dog name
  std::string log_path;  // the session's LCM log (written at .partial until it ends)
  std::string lcm_url;   // "" : no live channels
  std::string study_sets_path;
};

// The session's phase and clock, for the experimenter's page.
struct SessionStatus {
  std::string step;  // consent, instructions, finding, training, task, done
  double time_s = 0.0;
  bool finished = false;  // the log is closed
  std::string error;      // why the session stopped early, if it did
};

class ParticipantSession {
 public:
  using FrameSink = std::function<void(std::shared_ptr<const LiveFrame>)>;

  // Starts the dog and the session's thread; throws std::runtime_error when the
  // dog or the log cannot be made. `sink` is called on the session's thread.
  ParticipantSession(const SessionSetup& setup, FrameSink sink);
  ~ParticipantSession();  // ends the session (as end())
  ParticipantSession(const ParticipantSession&) = delete;
  ParticipantSession& operator=(const ParticipantSession&) = delete;

  // Thread-safe. False when the queue is full (the command is dropped).
  bool post(const Command& command);
  // The participant's socket came or went: going ends a running trial as failed and
  // lets go of everything; a session nobody rejoins in a minute ends.
  void connected(bool yes);
  // Ends the session: a running trial ends as failed and the log is closed. Waits.
  void end();
  SessionStatus status() const;

 private:
  struct Study;
  void run() noexcept;

  FrameSink sink_;
  std::unique_ptr<Study> study_;
  mutable std::mutex mutex_;
  std::vector<Command> inbox_;
  bool connected_ = false;
  std::optional<std::chrono::steady_clock::time_point> disconnected_at_;
  SessionStatus status_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace klopfdog::web

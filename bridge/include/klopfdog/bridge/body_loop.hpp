// The one body loop: what `klopfdog body` runs for the simulated or the real dog, and
// what anything else that runs a body on the channels runs (the study's arena over LCM).
// Each step reads one sensor update from the HAL, derives its stimuli, publishes it
// and the body's action events, and carries out the brain's commands as they arrive;
// the watchdog stops the dog after 500 ms of wall-clock silence from the brain, in
// every pace, and lets the brain drive it again once it is heard (docs/channels.md).
//
// Pacing: fast (as fast as it can, not waiting for the brain), lockstep (each update
// waits for the brain's ack, falling back to the wall clock while the brain is silent),
// wall (one update per 32 ms of wall-clock time) or robot (the body's own clock: a real
// dog's updates arrive every 32 ms).
//
// Real-time rule: after construction a step allocates nothing but what the hooks do.
#pragma once

#include <chrono>
#include <csignal>
#include <cstdint>
#include <functional>

#include "klopfdog/bridge/body_link.hpp"
#include "klopfdog/robot/hal.hpp"
#include "klopfdog/robot/stimuli.hpp"

namespace klopfdog::bridge {

enum class Pace { kFast, kLockstep, kWall, kRobot };
const char* pace_name(Pace pace);
bool parse_pace(const std::string& text, Pace* pace);  // fast, lockstep or wall

inline constexpr std::chrono::milliseconds kHeartbeatEvery{100};
inline constexpr std::chrono::milliseconds kLockstepWait{100};

class BodyLoop {
 public:
  using Clock = std::chrono::steady_clock;
  struct Hooks {
    std::function<void(const lcmt_trainer_command&)>
        trainer;                                          // may be empty: trainer commands are only counted
    std::function<void(std::int64_t utime)> before_step;  // e.g. the real dog's link health; may be empty
    // Pace::kRobot: whether the body has an update waiting, and a descriptor readable when one arrives.
    std::function<bool()> update_waiting;
    int update_fd = -1;
  };

  // Pace::kRobot without both robot hooks throws std::invalid_argument: without the
  // descriptor the loop would notice the dog's update only when LCM traffic or its 40 ms
  // timeout woke it (the round trip's median grew from about 1 ms to 13 ms so).
  BodyLoop(hal::Body& body, Transport& transport, const Channels& channels,
           const hal::Calibration& calibration, Pace pace, Hooks hooks);

  // One sensor update through the watchdog, the HAL and the channels, and the body's
  // heartbeat when due. False when the body gave no update (stopped, or the real dog's
  // link is down): the brain then just waits.
  bool step() noexcept;
  // Waits as the pace says after the `steps`-th step since `start`; returns early once
  // `*stop` is set.
  void pace(Clock::time_point start, long long steps, const volatile std::sig_atomic_t* stop) noexcept;
  // `text` should be a short fixed text; state -1 takes it from the body's health.
  void publish_heartbeat(const char* text, std::int8_t state = -1) noexcept;

  bool watchdog_tripped() const noexcept { return watchdog_tripped_; }
  const hal::SensorUpdate& last_update() const noexcept { return update_; }
  const hal::Stimuli& stimuli() const noexcept { return deriver_.stimuli(); }
  BodyLink& link() noexcept { return link_; }

 private:
  void on_command(const lcmt_action_command& command) noexcept;
  void watch_the_brain() noexcept;
  void wait_until(Clock::time_point deadline, const volatile std::sig_atomic_t* stop) noexcept;
  void wait_for_the_robot(const volatile std::sig_atomic_t* stop) noexcept;

  hal::Body& body_;
  Pace pace_;
  Hooks hooks_;
  hal::StimulusDeriver deriver_;
  BodyLink link_;
  hal::SensorUpdate update_;
  bool watchdog_tripped_ = false;
  Clock::time_point next_heartbeat_;
};

}  // namespace klopfdog::bridge

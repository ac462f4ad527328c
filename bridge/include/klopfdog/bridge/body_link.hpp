// The body's side of the bridge, for a body process (the simulator's or the real
// robot's): publishes sensor frames, action events and the body's heartbeat;
// receives the brain's commands and heartbeats and the trainer's commands, all
// validated; and keeps what the lockstep and watchdog rules need
// (docs/channels.md). Allocation-free after construction, except the handlers' own work.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/convert.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/bridge/publisher.hpp"

namespace klopfdog::bridge {

inline constexpr std::chrono::milliseconds kBrainWatchdog{500};  // wall clock

class BodyLink {
 public:
  using Clock = std::chrono::steady_clock;
  struct Handlers {
    std::function<void(const lcmt_action_command&)> command;  // required; must not throw
    std::function<void(const lcmt_trainer_command&)>
        trainer;  // may be empty: trainer commands are then only counted
  };

  BodyLink(Transport& transport, const Channels& channels, Handlers handlers);

  // Publishes one frame with its derived stimuli; remembers it as the frame to be acked.
  bool publish_update(const hal::SensorUpdate& frame, const hal::Stimuli& stimuli) noexcept;
  bool publish_event(const actions::ActionEvent& event, std::int64_t utime) noexcept;
  // `text` should be a short fixed text (it is copied into a reserved string).
  bool publish_heartbeat(std::int64_t utime, std::int8_t state, std::int8_t watchdog,
                         const char* text) noexcept;

  // Handles whatever has arrived, waiting up to timeout_ms (or until `also`, a descriptor,
  // is readable). Returns false on an LCM error.
  bool handle(int timeout_ms, int also = -1) noexcept { return transport_.handle(timeout_ms, also) >= 0; }
  // Lockstep: handles messages until the brain has acked the last published frame
  // (its command, if any, has been handled by then) or `timeout` passes.
  bool wait_for_ack(std::chrono::milliseconds timeout) noexcept;
  bool acked() const noexcept;

  // Watchdog: wall-clock time since the brain was last heard (a valid heartbeat or
  // command); since construction when never.
  Clock::duration brain_silence() const noexcept { return Clock::now() - last_heard_; }
  bool brain_silent() const noexcept { return brain_silence() >= kBrainWatchdog; }
  bool brain_heard() const noexcept { return brain_heard_; }
  const lcmt_heartbeat& last_brain_heartbeat() const noexcept { return brain_heartbeat_; }

  // Everything received on the three channels the body listens to, summed.
  InboxCounters counters() const noexcept;

 private:
  Transport& transport_;
  const Channels& channels_;
  Publisher publisher_;
  lcmt_sensor_frame frame_;
  lcmt_action_event event_;
  lcmt_heartbeat heartbeat_;
  lcmt_heartbeat brain_heartbeat_;
  Clock::time_point last_heard_;
  bool brain_heard_ = false;
  long long frames_published_ = 0;
  Inbox<lcmt_action_command> commands_;
  Inbox<lcmt_heartbeat> brain_heartbeats_;
  Inbox<lcmt_trainer_command> trainer_;
};

}  // namespace klopfdog::bridge

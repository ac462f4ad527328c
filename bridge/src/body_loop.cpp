#include "klopfdog/bridge/body_loop.hpp"

#include <algorithm>
#include <stdexcept>

namespace klopfdog::bridge {

namespace {

std::int8_t heartbeat_state(hal::Health health) {
  switch (health) {
    case hal::Health::kRunning: return lcmt_heartbeat::STATE_RUNNING;
    case hal::Health::kStopped: return lcmt_heartbeat::STATE_STOPPED;
    case hal::Health::kFault: return lcmt_heartbeat::STATE_FAULT;
    case hal::Health::kShutDown: return lcmt_heartbeat::STATE_SHUTTING_DOWN;
    default: return lcmt_heartbeat::STATE_STARTING;
  }
}

bool stopping(const volatile std::sig_atomic_t* stop) { return stop && *stop; }

}  // namespace

const char* pace_name(Pace pace) {
  switch (pace) {
    case Pace::kFast: return "fast";
    case Pace::kLockstep: return "lockstep";
    case Pace::kWall: return "wall";
    default: return "robot";
  }
}

bool parse_pace(const std::string& text, Pace* pace) {
  for (const Pace p : {Pace::kFast, Pace::kLockstep, Pace::kWall}) {
    if (text == pace_name(p)) {
      *pace = p;
      return true;
    }
  }
  return false;
}

BodyLoop::BodyLoop(hal::Body& body, Transport& transport, const Channels& channels,
                   const hal::Calibration& calibration, Pace pace, Hooks hooks)
    : body_(body),
      pace_(pace),
      hooks_(std::move(hooks)),
      deriver_(calibration),
      link_(transport, channels,
            {[this](const lcmt_action_command& c) { on_command(c); },
             hooks_.trainer ? hooks_.trainer : [](const lcmt_trainer_command&) {}}),
      next_heartbeat_(Clock::now()) {
  if (pace_ == Pace::kRobot && (!hooks_.update_waiting || hooks_.update_fd < 0))
    throw std::invalid_argument(
        "a body loop paced by the robot needs its update hooks and descriptor (is the body configured?)");
}

// A command is the brain speaking: one that arrives after a trip, even in the same
// poll as the first heartbeat, clears the watchdog and is obeyed.
void BodyLoop::on_command(const lcmt_action_command& command) noexcept {
  watch_the_brain();
  if (!watchdog_tripped_) body_.command(action_of(command));
}

bool BodyLoop::step() noexcept {
  watch_the_brain();
  if (hooks_.before_step) hooks_.before_step(update_.utime);
  const bool read = body_.read_update(update_);
  if (read) {
    link_.publish_update(update_, deriver_.derive(update_));
    actions::ActionEvent event;
    while (body_.poll_event(event)) link_.publish_event(event, update_.utime);
  }
  if (Clock::now() >= next_heartbeat_) publish_heartbeat(watchdog_tripped_ ? "brain silent" : "");
  return read;
}

// 500 ms of wall-clock silence from the brain stops the dog; the brain heard again
// (a heartbeat or a command) lets it drive the dog again.
void BodyLoop::watch_the_brain() noexcept {
  const bool silent = link_.brain_silent();
  if (silent && !watchdog_tripped_) {
    watchdog_tripped_ = true;
    body_.command(actions::kStop);
    publish_heartbeat("brain silent for 500 ms: the dog is stopped");
  } else if (!silent && watchdog_tripped_) {
    watchdog_tripped_ = false;
    publish_heartbeat("brain heard again");
  }
}

void BodyLoop::pace(Clock::time_point start, long long steps,
                    const volatile std::sig_atomic_t* stop) noexcept {
  const auto due = start + steps * std::chrono::milliseconds(ers7::kSensorUpdateMs);
  switch (pace_) {
    case Pace::kFast: link_.handle(0); break;
    case Pace::kLockstep:
      // A silent brain must not freeze the body: keep simulating at about the wall
      // clock, so that the watchdog can act and a restarted brain can join.
      if (!link_.wait_for_ack(kLockstepWait)) wait_until(due, stop);
      break;
    case Pace::kWall: wait_until(due, stop); break;
    case Pace::kRobot: wait_for_the_robot(stop); break;
  }
}

void BodyLoop::wait_until(Clock::time_point deadline, const volatile std::sig_atomic_t* stop) noexcept {
  for (auto now = Clock::now(); now < deadline && !stopping(stop); now = Clock::now()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
    link_.handle(static_cast<int>(std::max<long long>(left, 0)));
  }
}

// One wait for both the brain's messages and the dog's next update, whichever comes
// first: polling for the update would add up to a poll's period to every round trip.
void BodyLoop::wait_for_the_robot(const volatile std::sig_atomic_t* stop) noexcept {
  const auto deadline = Clock::now() + std::chrono::milliseconds(40);
  for (auto now = Clock::now(); !stopping(stop) && !hooks_.update_waiting() && now < deadline;
       now = Clock::now()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1;
    link_.handle(static_cast<int>(left), hooks_.update_fd);
  }
}

void BodyLoop::publish_heartbeat(const char* text, std::int8_t state) noexcept {
  const std::int8_t watchdog =
      watchdog_tripped_ ? lcmt_heartbeat::WATCHDOG_TRIPPED : lcmt_heartbeat::WATCHDOG_OK;
  link_.publish_heartbeat(update_.utime, state >= 0 ? state : heartbeat_state(body_.health()), watchdog,
                          text);
  next_heartbeat_ = Clock::now() + kHeartbeatEvery;
}

}  // namespace klopfdog::bridge

#include "klopfdog/bridge/body_link.hpp"

namespace klopfdog::bridge {

BodyLink::BodyLink(Transport& transport, const Channels& channels, Handlers handlers)
    : transport_(transport),
      channels_(channels),
      publisher_(transport),
      last_heard_(Clock::now()),
      commands_(
          &transport, channels.action_command,
          [this, obey = std::move(handlers.command)](const lcmt_action_command& c) {
            last_heard_ = Clock::now();  // a command is the brain speaking, as much as a heartbeat
            obey(c);
          },
          {}, "klopfdog body"),
      brain_heartbeats_(
          &transport, channels.brain_heartbeat,
          [this](const lcmt_heartbeat& h) {
            if (h.process != "brain") return;
            brain_heartbeat_ = h;  // fits: prepared with the same reserved capacities
            last_heard_ = Clock::now();
            brain_heard_ = true;
          },
          {}, "klopfdog body"),
      trainer_(
          &transport, channels.trainer_command,
          handlers.trainer ? std::move(handlers.trainer) : [](const lcmt_trainer_command&) {}, {},
          "klopfdog body") {
  prepare(frame_);
  prepare(event_);
  prepare(heartbeat_);
  prepare(brain_heartbeat_);
  heartbeat_.process = "body";
}

bool BodyLink::publish_update(const hal::SensorUpdate& frame, const hal::Stimuli& stimuli) noexcept {
  to_message(frame, stimuli, frame_);
  ++frames_published_;
  return publisher_.publish(channels_.sensor_frame, frame_);
}

bool BodyLink::publish_event(const actions::ActionEvent& event, std::int64_t utime) noexcept {
  to_message(event, utime, event_);
  return publisher_.publish(channels_.action_event, event_);
}

bool BodyLink::publish_heartbeat(std::int64_t utime, std::int8_t state, std::int8_t watchdog,
                                 const char* text) noexcept {
  const auto received = counters();
  heartbeat_.utime = utime;
  heartbeat_.state = state;
  heartbeat_.watchdog = watchdog;
  heartbeat_.last_frame_number = frames_published_ > 0 ? frame_.frame_number : -1;
  heartbeat_.messages_received = received.received;
  heartbeat_.dropped_malformed = received.malformed();
  heartbeat_.dropped_invalid = received.invalid;
  heartbeat_.publish_failures = publisher_.failures();
  heartbeat_.text = text ? text : "";
  return publisher_.publish(channels_.body_heartbeat, heartbeat_);
}

bool BodyLink::acked() const noexcept {
  return brain_heard_ && brain_heartbeat_.last_frame_number == frame_.frame_number &&
         brain_heartbeat_.utime == frame_.utime;
}

bool BodyLink::wait_for_ack(std::chrono::milliseconds timeout) noexcept {
  const auto deadline = Clock::now() + timeout;
  while (!acked()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left < 0) return false;
    if (transport_.handle(static_cast<int>(std::min<long long>(left, 10))) < 0) return false;
  }
  return true;
}

InboxCounters BodyLink::counters() const noexcept {
  InboxCounters sum;
  for (const auto* c : {&commands_.counters(), &brain_heartbeats_.counters(), &trainer_.counters()}) {
    sum.received += c->received;
    sum.accepted += c->accepted;
    sum.oversized += c->oversized;
    sum.truncated += c->truncated;
    sum.wrong_type += c->wrong_type;
    sum.invalid += c->invalid;
  }
  return sum;
}

}  // namespace klopfdog::bridge

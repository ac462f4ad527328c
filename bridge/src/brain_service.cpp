#include "klopfdog/bridge/brain_service.hpp"

namespace klopfdog::bridge {

template <class Brain>
BrainService::BrainService(Transport& transport, const Channels& channels, Hooks hooks, const Brain& brain)
    : transport_(transport),
      channels_(channels),
      hooks_(std::move(hooks)),
      publisher_(transport),
      sink_(publisher_, channels),
      runner_(brain, sink_) {
  subscribe();
}

BrainService::BrainService(Transport& transport, const Channels& channels, const core::BrainConfig& config,
                           Hooks hooks)
    : BrainService(transport, channels, std::move(hooks), config) {}

// A study brain says what it runs as soon as it starts.
BrainService::BrainService(Transport& transport, const Channels& channels, const core::StudySets& sets,
                           Hooks hooks)
    : BrainService(transport, channels, std::move(hooks), sets) {
  publisher_.publish(channels_.brain_installed, *runner_.announcement());
}

void BrainService::subscribe() {
  const auto heard_a_bad_message = [this](const char* why) {
    problem_ = why;
    heartbeat(lcmt_heartbeat::STATE_RUNNING);  // the body's lockstep hears that the brain is alive
  };
  updates_.emplace(
      &transport_, channels_.sensor_frame, [this](const lcmt_sensor_frame& u) { on_update(u); },
      heard_a_bad_message, "klopfdog brain");
  if (runner_.is_study_brain()) {
    selects_.emplace(
        &transport_, channels_.brain_select, [this](const lcmt_brain_select& r) { on_select(r); },
        [this](const char* why) { problem_ = why; }, "klopfdog brain");
  }
}

void BrainService::on_update(const lcmt_sensor_frame& update) noexcept {
  runner_.on_update(update);
  heartbeat(lcmt_heartbeat::STATE_RUNNING);  // the ack, after the step's messages
  if (hooks_.updated) hooks_.updated(runner_.active(), update);
}

void BrainService::on_select(const lcmt_brain_select& request) noexcept {
  const lcmt_brain_installed* answer = runner_.select(request);
  if (!answer) return;
  publisher_.publish(channels_.brain_installed, *answer);
  if (hooks_.selected) hooks_.selected(request, *answer);
}

InboxCounters BrainService::counters() const noexcept {
  InboxCounters sum = updates_->counters();
  if (selects_) sum += selects_->counters();
  return sum;
}

void BrainService::heartbeat(std::int8_t state) noexcept {
  publisher_.publish(channels_.brain_heartbeat,
                     runner_.ack(counters(), publisher_.failures(), state, problem_));
  last_heartbeat_ = std::chrono::steady_clock::now();
}

bool BrainService::handle(int timeout_ms) noexcept {
  if (transport_.handle(timeout_ms) < 0) return false;
  if (std::chrono::steady_clock::now() - last_heartbeat_ >= kIdleHeartbeat)
    heartbeat(lcmt_heartbeat::STATE_RUNNING);
  return true;
}

}  // namespace klopfdog::bridge

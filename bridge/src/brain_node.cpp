#include "klopfdog/bridge/brain_node.hpp"

#include <algorithm>
#include <stdexcept>

#include "klopfdog/robot/stimuli.hpp"

namespace klopfdog::bridge {

namespace {

int stimulus_index(const std::string& name) {
  const auto found = std::find(hal::kStimulusNames.begin(), hal::kStimulusNames.end(), name);
  if (found == hal::kStimulusNames.end())
    throw std::invalid_argument("the body has no stimulus '" + name + "'");
  return static_cast<int>(found - hal::kStimulusNames.begin());
}

actions::Action action_named(const std::string& name) {
  actions::Action action = actions::kNone;
  if (!actions::parse_action(name.c_str(), &action))
    throw std::invalid_argument("the body has no action '" + name + "'");
  return action;
}

void assign_reserved(std::string& target, const std::string& value) {
  target.reserve(std::max(kNameCapacity, value.size()));
  target = value;
}

}  // namespace

BrainNode::BrainNode(const core::BrainConfig& config, BrainSink& sink)
    : config_(config),
      sink_(sink),
      network_(config_),
      sampler_(config_.period_ms, static_cast<int>(config_.inputs.size())),
      initial_network_(network_),
      initial_sampler_(sampler_),
      stimuli_(config_.inputs.size(), 0.0),
      previous_sample_(config_.inputs.size(), 0.0) {
  for (const auto& input : config_.inputs) frame_index_.push_back(stimulus_index(input));
  for (const auto& neuron : config_.neurons) action_of_neuron_.push_back(action_named(neuron.action));

  prepare(state_);
  const auto inputs = config_.inputs.size();
  const auto neurons = config_.neurons.size();
  state_.model = core::model_name(config_.model);
  state_.num_inputs = static_cast<std::int16_t>(inputs);
  state_.num_neurons = static_cast<std::int16_t>(neurons);
  for (const auto& input : config_.inputs) assign_reserved(state_.input_names.emplace_back(), input);
  for (const auto& neuron : config_.neurons)
    assign_reserved(state_.action_names.emplace_back(), neuron.action);
  state_.inputs.assign(inputs, 0.0);
  state_.activity.assign(neurons, 0.0);
  for (auto* matrix : {&state_.net_weight, &state_.excitatory, &state_.inhibitory}) {
    matrix->assign(neurons, std::vector<double>(inputs, 0.0));
  }
  state_.selected = -1;
  state_.selected_action = "none";
  prepare(command_);
  prepare(event_);
  prepare(heartbeat_);
  heartbeat_.process = "brain";
  heartbeat_.watchdog = lcmt_heartbeat::WATCHDOG_NONE;
}

void BrainNode::on_update(const lcmt_sensor_frame& frame) noexcept {
  pick_inputs(frame);
  last_frame_number_ = frame.frame_number;
  last_utime_ = frame.utime;
  stepped_ = sampler_.feed(frame.utime, stimuli_);
  restarted_ = stepped_ && sampler_.restarted();
  if (!stepped_) return;
  if (restarted_) {
    network_.reset_history();
    std::fill(previous_sample_.begin(), previous_sample_.end(), 0.0);
  }
  const int selected = network_.step(sampler_.sample());
  // The command goes first: it is what the body waits for.
  fill_command(frame, selected);
  sink_.action_command(command_);
  publish_stimulus_events(frame);
  fill_state(frame, selected);
  sink_.brain_state(state_);
  ++step_;
}

void BrainNode::take_over(const BrainNode& previous) noexcept {
  step_ = 0;
  last_frame_number_ = previous.last_frame_number_;
  last_utime_ = previous.last_utime_;
  network_ = initial_network_;  // same shapes: Eigen copies in place
  sampler_ = initial_sampler_;
  std::fill(previous_sample_.begin(), previous_sample_.end(), 0.0);
  stepped_ = false;
  restarted_ = false;
}

void BrainNode::pick_inputs(const lcmt_sensor_frame& frame) noexcept {
  for (std::size_t i = 0; i < frame_index_.size(); ++i) stimuli_[i] = frame.stimuli[frame_index_[i]];
}

void BrainNode::publish_stimulus_events(const lcmt_sensor_frame& frame) noexcept {
  const auto sample = sampler_.sample();
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const double now = sample[i];
    const double before = previous_sample_[i];
    previous_sample_[i] = now;
    if (now == before) continue;
    event_.utime = frame.utime;
    event_.step = step_;
    event_.input = config_.inputs[i];  // fits the capacity reserved at construction
    event_.kind = before == 0.0 ? lcmt_stimulus_event::KIND_ONSET
                  : now == 0.0  ? lcmt_stimulus_event::KIND_OFFSET
                                : lcmt_stimulus_event::KIND_CHANGE;
    event_.value = now;
    event_.previous_value = before;
    sink_.stimulus_event(event_);
  }
}

void BrainNode::fill_state(const lcmt_sensor_frame& frame, int selected) noexcept {
  state_.utime = frame.utime;
  state_.step = step_;
  state_.frame_number = frame.frame_number;
  state_.restarted = restarted_ ? 1 : 0;
  const auto sample = sampler_.sample();
  std::copy(sample.begin(), sample.end(), state_.inputs.begin());
  for (int n = 0; n < network_.neurons(); ++n) {
    const auto row = static_cast<std::size_t>(n);
    state_.activity[row] = network_.activity(n);
    for (int i = 0; i < network_.inputs(); ++i) {
      const auto column = static_cast<std::size_t>(i);
      state_.net_weight[row][column] = network_.net_weight(n, i);
      state_.excitatory[row][column] = network_.excitatory(n, i);
      state_.inhibitory[row][column] = network_.inhibitory(n, i);
    }
  }
  state_.selected = static_cast<std::int16_t>(selected);
  state_.selected_action = selected < 0
                               ? std::string_view("none")
                               : std::string_view(state_.action_names[static_cast<std::size_t>(selected)]);
}

void BrainNode::fill_command(const lcmt_sensor_frame& frame, int selected) noexcept {
  const auto action = selected < 0 ? actions::kNone : action_of_neuron_[static_cast<std::size_t>(selected)];
  command_.utime = frame.utime;
  command_.step = step_;
  command_.frame_number = frame.frame_number;
  command_.action = static_cast<std::int8_t>(action);
  command_.action_name = actions::action_name(action);
}

const lcmt_heartbeat& BrainNode::heartbeat(const InboxCounters& counters, long long publish_failures,
                                           std::int8_t state, const char* text) noexcept {
  heartbeat_.utime = last_utime_;
  heartbeat_.state = state;
  heartbeat_.last_frame_number = last_frame_number_;
  heartbeat_.messages_received = counters.received;
  heartbeat_.dropped_malformed = counters.malformed();
  heartbeat_.dropped_invalid = counters.invalid;
  heartbeat_.publish_failures = publish_failures;
  heartbeat_.text = text ? text : "";  // callers pass short fixed texts, within the reserved capacity
  return heartbeat_;
}

}  // namespace klopfdog::bridge

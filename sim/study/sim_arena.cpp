#include "klopfdog/study/sim_arena.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace klopfdog::study {

namespace {

int stimulus_index(const std::string& name) {
  const auto found = std::find(hal::kStimulusNames.begin(), hal::kStimulusNames.end(), name);
  if (found == hal::kStimulusNames.end())
    throw std::invalid_argument("the body has no stimulus '" + name + "'");
  return static_cast<int>(found - hal::kStimulusNames.begin());
}

sim::TouchSensor sensor_of(Touch touch) {
  switch (touch) {
    case Touch::kHead: return sim::TouchSensor::kHead;
    case Touch::kBackFront: return sim::TouchSensor::kBackFront;
    case Touch::kBackMiddle: return sim::TouchSensor::kBackMiddle;
    case Touch::kBackRear: return sim::TouchSensor::kBackRear;
    default: return sim::TouchSensor::kChin;
  }
}

sim::SimBodyConfig body_config(const SimArenaConfig& config) {
  sim::SimBodyConfig body;
  body.world.seed = config.seed;
  body.camera = config.camera;
  return body;
}

}  // namespace

SimArena::SimArena(const SimArenaConfig& config)
    : config_(config),
      body_(std::make_unique<sim::SimBody>(body_config(config))),
      deriver_(hal::Calibration{}),
      network_(config_.brain),
      sampler_(config_.brain.period_ms, static_cast<int>(config_.brain.inputs.size())),
      inputs_(config_.brain.inputs.size(), 0.0) {
  map_brain();
  body_->configure();
  body_->start();
  start_time_s_ = body_->ground_truth().time_s;
  advance();
}

SimArena::~SimArena() = default;

void SimArena::map_brain() {
  stimulus_of_input_.clear();
  action_of_neuron_.clear();
  action_names_.clear();
  for (const auto& input : config_.brain.inputs) stimulus_of_input_.push_back(stimulus_index(input));
  for (const auto& neuron : config_.brain.neurons) {
    actions::Action action = actions::kNone;
    if (!actions::parse_action(neuron.action.c_str(), &action)) {
      throw std::invalid_argument("the body has no action '" + neuron.action + "'");
    }
    action_of_neuron_.push_back(action);
    action_names_.push_back(neuron.action);
  }
}

void SimArena::install_brain(const core::BrainConfig& brain) {
  config_.brain = brain;
  network_ = core::Network(config_.brain);
  sampler_ = core::PeriodSampler(config_.brain.period_ms, static_cast<int>(config_.brain.inputs.size()));
  inputs_.assign(config_.brain.inputs.size(), 0.0);
  map_brain();
  observation_.selected = -1;
}

void SimArena::press(Touch touch) { body_->trainer().press(sensor_of(touch)); }
void SimArena::release(Touch touch) { body_->trainer().release(sensor_of(touch)); }
void SimArena::hold_hand_at_chest() { body_->trainer().hold_hand_at_chest(); }
void SimArena::remove_hand() { body_->trainer().remove_hand(); }
void SimArena::hide_ball() {
  ball_follows_ = false;
  body_->trainer().hide_ball();
}

void SimArena::show_ball(const BallPlacement& placement) {
  ball_ = placement;
  ball_follows_ = placement.follow;
  body_->trainer().show_ball_in_front(placement.ahead_m, placement.left_m, placement.height_m);
}

double SimArena::brain_input(int input) const { return sampler_.sample()[static_cast<std::size_t>(input)]; }

const Observation& SimArena::advance() {
  if (ball_follows_) body_->trainer().show_ball_in_front(ball_.ahead_m, ball_.left_m, ball_.height_m);
  if (!body_->read_frame(frame_)) {
    observation_.fallen = body_->health() == hal::Health::kFault;
    observation_.time_s += 0.032;  // a stopped body still lets the trainer's clock run
    return observation_;
  }
  const auto& stimuli = deriver_.derive(frame_);
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    inputs_[i] = stimuli[static_cast<std::size_t>(stimulus_of_input_[i])];
  observation_.brain_stepped = sampler_.feed(frame_.utime, inputs_);
  if (observation_.brain_stepped) {
    if (sampler_.restarted()) network_.reset_history();
    observation_.selected = network_.step(sampler_.sample());
    const auto selected = observation_.selected;
    body_->command(selected < 0 ? actions::kNone : action_of_neuron_[static_cast<std::size_t>(selected)]);
  }
  observation_.stimuli = stimuli;
  observe(frame_);
  return observation_;
}

void SimArena::observe(const hal::SensorFrame& frame) {
  const auto truth = body_->ground_truth();
  observation_.time_s = truth.time_s - start_time_s_;
  observation_.x_m = truth.torso.position.x;
  observation_.y_m = truth.torso.position.y;
  observation_.heading_rad = std::atan2(truth.torso.rotation[3], truth.torso.rotation[0]);
  observation_.posture = frame.posture;
  observation_.body_action = frame.action;
  observation_.fallen = body_->health() == hal::Health::kFault;
}

}  // namespace klopfdog::study

#include "klopfdog/study/sim_arena.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "klopfdog/bridge/convert.hpp"

namespace klopfdog::study {

namespace {

sim::SimBodyConfig body_config(const SimArenaConfig& config) {
  sim::SimBodyConfig body;
  body.world.seed = config.seed;
  body.camera = config.camera;
  return body;
}

}  // namespace

void start_simulated_dog(sim::SimBody& body) {
  for (auto transition : {&sim::SimBody::configure, &sim::SimBody::start}) {
    if (const hal::Result result = (body.*transition)(); !result.ok())
      throw std::runtime_error("the simulated dog did not start: " + result.reason);
  }
}

void SimArena::BodySink::stimulus_event(const lcmt_stimulus_event& m) noexcept {
  if (arena_.recorder_) arena_.recorder_->stimulus_event(m);
}

void SimArena::BodySink::brain_state(const lcmt_brain_state& m) noexcept {
  arena_.observation_.selected = m.selected;
  if (arena_.recorder_) arena_.recorder_->brain_state(m);
}

void SimArena::BodySink::action_command(const lcmt_action_command& m) noexcept {
  arena_.body_->command(bridge::action_of(m));
  if (arena_.recorder_) arena_.recorder_->action_command(m);
}

SimArena::SimArena(const SimArenaConfig& config)
    : body_(std::make_unique<sim::SimBody>(body_config(config))),
      deriver_(hal::Calibration{}),
      sink_(*this),
      brain_(config.brain, sink_) {
  bridge::prepare(update_);
  name_actions();
  start_simulated_dog(*body_);  // an arena without a running dog cannot be: it throws the reason
  start_time_s_ = body_->ground_truth().time_s;
  observe_truth(*body_, start_time_s_,
                observation_);  // the first update is the first advance(), so a session log sees every one
}

SimArena::~SimArena() = default;

void SimArena::name_actions() {
  action_names_.clear();
  for (const auto& neuron : brain_.active().config().neurons) action_names_.push_back(neuron.action);
}

void SimArena::install_brain(const core::BrainConfig& brain) {
  brain_.install(brain);
  name_actions();
  observation_.selected = -1;
}

bool SimArena::record(ChannelRecorder* recorder) {
  recorder_ = recorder;
  return true;
}

void SimArena::act(const TrainerAct& act) {
  if (hands_.act(body_->trainer(), act)) observe_ball(*body_, observation_);
}

double SimArena::activity(int neuron) const { return brain_.active().network().activity(neuron); }
double SimArena::net_weight(int neuron, int input) const {
  return brain_.active().network().net_weight(neuron, input);
}
double SimArena::brain_input(int input) const {
  return brain_.active().state().inputs[static_cast<std::size_t>(input)];
}

// sensors -> HAL -> bridge -> brain -> action, in process.
const Observation& SimArena::advance() {
  hands_.hold_ball_in_front(body_->trainer());
  if (!body_->read_update(sensors_)) {
    observation_.fallen = body_->health() == hal::Health::kFault;
    observation_.time_s += 0.032;  // a stopped body still lets the trainer's clock run
    return observation_;
  }
  const auto& stimuli = deriver_.derive(sensors_);
  bridge::to_message(sensors_, stimuli, update_);
  if (recorder_) recorder_->sensor_update(update_);
  const auto start = std::chrono::steady_clock::now();
  brain_.on_update(update_);
  brain_ns_ +=
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count();
  observation_.brain_stepped = brain_.active().last_frame_stepped();
  observation_.stimuli = stimuli;
  observe(sensors_);
  return observation_;
}

void SimArena::observe(const hal::SensorUpdate& update) {
  observation_.utime = update.utime;
  observation_.posture = update.posture;
  observation_.body_action = update.action;
  observe_truth(*body_, start_time_s_, observation_);
}

}  // namespace klopfdog::study

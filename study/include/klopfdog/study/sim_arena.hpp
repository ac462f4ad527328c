// The in-process arena: the simulated dog and the brain in one process, wired as the
// processes are: each sensor update goes from the SimBody through the HAL's
// StimulusDeriver into the message the body would publish, through the one brain
// runner (bridge::BrainRunner, as `klopfdog brain` runs it), whose commands the body
// carries out. Nothing travels over a network, so a trial runs as fast as the
// simulator; the rows equal those of the same trial over LCM (BridgeArena).
#pragma once

#include <memory>
#include <vector>

#include "klopfdog/bridge/brain_runner.hpp"
#include "klopfdog/core/brain_config.hpp"
#include "klopfdog/sim/sim_body.hpp"
#include "klopfdog/study/arena.hpp"
#include "klopfdog/study/simulated_hands.hpp"

namespace klopfdog::study {

// Configures and starts a simulated dog; throws std::runtime_error with the reason when it cannot.
void start_simulated_dog(sim::SimBody& body);

struct SimArenaConfig {
  core::BrainConfig brain;
  std::uint64_t seed = 1;
  bool camera = true;
};

class SimArena final : public Arena {
 public:
  explicit SimArena(const SimArenaConfig& config);  // throws on a config the body cannot run
  ~SimArena() override;

  void act(const TrainerAct& act) override;
  const Observation& advance() override;
  const Observation& observation() const override { return observation_; }
  const std::vector<std::string>& brain_inputs() const override { return brain_.active().config().inputs; }
  const std::vector<std::string>& brain_actions() const override { return action_names_; }
  double activity(int neuron) const override;
  double net_weight(int neuron, int input) const override;
  double brain_input(int input) const override;
  void install_brain(const core::BrainConfig& brain) override;
  bool record(ChannelRecorder* recorder) override;

  sim::SimBody& body() { return *body_; }
  // The brain's share of this arena's time (steady clock), beside body().costs().
  std::int64_t brain_ns() const { return brain_ns_; }

 private:
  // The brain's messages in process: its commands drive the body, and everything goes
  // on to the recorder when there is one.
  class BodySink final : public bridge::BrainSink {
   public:
    explicit BodySink(SimArena& arena) : arena_(arena) {}
    void stimulus_event(const lcmt_stimulus_event& m) noexcept override;
    void brain_state(const lcmt_brain_state& m) noexcept override;
    void action_command(const lcmt_action_command& m) noexcept override;

   private:
    SimArena& arena_;
  };

  void observe(const hal::SensorUpdate& update);
  void name_actions();

  std::unique_ptr<sim::SimBody> body_;
  hal::StimulusDeriver deriver_;
  BodySink sink_;
  bridge::BrainRunner brain_;
  ChannelRecorder* recorder_ = nullptr;
  std::int64_t brain_ns_ = 0;
  std::vector<std::string> action_names_;
  hal::SensorUpdate sensors_;  // the HAL's view of the last update
  lcmt_sensor_frame update_;   // the same update as the body publishes it
  Observation observation_;
  double start_time_s_ = 0.0;
  SimulatedHands hands_;
};

}  // namespace klopfdog::study

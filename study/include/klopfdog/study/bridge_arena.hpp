// A trial over the LCM bridge: the simulated body runs here in the one body loop
// (bridge::BodyLoop, in lockstep, watchdog and all, as `klopfdog body` runs it), and
// the brain is a real `klopfdog brain` process started for the trial with the trial's
// configuration. Each update waits for the brain's ack, by which time its command and
// its state have arrived (docs/channels.md). Because the brain's time is the updates'
// utime only, a trial gives exactly the rows an in-process SimArena gives.
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>

#include "klopfdog/core/brain_config.hpp"
#include "klopfdog/study/arena.hpp"

namespace klopfdog::study {

struct BridgeArenaConfig {
  core::BrainConfig brain;
  std::uint64_t seed = 1;
  std::string brain_program;  // the klopfdog-brain executable
  std::string dog;            // a channel prefix unique to this trial (--dog)
  std::string lcm_url;        // empty: the default (docs/bridge.md)
  std::string work_dir;       // where the trial's brain config is written
};

// The brain's configuration as YAML that core::load_brain_config reads back exactly.
std::string brain_config_yaml(const core::BrainConfig& brain);

class BridgeArena final : public Arena {
 public:
  explicit BridgeArena(const BridgeArenaConfig& config);  // starts the brain; throws std::runtime_error
  ~BridgeArena() override;                                // stops it

  void act(const TrainerAct& act) override;
  const Observation& advance() override;  // throws std::runtime_error when the brain does not ack
  const Observation& observation() const override;
  const std::vector<std::string>& brain_inputs() const override;
  const std::vector<std::string>& brain_actions() const override;
  double activity(int neuron) const override;
  double net_weight(int neuron, int input) const override;
  double brain_input(int input) const override;
  // A set swap over LCM is the study brain's (BRAIN_SELECT), not this arena's.
  void install_brain(const core::BrainConfig& brain) override;
  bool record(ChannelRecorder*) override { return false; }  // lcm-logger records the wire

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

// The simulated dog for a study's trials: in process (SimArena) when `brain_program` is
// empty, else with each trial's brain a `brain_program` process over LCM (BridgeArena).
ArenaFactory simulated_dog(const std::string& brain_program = "", const std::string& lcm_url = "");

}  // namespace klopfdog::study

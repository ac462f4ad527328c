// The remote brain's logic, without the process around it: validated sensor
// frames in; stimulus events, one brain state and one action command per brain
// step out. The live brain (tools/brain) and the log replay drive the same class,
// which is what makes replay exact.
//
// Real-time rule: after construction on_update() allocates nothing, and the brain's
// time is the frames' utime only, never a clock (test/bridge/test_bridge_no_allocation.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "klopfdog/bridge/brain_sink.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/core/brain_config.hpp"
#include "klopfdog/core/network.hpp"
#include "klopfdog/core/period_sampler.hpp"
#include "klopfdog/robot/actions.hpp"

namespace klopfdog::bridge {

class BrainNode {
 public:
  // The config must name only the body's stimuli and actions (core::check_names_for_body);
  // throws std::invalid_argument otherwise.
  BrainNode(const core::BrainConfig& config, BrainSink& sink);

  // One validated sensor update. Steps the network when the update crosses a period
  // boundary (core::PeriodSampler); a utime that goes backwards (the body
  // restarted) forgets the recent history but keeps the weights.
  void on_update(const lcmt_sensor_frame& update) noexcept;

  // The brain's heartbeat, filled in place: the ack of the last update handled plus
  // the receiving side's counters and the messages it failed to publish.
  const lcmt_heartbeat& heartbeat(const InboxCounters& counters, long long publish_failures,
                                  std::int8_t state, const char* text) noexcept;

  // Starts this brain afresh (initial weights, no history, steps counted from 0) to
  // take over from `previous`, the brain that ran until now (a study brain's set
  // swap; may be this one): only the last frame acked carries on, so the body's
  // lockstep and watchdog see no gap. Allocates nothing.
  void take_over(const BrainNode& previous) noexcept;

  core::Network& network() noexcept { return network_; }
  const core::Network& network() const noexcept { return network_; }
  const core::BrainConfig& config() const noexcept { return config_; }
  long long steps() const noexcept { return step_; }
  bool last_frame_stepped() const noexcept { return stepped_; }
  bool last_frame_restarted() const noexcept { return restarted_; }
  std::int64_t last_frame_number() const noexcept { return last_frame_number_; }
  std::int64_t last_utime() const noexcept { return last_utime_; }
  const lcmt_brain_state& state() const noexcept { return state_; }

 private:
  void pick_inputs(const lcmt_sensor_frame& frame) noexcept;
  void publish_stimulus_events(const lcmt_sensor_frame& frame) noexcept;
  void fill_state(const lcmt_sensor_frame& frame, int selected) noexcept;
  void fill_command(const lcmt_sensor_frame& frame, int selected) noexcept;

  core::BrainConfig config_;
  BrainSink& sink_;
  core::Network network_;
  core::PeriodSampler sampler_;
  core::Network initial_network_;  // copied back by take_over()
  core::PeriodSampler initial_sampler_;
  std::vector<int> frame_index_;  // for each config input, its index in the frame's stimuli
  std::vector<actions::Action> action_of_neuron_;
  std::vector<double> stimuli_;          // this frame's values of the config's inputs
  std::vector<double> previous_sample_;  // the inputs the previous step saw
  lcmt_brain_state state_;
  lcmt_action_command command_;
  lcmt_stimulus_event event_;
  lcmt_heartbeat heartbeat_;
  long long step_ = 0;
  bool stepped_ = false;
  bool restarted_ = false;
  std::int64_t last_frame_number_ = -1;
  std::int64_t last_utime_ = 0;
};

}  // namespace klopfdog::bridge

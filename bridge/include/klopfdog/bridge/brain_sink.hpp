// Where the brain's messages go: LCM when live (LcmBrainSink), a recorder when
// replaying, the simulated body and a session log when the brain runs in process.
#pragma once

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/publisher.hpp"
#include "klopfdog/lcmt_action_command.hpp"
#include "klopfdog/lcmt_brain_state.hpp"
#include "klopfdog/lcmt_stimulus_event.hpp"

namespace klopfdog::bridge {

class BrainSink {
 public:
  virtual ~BrainSink() = default;
  virtual void stimulus_event(const lcmt_stimulus_event& message) noexcept = 0;
  virtual void brain_state(const lcmt_brain_state& message) noexcept = 0;
  virtual void action_command(const lcmt_action_command& message) noexcept = 0;
};

class LcmBrainSink final : public BrainSink {
 public:
  LcmBrainSink(Publisher& publisher, const Channels& channels) : publisher_(publisher), channels_(channels) {}
  void stimulus_event(const lcmt_stimulus_event& m) noexcept override {
    publisher_.publish(channels_.stimulus_event, m);
  }
  void brain_state(const lcmt_brain_state& m) noexcept override {
    publisher_.publish(channels_.brain_state, m);
  }
  void action_command(const lcmt_action_command& m) noexcept override {
    publisher_.publish(channels_.action_command, m);
  }

 private:
  Publisher& publisher_;
  const Channels& channels_;
};

}  // namespace klopfdog::bridge

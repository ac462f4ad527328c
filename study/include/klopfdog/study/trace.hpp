// The brain's state over time as CSV, one row per brain step: its inputs, every
// neuron's activity, every net weight, the selection and what the body did.
// tools/study/plot_brain.py draws it (klopfdog plot-brain).
#pragma once

#include <ostream>

#include "klopfdog/study/arena.hpp"

namespace klopfdog::study {

class BrainTrace {
 public:
  explicit BrainTrace(std::ostream& out) : out_(out) {}
  void header(const Arena& arena);
  void row(const Arena& arena, const Observation& now);

 private:
  std::ostream& out_;
};

// Arena wrapper that writes a trace row at every brain step of the arena it wraps.
class TracedArena final : public Arena {
 public:
  TracedArena(Arena& inner, BrainTrace& trace) : inner_(inner), trace_(trace) { trace_.header(inner_); }
  void press(hal::TouchSensor t) override { inner_.press(t); }
  void release(hal::TouchSensor t) override { inner_.release(t); }
  void hold_hand_at_chest() override { inner_.hold_hand_at_chest(); }
  void remove_hand() override { inner_.remove_hand(); }
  void show_ball(const BallPlacement& p) override { inner_.show_ball(p); }
  void hide_ball() override { inner_.hide_ball(); }
  const Observation& advance() override {
    const auto& now = inner_.advance();
    if (now.brain_stepped) trace_.row(inner_, now);
    return now;
  }
  const Observation& observation() const override { return inner_.observation(); }
  const std::vector<std::string>& brain_inputs() const override { return inner_.brain_inputs(); }
  const std::vector<std::string>& brain_actions() const override { return inner_.brain_actions(); }
  double activity(int n) const override { return inner_.activity(n); }
  double net_weight(int n, int i) const override { return inner_.net_weight(n, i); }
  double brain_input(int i) const override { return inner_.brain_input(i); }
  void install_brain(const core::BrainConfig& brain) override { inner_.install_brain(brain); }
  bool record(ChannelRecorder* recorder) override { return inner_.record(recorder); }

 private:
  Arena& inner_;
  BrainTrace& trace_;
};

}  // namespace klopfdog::study

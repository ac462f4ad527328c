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
class TracedArena final : public ArenaWrapper {
 public:
  TracedArena(Arena& inner, BrainTrace& trace) : ArenaWrapper(inner), trace_(trace) { trace_.header(inner_); }
  const Observation& advance() override {
    const auto& now = inner_.advance();
    if (now.brain_stepped) trace_.row(inner_, now);
    return now;
  }

 private:
  BrainTrace& trace_;
};

}  // namespace klopfdog::study

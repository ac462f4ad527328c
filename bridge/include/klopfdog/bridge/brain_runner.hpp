// The one brain path. Whatever runs the brain — `klopfdog brain` on the LCM channels
// (brain_service.hpp), a study brain whose behaviour sets the experimenter swaps, the
// log replay, or the in-process brain of `experiment`, `teach` and the study's arenas —
// feeds it validated sensor updates here and hears its messages through a BrainSink:
// LCM when live, an in-process sink otherwise. In-process and over-LCM runs therefore
// run the same code on the same messages and give the same rows.
//
// Real-time rule: after construction on_update() and select() allocate nothing.
#pragma once

#include <cstdint>
#include <memory>

#include "klopfdog/bridge/brain_node.hpp"
#include "klopfdog/bridge/study_brain.hpp"

namespace klopfdog::bridge {

class BrainRunner {
 public:
  // One behaviour set. Throws std::invalid_argument when it names what the body lacks.
  BrainRunner(const core::BrainConfig& config, BrainSink& sink);
  // A study brain: every set of `sets`, swapped on request (select()).
  BrainRunner(const core::StudySets& sets, BrainSink& sink);

  void on_update(const lcmt_sensor_frame& update) noexcept { active().on_update(update); }

  // A study brain installs what `request` asks for, or refuses and runs on; the answer
  // for BRAIN_INSTALLED. A single brain has no sets: nullptr.
  const lcmt_brain_installed* select(const lcmt_brain_select& request) noexcept;
  // What a study brain runs now (request -1); nullptr for a single brain.
  const lcmt_brain_installed* announcement() noexcept;

  // Replaces a single brain by one built from `config`, starting afresh; the last update
  // acked carries on, so a body in lockstep sees no gap. Allocates: between trials only.
  void install(const core::BrainConfig& config);

  // The ack of the last update handled, with the receiving side's counters.
  const lcmt_heartbeat& ack(const InboxCounters& counters, long long publish_failures, std::int8_t state,
                            const char* text) noexcept {
    return active().heartbeat(counters, publish_failures, state, text);
  }

  BrainNode& active() noexcept { return study_ ? study_->active() : *single_; }
  const BrainNode& active() const noexcept { return study_ ? study_->active() : *single_; }
  bool is_study_brain() const noexcept { return study_ != nullptr; }

 private:
  BrainSink& sink_;
  std::unique_ptr<BrainNode> single_;
  std::unique_ptr<StudyBrain> study_;
};

}  // namespace klopfdog::bridge

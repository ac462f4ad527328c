#include "klopfdog/bridge/brain_runner.hpp"

#include <stdexcept>

namespace klopfdog::bridge {

BrainRunner::BrainRunner(const core::BrainConfig& config, BrainSink& sink)
    : sink_(sink), single_(std::make_unique<BrainNode>(config, sink)) {}

BrainRunner::BrainRunner(const core::StudySets& sets, BrainSink& sink)
    : sink_(sink), study_(std::make_unique<StudyBrain>(sets, sink)) {}

const lcmt_brain_installed* BrainRunner::select(const lcmt_brain_select& request) noexcept {
  return study_ ? &study_->select(request) : nullptr;
}

const lcmt_brain_installed* BrainRunner::announcement() noexcept {
  return study_ ? &study_->announcement() : nullptr;
}

void BrainRunner::install(const core::BrainConfig& config) {
  if (study_) throw std::logic_error("a study brain installs its sets on request (select)");
  auto next = std::make_unique<BrainNode>(config, sink_);
  next->take_over(*single_);
  single_ = std::move(next);
}

}  // namespace klopfdog::bridge

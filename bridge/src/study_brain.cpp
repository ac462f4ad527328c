#include "klopfdog/bridge/study_brain.hpp"

#include <stdexcept>

#include "klopfdog/bridge/validate.hpp"

namespace klopfdog::bridge {

StudyBrain::StudyBrain(const core::StudySets& sets, BrainSink& sink) {
  prepare(answer_);
  for (const auto& variant : core::study_variants(sets)) add(variant, sink);
  active_ = find(sets.sets.at(sets.start).name, lcmt_brain_select::PHASE_TRAINING, "");
}

void StudyBrain::add(const core::StudyVariant& from, BrainSink& sink) {
  Variant variant;
  variant.set = from.set;
  variant.action = from.action;
  variant.config = from.config_file;
  variant.us = from.us;
  variant.phase = from.finding_us ? lcmt_brain_select::PHASE_FINDING_US : lcmt_brain_select::PHASE_TRAINING;
  if (variant.config.size() > kTextCapacity || variant.us.size() > kTextCapacity ||
      variant.set.size() > kNameCapacity) {
    throw std::invalid_argument("study set '" + variant.set + "': a name is too long for BRAIN_INSTALLED");
  }
  variant.node = std::make_unique<BrainNode>(from.brain, sink);
  variants_.push_back(std::move(variant));
}

StudyBrain::Variant* StudyBrain::find(const std::string& set, std::int8_t phase,
                                      const std::string& action) noexcept {
  for (auto& variant : variants_) {
    if (variant.set == set && variant.phase == phase && variant.action == action) return &variant;
  }
  return nullptr;
}

const lcmt_brain_installed& StudyBrain::select(const lcmt_brain_select& request) noexcept {
  Variant* wanted = find(request.set, request.phase, request.action);
  if (!wanted) {
    const bool known_set = find(request.set, lcmt_brain_select::PHASE_TRAINING, "") != nullptr;
    return answer(request.request,
                  known_set ? "the set has no such behaviour" : "no such set in the study-sets file");
  }
  wanted->node->take_over(*active_->node);
  active_ = wanted;
  ++installs_;
  return answer(request.request, nullptr);
}

const lcmt_brain_installed& StudyBrain::announcement() noexcept { return answer(-1, nullptr); }

// Every string assigned here fits the capacity prepare() reserved (checked in add()).
const lcmt_brain_installed& StudyBrain::answer(std::int64_t request, const char* refusal) noexcept {
  const BrainNode& node = *active_->node;
  answer_.utime = node.last_utime();
  answer_.request = request;
  answer_.after_frame_number = node.last_frame_number();
  answer_.accepted = refusal == nullptr;
  answer_.reason = refusal ? refusal : "";
  answer_.set = active_->set;
  answer_.phase = active_->phase;
  answer_.action = active_->action;
  answer_.config = active_->config;
  answer_.us = active_->us;
  return answer_;
}

}  // namespace klopfdog::bridge

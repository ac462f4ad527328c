#include "klopfdog/bridge/study_brain.hpp"

#include <stdexcept>

#include "klopfdog/bridge/validate.hpp"

namespace klopfdog::bridge {

namespace {

// The trial CSV lists a set's US in this order (docs/study.md).
const std::vector<std::string> kTrialActionOrder{"forward", "sit", "backward"};

}  // namespace

StudyBrain::StudyBrain(const core::StudySets& sets, BrainSink& sink) {
  prepare(answer_);
  variants_.reserve(sets.sets.size() * (1 + core::kMaxNeurons));  // the Variants never move
  for (const auto& set : sets.sets) {
    add(set.name, lcmt_brain_select::PHASE_TRAINING, "", set.training_file, set.training, sink);
    for (const auto& neuron : set.finding.neurons) {
      add(set.name, lcmt_brain_select::PHASE_FINDING_US, neuron.action, set.finding_file,
          core::finding_us_brain(set.finding, neuron.action), sink);
    }
  }
  active_ = find(sets.sets.at(sets.start).name, lcmt_brain_select::PHASE_TRAINING, "");
}

void StudyBrain::add(const std::string& set, std::int8_t phase, const std::string& action, const std::string& config,
                     const core::BrainConfig& brain, BrainSink& sink) {
  Variant variant;
  variant.set = set;
  variant.action = action;
  variant.config = config;
  variant.us = core::joined_us(brain, kTrialActionOrder);
  variant.phase = phase;
  if (variant.config.size() > kTextCapacity || variant.us.size() > kTextCapacity || set.size() > kNameCapacity) {
    throw std::invalid_argument("study set '" + set + "': a name is too long for BRAIN_INSTALLED");
  }
  variant.node = std::make_unique<BrainNode>(brain, sink);
  variants_.push_back(std::move(variant));
}

StudyBrain::Variant* StudyBrain::find(const std::string& set, std::int8_t phase, const std::string& action) noexcept {
  for (auto& variant : variants_) {
    if (variant.set == set && variant.phase == phase && variant.action == action) return &variant;
  }
  return nullptr;
}

const lcmt_brain_installed& StudyBrain::select(const lcmt_brain_select& request) noexcept {
  Variant* wanted = find(request.set, request.phase, request.action);
  if (!wanted) {
    const bool known_set = find(request.set, lcmt_brain_select::PHASE_TRAINING, "") != nullptr;
    return answer(request.request, known_set ? "the set has no such behaviour" : "no such set in the study-sets file");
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

#include "klopfdog/core/study_sets.hpp"

#include <stdexcept>

namespace klopfdog::core {

const StudySet* StudySets::find(const std::string& name) const {
  for (const auto& set : sets) {
    if (set.name == name) return &set;
  }
  return nullptr;
}

BrainConfig finding_us_brain(const BrainConfig& finding, const std::string& action) {
  const int neuron = finding.neuron_index(action);
  if (neuron < 0) throw std::invalid_argument("the set has no neuron for '" + action + "'");
  BrainConfig alone = finding;
  alone.neurons = {finding.neurons[static_cast<std::size_t>(neuron)]};
  return alone;
}

std::string joined_us(const BrainConfig& brain, const std::vector<std::string>& actions) {
  std::string us;
  for (const auto& action : actions) {
    const int n = brain.neuron_index(action);
    if (n >= 0) us += (us.empty() ? "" : "+") + brain.neurons[static_cast<std::size_t>(n)].us;
  }
  return us;
}

std::vector<StudyVariant> study_variants(const StudySets& sets) {
  static const std::vector<std::string> trial_order{"forward", "sit", "backward"};
  std::vector<StudyVariant> variants;
  for (const auto& set : sets.sets) {
    variants.push_back(
        {set.name, false, "", set.training_file, joined_us(set.training, trial_order), set.training});
    for (const auto& neuron : set.finding.neurons) {
      auto alone = finding_us_brain(set.finding, neuron.action);
      auto us = joined_us(alone, trial_order);
      variants.push_back({set.name, true, neuron.action, set.finding_file, std::move(us), std::move(alone)});
    }
  }
  return variants;
}

}  // namespace klopfdog::core

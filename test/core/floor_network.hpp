// The floor of one brain step: the arithmetic of core::Network::step (docs/learning.md)
// written out by hand for the study's network shape (7 inputs, 3 actions, tau = 5), in
// flat arrays, with none of what a network of any shape needs. bench_core measures the
// core against it; test_network.cpp checks that both give the same actions and weights.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "klopfdog/core/brain_config.hpp"

namespace klopfdog::test {

template <core::Model kModel>
class FloorNetwork {
 public:
  static constexpr int kInputs = 7;
  static constexpr int kNeurons = 3;
  static constexpr int kTau = 5;
  static constexpr bool kInhibitory = kModel == core::Model::klopf1988;

  // Takes the parameters (c, thresholds, bounds, US weights) from `config`, whose
  // shape must be the floor's.
  explicit FloorNetwork(const core::BrainConfig& config)
      : threshold_(config.threshold),
        neuron_threshold_(kInhibitory ? config.neuron_threshold : 0.0),
        min_weight_(config.min_weight),
        max_weight_(config.max_weight) {
    if (config.model != kModel || config.inputs.size() != kInputs || config.neurons.size() != kNeurons ||
        config.tau != kTau || config.c.size() != kTau) {
      throw std::invalid_argument("the floor only has the study's network shape");
    }
    for (int k = 0; k < kTau; ++k) c_[k] = config.c[static_cast<std::size_t>(k)];
    const double start = kInhibitory ? config.initial_cs_weight : 0.0;
    for (int j = 0; j < kNeurons; ++j) {
      const core::NeuronSpec& spec = config.neurons[static_cast<std::size_t>(j)];
      us_[j] = config.input_index(spec.us);
      for (int i = 0; i < kInputs; ++i) {
        excitatory_[j][i] = i == us_[j] ? spec.us_weight : start;
        inhibitory_[j][i] = i == us_[j] || !kInhibitory ? 0.0 : -start;
        net_[j][i] = excitatory_[j][i] + inhibitory_[j][i];
      }
    }
  }

  int step(const double* stimuli) {
    double change[kInputs];
    bool changed = false;
    for (int i = 0; i < kInputs; ++i) {
      const double value = stimuli[i] == stimuli[i] ? std::clamp(stimuli[i], 0.0, 1.0) : 0.0;
      change[i] = kInhibitory ? std::max(value - stimulus_[i], 0.0) : value - stimulus_[i];
      changed |= change[i] != 0.0;
      previous_stimulus_[i] = stimulus_[i];
      stimulus_[i] = value;
    }
    ++step_;
    if (changed) last_change_ = step_;
    if constexpr (kInhibitory) {
      for (int j = 0; j < kNeurons; ++j) previous_activity_[j] = activity_[j];
    } else {
      weigh(previous_stimulus_, previous_activity_);
    }
    weigh(stimulus_, activity_);
    int selected = -1;
    double best = threshold_;
    for (int j = 0; j < kNeurons; ++j) {
      if (activity_[j] > best) {
        best = activity_[j];
        selected = j;
      }
    }
    // With no change now nor in the last tau steps every eligibility is 0, and the
    // rings already hold zero changes where this step goes.
    if (step_ - last_change_ <= kTau) learn(change, changed);
    head_ = head_ + 1 == kTau ? 0 : head_ + 1;
    return selected;
  }

  double net_weight(int neuron, int input) const { return net_[neuron][input]; }
  double activity(int neuron) const { return activity_[neuron]; }

 private:
  void weigh(const double* stimuli, double* activities) const {
    for (int j = 0; j < kNeurons; ++j) {
      double sum = -neuron_threshold_;
      for (int i = 0; i < kInputs; ++i) sum += net_[j][i] * stimuli[i];
      activities[j] = std::clamp(sum, 0.0, 1.0);
    }
  }

  // Every input's change is written each step, and every synapse's |w(t)| when any
  // input changed (it is only ever multiplied by ds(t)), so the window needs no
  // bookkeeping of which inputs changed: an input that did not change at t-k adds
  // c_k |w| * 0.
  void learn(const double* change, bool changed) {
    for (int j = 0; j < kNeurons; ++j) {
      const double activity_change = activity_[j] - previous_activity_[j];
      for (int i = 0; i < kInputs; ++i) {
        if (i == us_[j]) continue;
        const double excitatory = excitatory_[j][i];
        const double inhibitory = inhibitory_[j][i];
        if (activity_change != 0.0) {
          const double bound = kInhibitory ? min_weight_ : -max_weight_;
          excitatory_[j][i] = std::clamp(
              excitatory + activity_change * eligibility(excitatory_history_[j][i], change_history_[i]),
              bound, max_weight_);
          if constexpr (kInhibitory) {
            inhibitory_[j][i] = std::clamp(
                inhibitory + activity_change * eligibility(inhibitory_history_[j][i], change_history_[i]),
                -max_weight_, -min_weight_);
          }
          net_[j][i] = kInhibitory ? excitatory_[j][i] + inhibitory_[j][i] : excitatory_[j][i];
        }
        if (!changed) continue;
        excitatory_history_[j][i][head_] = excitatory_history_[j][i][head_ + kTau] =
            std::max(std::abs(excitatory), min_weight_);
        if constexpr (kInhibitory) {
          inhibitory_history_[j][i][head_] = inhibitory_history_[j][i][head_ + kTau] =
              std::max(std::abs(inhibitory), min_weight_);
        }
      }
    }
    for (int i = 0; i < kInputs; ++i)
      change_history_[i][head_] = change_history_[i][head_ + kTau] = change[i];
  }

  // The histories are rings written twice, at head_ and head_ + tau, so steps t-1 ... t-tau
  // lie at head_ + tau - 1 ... head_ without wrapping.
  double eligibility(const double* magnitude, const double* change) const {
    double sum = 0.0;
    for (int k = 1; k <= kTau; ++k) sum += c_[k - 1] * magnitude[head_ + kTau - k] * change[head_ + kTau - k];
    return sum;
  }

  double c_[kTau];
  double threshold_;
  double neuron_threshold_;
  double min_weight_;
  double max_weight_;
  int us_[kNeurons];
  double excitatory_[kNeurons][kInputs];
  double inhibitory_[kNeurons][kInputs];
  double net_[kNeurons][kInputs];
  double stimulus_[kInputs] = {};
  double previous_stimulus_[kInputs] = {};
  double activity_[kNeurons] = {};
  double previous_activity_[kNeurons] = {};
  double change_history_[kInputs][2 * kTau] = {};
  double excitatory_history_[kNeurons][kInputs][2 * kTau] = {};
  double inhibitory_history_[kNeurons][kInputs][2 * kTau] = {};
  int head_ = 0;
  long long step_ = 0;
  long long last_change_ = -2 * kTau;  // no change within tau of the first step
};

}  // namespace klopfdog::test

// Klopf drive-reinforcement neurons, one per action, and the action-selection unit.
//
// Real-time rule: the constructor reserves every buffer; step() and the read
// accessors never allocate, lock or throw (test/core/test_no_allocation.cpp).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "klopfdog/core/brain_config.hpp"

namespace klopfdog::core {

inline constexpr int kNoAction = -1;

class Network {
 public:
  explicit Network(const BrainConfig& config);  // validates; throws std::invalid_argument

  // One brain step: sense -> select -> learn. `stimuli` holds one value per
  // config input, in config order; values are clamped to [0, 1] and NaN reads as 0.
  // Returns the selected neuron's index, or kNoAction.
  int step(std::span<const double> stimuli) noexcept;

  // Forgets the recent past (the tau-step history and last activities) but keeps
  // the weights: used when a body restarts and time starts again.
  void reset_history() noexcept;

  int inputs() const noexcept { return inputs_; }
  int neurons() const noexcept { return neurons_; }
  int tau() const noexcept { return tau_; }
  Model model() const noexcept { return model_; }
  long long steps() const noexcept { return steps_; }
  int selected() const noexcept { return selected_; }

  double activity(int neuron) const noexcept { return activity_(neuron); }
  bool is_learned(int neuron, int input) const noexcept { return us_of_(neuron) != input; }
  // The weight input -> neuron as the neuron sees it: for klopf1988 the sum of the
  // excitatory and the inhibitory synapse.
  double net_weight(int neuron, int input) const noexcept { return net_(neuron, input); }
  double excitatory(int neuron, int input) const noexcept { return excitatory_(neuron, input); }
  double inhibitory(int neuron, int input) const noexcept { return inhibitory_(neuron, input); }

  // Replaces the learned synapses (fixed US weights are left alone). Throws
  // std::invalid_argument if a value breaks the model's sign or magnitude rules.
  void set_synapses(const Eigen::MatrixXd& excitatory, const Eigen::MatrixXd& inhibitory);

  // Bytes of state this network holds, buffers included; fixed at construction.
  std::size_t state_bytes() const noexcept;

 private:
  // The step's kernels (network.cpp), one set per shape the study uses and one for
  // any other; the constructor picks the set for its shape.
  struct Step;
  using StepFunction = void (*)(Network& network, std::span<const double> stimuli) noexcept;

  double clamp_synapse(double value, bool excitatory_side) const noexcept;
  bool has_inhibitory() const noexcept { return model_ == Model::klopf1988; }

  StepFunction step_ = nullptr;
  Model model_;
  int inputs_;
  int neurons_;
  int tau_;
  double threshold_;
  double neuron_threshold_;
  double min_weight_;
  double max_weight_;
  long long steps_ = 0;
  int selected_ = kNoAction;

  Eigen::VectorXd c_;                  // c_k, k = 1..tau, stored at k-1
  Eigen::VectorXi us_of_;              // the US input of each neuron
  Eigen::MatrixXd excitatory_;         // neurons x inputs; the fixed US weight lives here
  Eigen::MatrixXd inhibitory_;         // neurons x inputs; zero for the paper model
  Eigen::MatrixXd net_;                // excitatory + inhibitory, kept in step with them
  Eigen::VectorXd stimulus_;           // s(t)
  Eigen::VectorXd previous_stimulus_;  // s(t-1)
  Eigen::VectorXd stimulus_change_;    // the change the learning rule sees at t
  Eigen::VectorXd activity_;           // m(t)
  Eigen::VectorXd previous_activity_;  // what the learning rule compares m(t) with
  // Rings over the last tau steps, one column each: an input's changes, a synapse's
  // floored |w| (column j * inputs + i). Each step is written twice, at head_ and
  // head_ + tau, so steps t-1 ... t-tau lie at head_ + tau - 1 ... head_ without
  // wrapping. The paper model has no inhibitory ring.
  Eigen::MatrixXd change_history_;      // 2 tau x inputs
  Eigen::MatrixXd excitatory_history_;  // 2 tau x (neurons * inputs)
  Eigen::MatrixXd inhibitory_history_;  // 2 tau x (neurons * inputs), klopf1988 only
  int head_ = 0;
  bool any_change_now_ = false;
  long long last_any_change_step_ = 0;
};

}  // namespace klopfdog::core

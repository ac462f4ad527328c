#include "klopfdog/core/network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace klopfdog::core {
namespace {

// A step index old enough that no change made then is still within tau.
constexpr long long kLongAgo = -(1LL << 40);

double clamp_unit(double value) noexcept {
  if (!(value == value)) return 0.0;  // NaN reads as "no stimulus"
  return std::clamp(value, 0.0, 1.0);
}

}  // namespace

Network::Network(const BrainConfig& config)
    : model_(config.model),
      inputs_(static_cast<int>(config.inputs.size())),
      neurons_(static_cast<int>(config.neurons.size())),
      tau_(config.tau),
      threshold_(config.threshold),
      neuron_threshold_(config.model == Model::klopf1988 ? config.neuron_threshold : 0.0),
      min_weight_(config.min_weight),
      max_weight_(config.max_weight) {
  validate(config);
  c_ = Eigen::Map<const Eigen::VectorXd>(config.c.data(), tau_);
  us_of_.resize(neurons_);
  // The paper's single synapse starts at 0, so a learned input adds nothing to a
  // neuron until it has preceded that neuron's own rise (docs/learning.md, change 5).
  excitatory_ =
      Eigen::MatrixXd::Constant(neurons_, inputs_, has_inhibitory() ? config.initial_cs_weight : 0.0);
  inhibitory_ =
      Eigen::MatrixXd::Constant(neurons_, inputs_, has_inhibitory() ? -config.initial_cs_weight : 0.0);
  for (int j = 0; j < neurons_; ++j) {
    const NeuronSpec& spec = config.neurons[static_cast<std::size_t>(j)];
    us_of_(j) = config.input_index(spec.us);
    excitatory_(j, us_of_(j)) = spec.us_weight;
    inhibitory_(j, us_of_(j)) = 0.0;
  }
  net_ = excitatory_ + inhibitory_;
  stimulus_.resize(inputs_);
  previous_stimulus_.resize(inputs_);
  stimulus_change_.resize(inputs_);
  activity_.resize(neurons_);
  previous_activity_.resize(neurons_);
  change_history_.resize(inputs_, tau_);
  last_change_step_.resize(inputs_);
  excitatory_history_.resize(neurons_, inputs_ * tau_);
  inhibitory_history_.resize(neurons_, inputs_ * tau_);
  reset_history();
}

void Network::reset_history() noexcept {
  stimulus_.setZero();
  previous_stimulus_.setZero();
  stimulus_change_.setZero();
  activity_.setZero();
  previous_activity_.setZero();
  change_history_.setZero();
  last_change_step_.setConstant(kLongAgo);
  last_any_change_step_ = kLongAgo;
  any_change_now_ = false;
  excitatory_history_.setZero();
  inhibitory_history_.setZero();
  head_ = 0;
  selected_ = kNoAction;
}

int Network::step(std::span<const double> stimuli) noexcept {
  sense(stimuli);
  compute_activities();
  select_action();
  learn();
  ++steps_;
  return selected_;
}

void Network::sense(std::span<const double> stimuli) noexcept {
  const bool onsets_only = model_ == Model::klopf1988;
  const auto given = std::min(stimuli.size(), static_cast<std::size_t>(inputs_));
  bool any_change = false;
  for (std::size_t i = 0; i < static_cast<std::size_t>(inputs_); ++i) {
    const double value = i < given ? clamp_unit(stimuli[i]) : 0.0;
    const auto index = static_cast<Eigen::Index>(i);
    const double change = value - stimulus_(index);
    const double seen = onsets_only ? std::max(change, 0.0) : change;
    previous_stimulus_(index) = stimulus_(index);
    stimulus_(index) = value;
    stimulus_change_(index) = seen;
    any_change = any_change || seen != 0.0;
  }
  any_change_now_ = any_change;
}

// The paper's rule compares m(t) with the previous inputs under the present
// weights (docs/learning.md, change 6): last step's weight change, applied now,
// changed m with every input held, and counting that as a change in activity would
// let a weight feed on its own change.
void Network::compute_activities() noexcept {
  if (model_ == Model::paper) {
    weigh(previous_stimulus_, previous_activity_);
  } else {
    previous_activity_ = activity_;
  }
  weigh(stimulus_, activity_);
}

void Network::weigh(const Eigen::VectorXd& stimuli, Eigen::VectorXd& activities) const noexcept {
  const double* net = net_.data();  // column-major, neurons x inputs
  const double* stimulus = stimuli.data();
  const int neurons = neurons_;
  const int inputs = inputs_;
  for (int j = 0; j < neurons; ++j) {
    double sum = -neuron_threshold_;
    for (int i = 0; i < inputs; ++i) sum += net[i * neurons + j] * stimulus[i];
    activities(j) = std::clamp(sum, 0.0, 1.0);
  }
}

// The largest activity wins if it exceeds theta; on a tie the neuron declared
// first wins, so the choice never depends on floating-point noise in ordering.
void Network::select_action() noexcept {
  selected_ = kNoAction;
  double best = threshold_;
  for (int j = 0; j < neurons_; ++j) {
    if (activity_(j) > best) {
      best = activity_(j);
      selected_ = j;
    }
  }
}

double Network::clamp_synapse(double value, bool excitatory_side) const noexcept {
  if (model_ == Model::paper) return std::clamp(value, -max_weight_, max_weight_);
  return excitatory_side ? std::clamp(value, min_weight_, max_weight_)
                         : std::clamp(value, -max_weight_, -min_weight_);
}

// w(t+1) = w(t) + dm(t) * sum_k c_k |w(t-k)| ds(t-k). Two facts keep a step
// cheap: an input with no change in the last tau steps has no eligibility, and a
// remembered |w(t)| is only ever multiplied by ds(t), so it is stored only for
// inputs that changed at t. The slot at head_ holds step t-tau: each synapse reads
// it before overwriting it with its own |w(t)|.
void Network::learn() noexcept {
  // Nothing changed in the window nor now: every eligibility is zero and the ring
  // already holds zeros where step t goes, so only time moves on.
  if (!any_change_now_ && steps_ - last_any_change_step_ > tau_) {
    advance_head();
    return;
  }
  for (int k = 1, slot = head_; k <= tau_; ++k) {  // walk back through the ring without dividing
    slot = slot == 0 ? tau_ - 1 : slot - 1;
    window_[static_cast<std::size_t>(k - 1)] = slot;
  }
  for (int j = 0; j < neurons_; ++j) {
    const double activity_change = activity_(j) - previous_activity_(j);
    for (int i = 0; i < inputs_; ++i) {
      if (i == us_of_(j)) continue;
      const bool eligible = steps_ - last_change_step_(i) <= tau_;
      const bool changed_now = stimulus_change_(i) != 0.0;
      if (!changed_now && (!eligible || activity_change == 0.0)) continue;
      const double excitatory_now = excitatory_(j, i);
      const double inhibitory_now = inhibitory_(j, i);
      if (eligible && activity_change != 0.0) {
        excitatory_(j, i) =
            clamp_synapse(excitatory_now + activity_change * eligibility(excitatory_history_, j, i), true);
        if (has_inhibitory()) {
          inhibitory_(j, i) =
              clamp_synapse(inhibitory_now + activity_change * eligibility(inhibitory_history_, j, i), false);
        }
        net_(j, i) = excitatory_(j, i) + inhibitory_(j, i);
      }
      if (changed_now) {
        excitatory_history_(j, head_ * inputs_ + i) = std::max(std::abs(excitatory_now), min_weight_);
        inhibitory_history_(j, head_ * inputs_ + i) = std::max(std::abs(inhibitory_now), min_weight_);
      }
    }
  }
  remember_present();
}

double Network::eligibility(const Eigen::MatrixXd& magnitude_history, int neuron, int input) const noexcept {
  double sum = 0.0;
  for (int k = 1; k <= tau_; ++k) {
    const int slot = window_[static_cast<std::size_t>(k - 1)];
    sum += c_(k - 1) * magnitude_history(neuron, slot * inputs_ + input) * change_history_(input, slot);
  }
  return sum;
}

void Network::remember_present() noexcept {
  change_history_.col(head_) = stimulus_change_;
  for (int i = 0; i < inputs_; ++i) {
    if (stimulus_change_(i) != 0.0) last_change_step_(i) = steps_;
  }
  if (any_change_now_) last_any_change_step_ = steps_;
  advance_head();
}

void Network::advance_head() noexcept { head_ = head_ + 1 == tau_ ? 0 : head_ + 1; }

void Network::set_synapses(const Eigen::MatrixXd& excitatory, const Eigen::MatrixXd& inhibitory) {
  if (excitatory.rows() != neurons_ || excitatory.cols() != inputs_ || inhibitory.rows() != neurons_ ||
      inhibitory.cols() != inputs_) {
    throw std::invalid_argument("synapse matrices do not match the network's shape");
  }
  for (int j = 0; j < neurons_; ++j) {
    for (int i = 0; i < inputs_; ++i) {
      if (i == us_of_(j)) continue;
      const double e = excitatory(j, i);
      const double h = inhibitory(j, i);
      if (!std::isfinite(e) || !std::isfinite(h)) throw std::invalid_argument("a saved weight is not finite");
      if (clamp_synapse(e, true) != e || (has_inhibitory() ? clamp_synapse(h, false) != h : h != 0.0)) {
        throw std::invalid_argument("a saved weight breaks the model's sign or magnitude bounds");
      }
    }
  }
  for (int j = 0; j < neurons_; ++j) {
    for (int i = 0; i < inputs_; ++i) {
      if (i == us_of_(j)) continue;
      excitatory_(j, i) = excitatory(j, i);
      inhibitory_(j, i) = inhibitory(j, i);
    }
  }
  net_ = excitatory_ + inhibitory_;
}

std::size_t Network::state_bytes() const noexcept {
  const auto doubles = c_.size() + excitatory_.size() + inhibitory_.size() + net_.size() + stimulus_.size() +
                       previous_stimulus_.size() + stimulus_change_.size() + activity_.size() +
                       previous_activity_.size() + change_history_.size() + excitatory_history_.size() +
                       inhibitory_history_.size() + last_change_step_.size();
  return sizeof(Network) + static_cast<std::size_t>(doubles) * sizeof(double) +
         static_cast<std::size_t>(us_of_.size()) * sizeof(int);
}

}  // namespace klopfdog::core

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

// A size given as a template argument is known at compile time (0: the network's own),
// so the study's shapes get loops of fixed trip count and constant strides. Every shape
// runs the same code in the same order: the results are bit-identical.
template <int kFixed>
constexpr int fixed_or(int size) noexcept {
  return kFixed > 0 ? kFixed : size;
}

}  // namespace

int Network::step(std::span<const double> stimuli) noexcept {
  step_(*this, stimuli);
  ++steps_;
  return selected_;
}

struct Network::Step {
  // sense -> select -> learn
  template <Model kModel, int kInputs, int kNeurons, int kTau>
  static void run(Network& network, std::span<const double> stimuli) noexcept {
    sense<kModel, kInputs>(network, stimuli);
    compute_activities<kModel, kInputs, kNeurons>(network);
    select_action<kNeurons>(network);
    learn<kModel, kInputs, kNeurons, kTau>(network);
  }

  template <Model kModel>
  static StepFunction for_shape(int inputs, int neurons, int tau) noexcept {
    if (inputs == 7 && neurons == 3 && tau == 5) return &run<kModel, 7, 3, 5>;  // the natural training set
    if (inputs == 5 && neurons == 3 && tau == 5) return &run<kModel, 5, 3, 5>;  // the natural set
    return &run<kModel, 0, 0, 0>;
  }

  template <Model kModel, int kInputs>
  static void sense(Network& network, std::span<const double> stimuli) noexcept {
    const int inputs = fixed_or<kInputs>(network.inputs_);
    const int given = static_cast<int>(std::min(stimuli.size(), static_cast<std::size_t>(inputs)));
    double* stimulus = network.stimulus_.data();
    double* previous = network.previous_stimulus_.data();
    double* change = network.stimulus_change_.data();
    bool any_change = false;
    for (int i = 0; i < inputs; ++i) {
      const double value = i < given ? clamp_unit(stimuli[static_cast<std::size_t>(i)]) : 0.0;
      const double difference = value - stimulus[i];
      const double seen = kModel == Model::klopf1988 ? std::max(difference, 0.0) : difference;
      previous[i] = stimulus[i];
      stimulus[i] = value;
      change[i] = seen;
      any_change |= seen != 0.0;
    }
    network.any_change_now_ = any_change;
  }

  // The paper's rule compares m(t) with the previous inputs under the present
  // weights (docs/learning.md, change 6): last step's weight change, applied now,
  // changed m with every input held, and counting that as a change in activity would
  // let a weight feed on its own change. With no input changed the previous inputs
  // are the present ones, so m(t) is its own comparison (up to the sign of a zero,
  // which no test of dm != 0 sees).
  template <Model kModel, int kInputs, int kNeurons>
  static void compute_activities(Network& network) noexcept {
    const int neurons = fixed_or<kNeurons>(network.neurons_);
    double* activity = network.activity_.data();
    double* previous = network.previous_activity_.data();
    const bool changed = network.any_change_now_;
    if (kModel == Model::paper && changed)
      weigh<kInputs, kNeurons>(network, network.previous_stimulus_.data(), previous);
    if (kModel == Model::klopf1988) std::copy(activity, activity + neurons, previous);
    weigh<kInputs, kNeurons>(network, network.stimulus_.data(), activity);
    if (kModel == Model::paper && !changed) std::copy(activity, activity + neurons, previous);
  }

  template <int kInputs, int kNeurons>
  static void weigh(const Network& network, const double* stimuli, double* activities) noexcept {
    const int inputs = fixed_or<kInputs>(network.inputs_);
    const int neurons = fixed_or<kNeurons>(network.neurons_);
    const double* net = network.net_.data();  // column-major: input i of neuron j at i * neurons + j
    for (int j = 0; j < neurons; ++j) {
      double sum = -network.neuron_threshold_;
      for (int i = 0; i < inputs; ++i) sum += net[i * neurons + j] * stimuli[i];
      activities[j] = std::clamp(sum, 0.0, 1.0);
    }
  }

  // The largest activity wins if it exceeds theta; on a tie the neuron declared
  // first wins, so the choice never depends on floating-point noise in ordering.
  template <int kNeurons>
  static void select_action(Network& network) noexcept {
    const int neurons = fixed_or<kNeurons>(network.neurons_);
    const double* activity = network.activity_.data();
    int selected = kNoAction;
    double best = network.threshold_;
    for (int j = 0; j < neurons; ++j) {
      if (activity[j] > best) {
        best = activity[j];
        selected = j;
      }
    }
    network.selected_ = selected;
  }

  // w(t+1) = w(t) + dm(t) * sum_k c_k |w(t-k)| ds(t-k). Once a neuron's activity
  // changed, every one of its learned synapses takes the sum, without asking which
  // inputs changed within tau: an input that did not adds c_k |w| * 0 to it, and
  // w + dm * 0, clamped, is w again bit for bit (a weight always lies within its
  // bounds). Asking would cost a mispredicted branch per synapse on a busy stream.
  template <Model kModel, int kInputs, int kNeurons, int kTau>
  static void learn(Network& network) noexcept {
    const int tau = fixed_or<kTau>(network.tau_);
    // Nothing changed in the window nor now: every eligibility is zero and the rings
    // already hold zero changes where step t goes, so only time moves on.
    if (!network.any_change_now_ && network.steps_ - network.last_any_change_step_ > tau) {
      advance_head<kTau>(network);
      return;
    }
    // The paper's dm is zero when no input changed (compute_activities), and |w(t)|
    // is only ever multiplied by ds(t): with no change now, the step only records that.
    if (kModel == Model::klopf1988 || network.any_change_now_) {
      for (int j = 0; j < fixed_or<kNeurons>(network.neurons_); ++j) {
        learn_neuron<kModel, kInputs, kNeurons, kTau>(network, j);
      }
    }
    remember_changes<kInputs, kTau>(network);
  }

  // Each synapse reads its ring (steps t-1 ... t-tau, t-tau at head_) before writing
  // its |w(t)| over step t-tau's; with no input changed now there is nothing to write.
  // Inlined into learn(), which then loads the network's sizes and bounds once a step.
  template <Model kModel, int kInputs, int kNeurons, int kTau>
  [[gnu::always_inline]] static void learn_neuron(Network& network, int neuron) noexcept {
    constexpr bool kInhibitory = kModel == Model::klopf1988;
    const double activity_change = network.activity_(neuron) - network.previous_activity_(neuron);
    const bool remember = network.any_change_now_;
    if (activity_change == 0.0 && !remember) return;
    const int inputs = fixed_or<kInputs>(network.inputs_), neurons = fixed_or<kNeurons>(network.neurons_);
    const int tau = fixed_or<kTau>(network.tau_), ring = 2 * tau, now = network.head_;
    const int us = network.us_of_(neuron);
    // Copies: stores through the weight pointers could otherwise alias them.
    const double min_weight = network.min_weight_, max_weight = network.max_weight_;
    const double low = kInhibitory ? min_weight : -max_weight;
    const double* c = network.c_.data();
    double* excitatory = network.excitatory_.data() + neuron;  // column-major: input i at i * neurons
    double* inhibitory = network.inhibitory_.data() + neuron;
    double* net = network.net_.data() + neuron;
    double* excitatory_ring = network.excitatory_history_.data() + neuron * inputs * ring + now;
    double* inhibitory_ring =
        kInhibitory ? network.inhibitory_history_.data() + neuron * inputs * ring + now : nullptr;
    const double* change_ring = network.change_history_.data() + now;
    for (int i = 0; i < inputs; ++i) {
      if (i == us) continue;
      const int w = i * neurons, at = i * ring;
      const double excitatory_now = excitatory[w];
      const double inhibitory_now = inhibitory[w];
      if (activity_change != 0.0) {
        const double* changes = change_ring + at;
        excitatory[w] = std::clamp(
            excitatory_now + activity_change * eligibility<kTau>(c, excitatory_ring + at, changes, tau), low,
            max_weight);
        if constexpr (kInhibitory) {
          inhibitory[w] = std::clamp(
              inhibitory_now + activity_change * eligibility<kTau>(c, inhibitory_ring + at, changes, tau),
              -max_weight, -min_weight);
        }
        net[w] = excitatory[w] + inhibitory[w];
      }
      if (!remember) continue;
      excitatory_ring[at] = excitatory_ring[at + tau] = std::max(std::abs(excitatory_now), min_weight);
      if constexpr (kInhibitory) {
        inhibitory_ring[at] = inhibitory_ring[at + tau] = std::max(std::abs(inhibitory_now), min_weight);
      }
    }
  }

  // sum_k c_k |w(t-k)| ds(t-k), k = 1..tau, for one synapse: `magnitudes` and
  // `changes` point at step t-tau in rings that hold t-1 ... t-tau at tau-1 ... 0.
  template <int kTau>
  static double eligibility(const double* c, const double* magnitudes, const double* changes,
                            int size) noexcept {
    const int tau = fixed_or<kTau>(size);
    double sum = 0.0;
    for (int k = 1; k <= tau; ++k) sum += c[k - 1] * magnitudes[tau - k] * changes[tau - k];
    return sum;
  }

  template <int kInputs, int kTau>
  static void remember_changes(Network& network) noexcept {
    const int inputs = fixed_or<kInputs>(network.inputs_), tau = fixed_or<kTau>(network.tau_);
    const double* change = network.stimulus_change_.data();
    double* ring = network.change_history_.data() + network.head_;
    for (int i = 0; i < inputs; ++i) ring[i * 2 * tau] = ring[i * 2 * tau + tau] = change[i];
    if (network.any_change_now_) network.last_any_change_step_ = network.steps_;
    advance_head<kTau>(network);
  }

  template <int kTau>
  static void advance_head(Network& network) noexcept {
    network.head_ = network.head_ + 1 == fixed_or<kTau>(network.tau_) ? 0 : network.head_ + 1;
  }
};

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
  step_ = has_inhibitory() ? Step::for_shape<Model::klopf1988>(inputs_, neurons_, tau_)
                           : Step::for_shape<Model::paper>(inputs_, neurons_, tau_);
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
  change_history_.resize(2 * tau_, inputs_);
  excitatory_history_.resize(2 * tau_, neurons_ * inputs_);
  inhibitory_history_.resize(has_inhibitory() ? 2 * tau_ : 0, has_inhibitory() ? neurons_ * inputs_ : 0);
  reset_history();
}

void Network::reset_history() noexcept {
  stimulus_.setZero();
  previous_stimulus_.setZero();
  stimulus_change_.setZero();
  activity_.setZero();
  previous_activity_.setZero();
  change_history_.setZero();
  last_any_change_step_ = kLongAgo;
  any_change_now_ = false;
  excitatory_history_.setZero();
  inhibitory_history_.setZero();
  head_ = 0;
  selected_ = kNoAction;
}

double Network::clamp_synapse(double value, bool excitatory_side) const noexcept {
  if (model_ == Model::paper) return std::clamp(value, -max_weight_, max_weight_);
  return excitatory_side ? std::clamp(value, min_weight_, max_weight_)
                         : std::clamp(value, -max_weight_, -min_weight_);
}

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
                       inhibitory_history_.size();
  return sizeof(Network) + static_cast<std::size_t>(doubles) * sizeof(double) +
         static_cast<std::size_t>(us_of_.size()) * sizeof(int);
}

}  // namespace klopfdog::core

// The description of one brain: its inputs, its neurons (one per action) and the
// learning model's parameters. Plain data; core/config/ reads it from YAML.
#pragma once

#include <string>
#include <vector>

namespace klopfdog::core {

// Capacity limits of one network. They bound the memory a brain reserves at
// construction; nothing grows afterwards.
inline constexpr int kMaxInputs = 32;
inline constexpr int kMaxNeurons = 16;
inline constexpr int kMaxTau = 16;

enum class Model {
  paper,      // the equations as Yamada & Yamaguchi (2004) print them, made usable (docs/learning.md)
  klopf1988,  // Klopf's drive-reinforcement neuron (Psychobiology 16(2), 1988)
};

const char* model_name(Model model);

struct NeuronSpec {
  std::string action;  // the action this neuron drives
  std::string us;      // the input that is this neuron's unconditioned stimulus
  double us_weight = 1.0;
  int line = 0;  // where the neuron was declared, for error messages; 0 if unknown
};

struct BrainConfig {
  Model model = Model::klopf1988;
  int tau = 5;
  std::vector<double> c{5.0, 3.0, 1.5, 0.75, 0.25};
  double threshold = 0.5;          // theta of the action-selection unit
  double initial_cs_weight = 0.1;  // magnitude each learned synapse starts at
  double neuron_threshold = 0.0;   // klopf1988: subtracted from the weighted sum
  double min_weight = 0.1;         // |w| never falls below this in the learning term
  double max_weight = 10.0;        // |w| never rises above this (a guard; see docs/learning.md)
  int period_ms = 96;              // how much time one brain step stands for
  std::vector<std::string> inputs;
  std::vector<NeuronSpec> neurons;
  std::vector<int> input_lines;  // where each input was named, for error messages

  int input_index(const std::string& name) const;     // -1 when absent
  int neuron_index(const std::string& action) const;  // -1 when absent
};

// Throws std::invalid_argument naming the first inconsistency; the YAML loader
// reports the same problems with file and line before this is ever reached.
void validate(const BrainConfig& config);

}  // namespace klopfdog::core

#include "klopfdog/core/config_file.hpp"

#include <algorithm>
#include <set>

#include "klopfdog/core/yaml_reader.hpp"

namespace klopfdog::core {

ConfigError::ConfigError(std::string file, int line, std::string key, const std::string& problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " +
                         (key.empty() ? "" : "key '" + key + "': ") + problem),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

namespace {

class Reader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  std::string name(const YAML::Node& node, const std::string& key) const {
    const auto text = scalar<std::string>(node, key, "a name");
    const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
    });
    if (!plain) fail(node, key, "'" + text + "' is not a name (letters, digits, '_', '-', '.')");
    return text;
  }
};

Model parse_model(const Reader& reader, const YAML::Node& node) {
  const auto text = reader.scalar<std::string>(node, "model", "a model name");
  if (text == "paper") return Model::paper;
  if (text == "klopf1988") return Model::klopf1988;
  reader.fail(node, "model", "must be 'paper' or 'klopf1988', not '" + text + "'");
}

std::vector<NeuronSpec> parse_neurons(const Reader& reader, const YAML::Node& list) {
  if (!list.IsSequence()) reader.fail(list, "neurons", "must be a list of {action, us, us_weight}");
  std::vector<NeuronSpec> neurons;
  for (const auto& item : list) {
    if (!item.IsMap()) reader.fail(item, "neurons", "each entry must be a map {action, us, us_weight}");
    NeuronSpec spec;
    std::set<std::string> keys;
    for (const auto& field : item) {
      const auto key = reader.key(field.first, "neurons", keys);
      if (key == "action")
        spec.action = reader.name(field.second, "neurons.action");
      else if (key == "us")
        spec.us = reader.name(field.second, "neurons.us");
      else if (key == "us_weight")
        spec.us_weight = reader.scalar<double>(field.second, "neurons.us_weight", "a number");
      else
        reader.fail(field.first, "neurons." + key, "unknown key (known: action, us, us_weight)");
    }
    if (spec.action.empty()) reader.fail(item, "neurons.action", "missing");
    if (spec.us.empty()) reader.fail(item, "neurons.us", "missing");
    spec.line = item.Mark().line + 1;
    neurons.push_back(spec);
  }
  return neurons;
}

// Cross-field rules, reported at the line of the key they concern.
void check_consistency(const Reader& reader, const YAML::Node& root, const BrainConfig& config) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < config.inputs.size(); ++i) {
    if (!seen.insert(config.inputs[i]).second) {
      reader.fail(root["inputs"][i], "inputs", "'" + config.inputs[i] + "' is listed twice");
    }
  }
  std::set<std::string> actions;
  for (std::size_t j = 0; j < config.neurons.size(); ++j) {
    const auto& neuron = config.neurons[j];
    const auto node = root["neurons"][j];
    if (!actions.insert(neuron.action).second) {
      reader.fail(node["action"], "neurons.action", "'" + neuron.action + "' has two neurons");
    }
    if (config.input_index(neuron.us) < 0) {
      reader.fail(node["us"], "neurons.us", "'" + neuron.us + "' is not one of the inputs");
    }
  }
  if (config.c.size() != static_cast<std::size_t>(config.tau)) {
    reader.fail(root["c"].IsDefined() ? root["c"] : root["tau"], "c",
                "must hold exactly tau = " + std::to_string(config.tau) + " values");
  }
  try {
    validate(config);
  } catch (const std::invalid_argument& problem) {
    const std::string message = problem.what();
    const auto key = message.substr(0, message.find(' '));
    reader.fail(root[key.substr(0, key.find('.'))], key, message.substr(key.size() + 1));
  }
}

}  // namespace

BrainConfig parse_brain_config(const std::string& yaml_text, const std::string& file) {
  const Reader reader(file);
  const YAML::Node root = reader.load(yaml_text);
  if (!root.IsMap()) throw ConfigError(file, 1, "", "a brain configuration is a YAML map of keys");

  BrainConfig config;
  config.c.clear();
  bool has_c = false;
  std::set<std::string> keys;
  for (const auto& entry : root) {
    const auto key = reader.key(entry.first, "", keys);
    const auto& value = entry.second;
    if (key == "model")
      config.model = parse_model(reader, value);
    else if (key == "tau")
      config.tau = reader.scalar<int>(value, key, "a whole number");
    else if (key == "threshold")
      config.threshold = reader.scalar<double>(value, key, "a number");
    else if (key == "initial_cs_weight")
      config.initial_cs_weight = reader.scalar<double>(value, key, "a number");
    else if (key == "neuron_threshold")
      config.neuron_threshold = reader.scalar<double>(value, key, "a number");
    else if (key == "min_weight")
      config.min_weight = reader.scalar<double>(value, key, "a number");
    else if (key == "max_weight")
      config.max_weight = reader.scalar<double>(value, key, "a number");
    else if (key == "period_ms")
      config.period_ms = reader.scalar<int>(value, key, "a whole number of milliseconds");
    else if (key == "c") {
      if (!value.IsSequence()) reader.fail(value, key, "must be a list of numbers");
      for (const auto& item : value) config.c.push_back(reader.scalar<double>(item, key, "a number"));
      has_c = true;
    } else if (key == "inputs") {
      if (!value.IsSequence()) reader.fail(value, key, "must be a list of names");
      for (const auto& item : value) {
        config.inputs.push_back(reader.name(item, key));
        config.input_lines.push_back(item.Mark().line + 1);
      }
    } else if (key == "neurons") {
      config.neurons = parse_neurons(reader, value);
    } else {
      reader.fail(entry.first, key,
                  "unknown key (known: model, tau, c, threshold, initial_cs_weight, neuron_threshold, "
                  "min_weight, max_weight, period_ms, inputs, neurons)");
    }
  }
  if (!has_c) config.c = BrainConfig{}.c;
  if (!root["inputs"]) throw ConfigError(file, 0, "inputs", "missing: name the brain's inputs");
  if (!root["neurons"]) throw ConfigError(file, 0, "neurons", "missing: list one neuron per action");
  check_consistency(reader, root, config);
  return config;
}

BrainConfig load_brain_config(const std::string& path) {
  return parse_brain_config(read_config_text(path), path);
}

void check_names_for_body(const BrainConfig& config, const std::string& file,
                          const std::vector<std::string>& body_actions,
                          const std::vector<std::string>& body_stimuli) {
  const auto known = [](const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
  };
  for (std::size_t i = 0; i < config.inputs.size(); ++i) {
    if (!known(body_stimuli, config.inputs[i])) {
      const int line = i < config.input_lines.size() ? config.input_lines[i] : 0;
      throw ConfigError(file, line, "inputs",
                        "'" + config.inputs[i] + "' is not a stimulus this body senses");
    }
  }
  for (const auto& neuron : config.neurons) {
    if (!known(body_actions, neuron.action)) {
      throw ConfigError(file, neuron.line, "neurons.action",
                        "'" + neuron.action + "' is not an action this body performs");
    }
  }
}

}  // namespace klopfdog::core

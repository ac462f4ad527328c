#include <gtest/gtest.h>

#include "klopfdog/core/config_file.hpp"

using klopfdog::core::ConfigError;
using klopfdog::core::Model;
using klopfdog::core::parse_brain_config;

namespace {
const char* kGood = R"(model: klopf1988
tau: 5
c: [5.0, 3.0, 1.5, 0.75, 0.25]
threshold: 0.5
initial_cs_weight: 0.1
inputs: [ball, head, back_front, back_middle, back_rear, chest, chin]
neurons:
  - {action: forward,  us: ball,  us_weight: 1.0}
  - {action: sit,      us: chin,  us_weight: 1.0}
  - {action: backward, us: chest, us_weight: 1.0}
)";

// Replaces the first occurrence of `from` in the good file.
std::string with(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expect_error(const std::string& text, int line, const std::string& key, const std::string& words) {
  try {
    parse_brain_config(text, "brain.yaml");
    FAIL() << "accepted a bad file; expected an error about " << key;
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.file(), "brain.yaml");
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_EQ(error.key(), key) << error.what();
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    EXPECT_EQ(std::string(error.what()).rfind("brain.yaml:" + std::to_string(line) + ":", 0), 0u)
        << error.what();
  }
}
}  // namespace

TEST(ConfigFile, ReadsTheIssuesExample) {
  const auto config = parse_brain_config(kGood, "brain.yaml");
  EXPECT_EQ(config.model, Model::klopf1988);
  EXPECT_EQ(config.tau, 5);
  ASSERT_EQ(config.c.size(), 5u);
  EXPECT_EQ(config.c[4], 0.25);
  EXPECT_EQ(config.inputs.size(), 7u);
  ASSERT_EQ(config.neurons.size(), 3u);
  EXPECT_EQ(config.neurons[1].action, "sit");
  EXPECT_EQ(config.neurons[1].us, "chin");
  EXPECT_EQ(config.period_ms, 96);  // default
}

TEST(ConfigFile, RefusesBadFilesWithLineAndKey) {
  expect_error(with("model: klopf1988", "model: rescorla"), 1, "model", "must be 'paper' or 'klopf1988'");
  expect_error(with("tau: 5", "tau: five"), 2, "tau", "whole number");
  expect_error(with("tau: 5", "tau: 4"), 3, "c", "exactly tau = 4");
  expect_error(with("threshold: 0.5", "threshold: 1.5"), 4, "threshold", "[0, 1)");
  expect_error(with("threshold: 0.5", "treshold: 0.5"), 4, "treshold", "unknown key");
  expect_error(with("chest, chin]", "chest, chin, ball]"), 6, "inputs", "'ball' is listed twice");
  expect_error(with("us: chin, ", "us: nose, "), 9, "neurons.us", "'nose' is not one of the inputs");
  expect_error(with("action: backward", "action: forward "), 10, "neurons.action", "two neurons");
  expect_error(with("us_weight: 1.0}", "us_weight: lots}"), 8, "neurons.us_weight", "a number");
  expect_error(with("us_weight: 1.0}", "colour: red}"), 8, "neurons.colour", "unknown key");
}

// Keys that are lists, maps or empty made yaml-cpp's conversion throw its own
// exception out of the reader.
TEST(ConfigFile, KeysMustBeWords) {
  expect_error(with("tau: 5", "[tau]: 5"), 2, "", "a key must be a word");
  expect_error(with("tau: 5", "~: 5"), 2, "", "a key must be a word");
  expect_error(with("us: chin,", "{us: chin}: 1,"), 9, "neurons", "a key must be a word");
}

// yaml-cpp keeps both entries of a key given twice and looks up the first: a second
// `neurons` list longer than the first made the reader index past it (yaml-cpp's
// InvalidNode), a second `inputs` list was silently appended.
TEST(ConfigFile, KeysGivenTwiceAreRefused) {
  const std::string twice = std::string(kGood) + "neurons:\n  - {action: forward, us: ball}\n";
  expect_error(twice, 11, "neurons", "given twice");
  expect_error(std::string(kGood) + "inputs: [head]\n", 11, "inputs", "given twice");
  expect_error(with("us: chin,", "us: chin, us: ball,"), 9, "neurons.us", "given twice");
}

TEST(ConfigFile, RefusesInvalidYaml) {
  try {
    parse_brain_config("model: [paper\n", "x.yaml");
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_GE(error.line(), 1);
    EXPECT_NE(std::string(error.what()).find("not valid YAML"), std::string::npos);
  }
}

TEST(ConfigFile, MissingSectionsAreNamed) {
  try {
    parse_brain_config("model: paper\n", "x.yaml");
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.key(), "inputs");
  }
}

TEST(ConfigFile, BodyNamesAreChecked) {
  auto config = parse_brain_config(with("{action: sit,", "{action: roll,"), "brain.yaml");
  const std::vector<std::string> actions{"forward", "backward", "sit"};
  const std::vector<std::string> stimuli{"ball",      "head", "back_front", "back_middle",
                                         "back_rear", "back", "chest",      "chin"};
  try {
    klopfdog::core::check_names_for_body(config, "brain.yaml", actions, stimuli);
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.line(), 9);
    EXPECT_EQ(error.key(), "neurons.action");
  }
  const auto good = parse_brain_config(kGood, "brain.yaml");
  EXPECT_NO_THROW(klopfdog::core::check_names_for_body(good, "brain.yaml", actions, stimuli));
}

TEST(ConfigFile, ShippedBehaviourSetsLoad) {
  for (const char* name : {"natural", "natural-training", "natural-training-paper", "unnatural"}) {
    const auto path = std::string(KLOPFDOG_CONFIG_DIR) + "/" + name + ".yaml";
    EXPECT_NO_THROW(klopfdog::core::load_brain_config(path)) << path;
  }
  const auto unnatural =
      klopfdog::core::load_brain_config(std::string(KLOPFDOG_CONFIG_DIR) + "/unnatural.yaml");
  EXPECT_EQ(unnatural.neurons[unnatural.neuron_index("backward")].us, "ball");
  EXPECT_EQ(unnatural.neurons[unnatural.neuron_index("sit")].us, "head");
  EXPECT_EQ(unnatural.neurons[unnatural.neuron_index("forward")].us, "chest");
  const auto natural = klopfdog::core::load_brain_config(std::string(KLOPFDOG_CONFIG_DIR) + "/natural.yaml");
  EXPECT_EQ(natural.neurons[natural.neuron_index("sit")].us, "back");
}

// libFuzzer: the study-sets reader (core::parse_study_sets, which load_study_sets
// runs on a file's text) on arbitrary text. The configurations a set may name are
// the shipped ones (config/); any other name finds nothing. It may refuse only with
// a ConfigError; what it accepts has a start among its sets and every variant builds.
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "fuzz_support.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/core/network.hpp"
#include "klopfdog/core/study_sets.hpp"

namespace {

const std::map<std::string, std::string>& shipped_configs() {
  static const std::map<std::string, std::string> configs = [] {
    std::map<std::string, std::string> texts;
    for (const char* name :
         {"natural.yaml", "natural-training.yaml", "natural-training-paper.yaml", "unnatural.yaml"})
      texts[name] = klopfdog::fuzz::shipped(name);
    return texts;
  }();
  return configs;
}

klopfdog::core::NamedConfig find(const std::string& name) {
  const auto& configs = shipped_configs();
  const auto found = configs.find(name);
  if (found == configs.end()) return {"config/" + name, std::nullopt};
  return {"config/" + name, found->second};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace klopfdog;
  const std::string text(reinterpret_cast<const char*>(data), size);
  core::StudySets sets;
  try {
    sets = core::parse_study_sets(text, "sets.yaml", find);
  } catch (const core::ConfigError&) {
    return 0;
  }
  if (sets.sets.empty() || sets.start >= sets.sets.size())
    fuzz::broken("accepted, yet no start among the sets");
  try {
    for (const auto& variant : core::study_variants(sets)) const core::Network network(variant.brain);
  } catch (const std::invalid_argument& problem) {
    fuzz::broken("accepted, yet a variant does not build", problem.what());
  }
  return 0;
}

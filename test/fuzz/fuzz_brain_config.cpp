// libFuzzer: the brain configuration reader (core::parse_brain_config, which
// load_brain_config runs on a file's text) on arbitrary text. It may refuse only
// with a ConfigError (file, line, key); what it accepts passes core::validate and
// builds a network.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_support.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/core/network.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace klopfdog;
  const std::string text(reinterpret_cast<const char*>(data), size);
  core::BrainConfig config;
  try {
    config = core::parse_brain_config(text, "fuzz.yaml");
  } catch (const core::ConfigError& error) {
    if (error.file() != "fuzz.yaml" || error.line() < 0)
      fuzz::broken("a ConfigError names another file", error.what());
    return 0;
  }
  try {
    core::validate(config);
    const core::Network network(config);
  } catch (const std::invalid_argument& problem) {
    fuzz::broken("accepted, yet not valid", problem.what());
  }
  return 0;
}

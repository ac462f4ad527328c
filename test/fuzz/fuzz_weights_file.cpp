// libFuzzer: the weights file reader (core::parse_weights, which load_weights runs
// on a file's text) on arbitrary text, for the shipped natural training brain.
//
// A file is checksummed, so most random text dies at the end line. With the first
// byte odd the target writes the right end line under the rest, so the lines above
// it are fuzzed too. It may refuse only with a WeightsError, and then leaves the
// network as it was; what it accepts writes back out as a file that reads again to
// the same weights.
#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "fuzz_support.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/core/weights_file.hpp"

namespace {

using namespace klopfdog;

// The checksum of weights_file.cpp (FNV-1a, 64 bits) over everything before "end ".
std::string end_line(const std::string& body) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char byte : body) {
    hash ^= byte;
    hash *= 1099511628211ull;
  }
  char line[48];
  std::snprintf(line, sizeof line, "end %016" PRIx64 "\n", hash);
  return line;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const core::BrainConfig config =
      core::parse_brain_config(fuzz::shipped("natural-training.yaml"), "natural-training.yaml");
  if (size < 1) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) text += end_line(text);

  core::Network network(config);
  const std::string before = core::format_weights(network, config);
  try {
    core::parse_weights(network, config, text, "fuzz.weights");
  } catch (const core::WeightsError&) {
    if (core::format_weights(network, config) != before) fuzz::broken("refused, yet the network changed");
    return 0;
  }
  const std::string after = core::format_weights(network, config);
  core::Network again(config);
  try {
    core::parse_weights(again, config, after, "again.weights");
  } catch (const core::WeightsError& error) {
    fuzz::broken("accepted weights do not read back", error.what());
  }
  if (core::format_weights(again, config) != after) fuzz::broken("accepted weights read back different");
  return 0;
}

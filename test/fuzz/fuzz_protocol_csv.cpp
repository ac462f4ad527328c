// libFuzzer: the conditioning-protocol reader (core::read_protocol) on arbitrary
// text, against the shipped natural training brain. It may refuse only with a
// ProtocolError naming the file and line; what it accepts has one finite value per
// input and row, and runs through the network (the first rows, to keep runs short).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/core/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace klopfdog;
  static const core::BrainConfig config =
      core::parse_brain_config(fuzz::shipped("natural-training.yaml"), "natural-training.yaml");
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  core::Protocol protocol;
  try {
    protocol = core::read_protocol(in, config, "fuzz.csv");
  } catch (const core::ProtocolError& error) {
    if (std::string(error.what()).rfind("fuzz.csv:", 0) != 0)
      fuzz::broken("a ProtocolError without file and line");
    return 0;
  }
  if (protocol.inputs != static_cast<int>(config.inputs.size()) ||
      protocol.values.size() != protocol.rows() * config.inputs.size()) {
    fuzz::broken("accepted rows of the wrong width");
  }
  for (const double value : protocol.values) {
    if (!std::isfinite(value)) fuzz::broken("accepted a value that is not finite");
  }
  if (protocol.rows() > 16) {
    protocol.steps.resize(16);
    protocol.values.resize(16 * config.inputs.size());
  }
  core::Network network(config);
  std::ostringstream trace;
  core::run_protocol(protocol, network, config, trace);
  return 0;
}

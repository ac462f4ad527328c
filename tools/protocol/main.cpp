// klopfdog protocol --config BRAIN.yaml PROTOCOL.csv
// Runs a conditioning protocol through the learning core and prints the trace.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "cli.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/core/protocol.hpp"

namespace {
const char* kUsage =
    "usage: klopfdog protocol --config BRAIN.yaml PROTOCOL.csv\n"
    "  Runs each row of PROTOCOL.csv (header: step,<input>,...) as one brain step and\n"
    "  prints step,m:<neuron>,...,w:<neuron>:<input>,...,action as CSV on stdout.\n";
}

int main(int argc, char** argv) {
  using namespace klopfdog;
  return cli::run_command("klopfdog protocol", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto config_path = args.option("config", "");
    const auto files = args.positional();
    if (config_path.empty() || files.size() != 1)
      throw cli::UsageError("give --config BRAIN.yaml and one PROTOCOL.csv");
    const auto config = core::load_brain_config(config_path);
    std::ifstream in(files[0]);
    if (!in) throw std::runtime_error(files[0] + ": cannot open the file");
    auto protocol = core::read_protocol(in, config, files[0]);
    return [config, protocol = std::move(protocol)] {
      core::Network network(config);
      core::run_protocol(protocol, network, config, std::cout);
      std::cout.flush();
      return std::cout ? cli::kExitOk : cli::kExitFailure;
    };
  });
}

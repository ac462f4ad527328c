#include "klopfdog/core/protocol.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <istream>
#include <ostream>
#include <sstream>

#include "klopfdog/core/csv.hpp"

namespace klopfdog::core {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

std::string number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace

Protocol read_protocol(std::istream& in, const BrainConfig& config, const std::string& name) {
  const auto fail = [&](int line, const std::string& problem) -> void {
    throw ProtocolError(name + ":" + std::to_string(line) + ": " + problem);
  };
  Protocol protocol;
  protocol.inputs = static_cast<int>(config.inputs.size());
  std::string line;
  if (!std::getline(in, line)) fail(1, "empty file: expected a header 'step,<input>,...'");
  const auto header = split_csv_line(line);
  if (header.empty() || trim(header[0]) != "step") fail(1, "the first column must be 'step'");
  std::vector<int> column_input;
  for (std::size_t c = 1; c < header.size(); ++c) {
    const auto column = trim(header[c]);
    const int index = config.input_index(column);
    if (index < 0) fail(1, "unknown column '" + column + "': not an input of this brain");
    for (int seen : column_input) {
      if (seen == index) fail(1, "column '" + column + "' appears twice");
    }
    column_input.push_back(index);
  }
  int number_of_line = 1;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (trim(line).empty()) continue;
    const auto cells = split_csv_line(line);
    if (cells.size() != header.size()) {
      fail(number_of_line, "ragged row: " + std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    }
    const auto step_text = trim(cells[0]);
    char* end = nullptr;
    errno = 0;
    const long long step = std::strtoll(step_text.c_str(), &end, 10);
    if (step_text.empty() || *end != '\0' || errno != 0)
      fail(number_of_line, "step '" + step_text + "' is not a whole number");
    protocol.steps.push_back(step);
    const std::size_t base = protocol.values.size();
    protocol.values.resize(base + static_cast<std::size_t>(protocol.inputs), 0.0);
    for (std::size_t c = 1; c < cells.size(); ++c) {
      const auto text = trim(cells[c]);
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(value)) {
        fail(number_of_line, "column '" + trim(header[c]) + "': '" + text + "' is not a number");
      }
      protocol.values[base + static_cast<std::size_t>(column_input[c - 1])] = value;
    }
  }
  return protocol;
}

void write_trace_header(std::ostream& out, const Network& network, const BrainConfig& config) {
  out << "step";
  for (const auto& neuron : config.neurons) out << ",m:" << neuron.action;
  for (int j = 0; j < network.neurons(); ++j) {
    for (int i = 0; i < network.inputs(); ++i) {
      if (network.is_learned(j, i)) {
        out << ",w:" << config.neurons[static_cast<std::size_t>(j)].action << ":"
            << config.inputs[static_cast<std::size_t>(i)];
      }
    }
  }
  out << ",action\n";
}

void write_trace_row(std::ostream& out, long long step, const Network& network, const BrainConfig& config) {
  out << step;
  for (int j = 0; j < network.neurons(); ++j) out << "," << number(network.activity(j));
  for (int j = 0; j < network.neurons(); ++j) {
    for (int i = 0; i < network.inputs(); ++i) {
      if (network.is_learned(j, i)) out << "," << number(network.net_weight(j, i));
    }
  }
  out << ",";
  if (network.selected() != kNoAction)
    out << config.neurons[static_cast<std::size_t>(network.selected())].action;
  out << "\n";
}

void run_protocol(const Protocol& protocol, Network& network, const BrainConfig& config, std::ostream& out) {
  write_trace_header(out, network, config);
  for (std::size_t r = 0; r < protocol.rows(); ++r) {
    network.step({protocol.row(r), static_cast<std::size_t>(protocol.inputs)});
    write_trace_row(out, protocol.steps[r], network, config);
  }
}

}  // namespace klopfdog::core

// Conditioning protocols as CSV, and the trace a run of one produces.
//
// Protocol: a header `step,<input>,...` naming any subset of the brain's inputs
// (missing ones read 0), then one row of stimulus values per brain step.
// Trace: `step,m:<neuron>,...,w:<neuron>:<input>,...,action`, numbers in %.17g so
// that they read back exactly.
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "klopfdog/core/network.hpp"

namespace klopfdog::core {

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Protocol {
  int inputs = 0;                // values per row: one per brain input, in config order
  std::vector<long long> steps;  // the step column, echoed into the trace
  std::vector<double> values;    // rows x inputs, row-major
  std::size_t rows() const { return steps.size(); }
  const double* row(std::size_t r) const { return values.data() + r * static_cast<std::size_t>(inputs); }
};

Protocol read_protocol(std::istream& in, const BrainConfig& config, const std::string& name);

void write_trace_header(std::ostream& out, const Network& network, const BrainConfig& config);
void write_trace_row(std::ostream& out, long long step, const Network& network, const BrainConfig& config);

// Runs every row through the network and writes the whole trace.
void run_protocol(const Protocol& protocol, Network& network, const BrainConfig& config, std::ostream& out);

}  // namespace klopfdog::core

#include <gtest/gtest.h>

#include <sstream>

#include "brain_fixtures.hpp"
#include "klopfdog/core/protocol.hpp"

using klopfdog::core::Model;
using klopfdog::core::ProtocolError;

namespace {
klopfdog::core::Protocol read(const std::string& text) {
  std::istringstream in(text);
  return klopfdog::core::read_protocol(in, klopfdog::test::two_input_brain(Model::klopf1988), "p.csv");
}
void expect_error(const std::string& text, const std::string& words) {
  try {
    read(text);
    FAIL() << "accepted: " << text;
  } catch (const ProtocolError& error) {
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
  }
}
}  // namespace

TEST(Protocol, MissingInputsReadZero) {
  const auto protocol = read("step,us\n0,0\n1,1\n");
  ASSERT_EQ(protocol.rows(), 2u);
  EXPECT_EQ(protocol.row(1)[0], 0.0);  // cs, not in the header
  EXPECT_EQ(protocol.row(1)[1], 1.0);
}

TEST(Protocol, ErrorsNameTheLine) {
  expect_error("step,cs,nose\n0,0,0\n", "p.csv:1: unknown column 'nose'");
  expect_error("time,cs\n", "p.csv:1: the first column must be 'step'");
  expect_error("step,cs\n0,0\n1,x\n", "p.csv:3: column 'cs': 'x' is not a number");
  expect_error("step,cs\n0,0\n1\n", "p.csv:3: ragged row");
  expect_error("step,cs\n0,0,1\n", "p.csv:2: ragged row");
  expect_error("step,cs\nfirst,0\n", "p.csv:2: step 'first'");
  expect_error("step,cs,cs\n", "appears twice");
  expect_error("", "empty file");
}

TEST(Protocol, TraceHasOneColumnPerActivityAndLearnedWeight) {
  const auto config = klopfdog::test::two_input_brain(Model::klopf1988);
  klopfdog::core::Network network(config);
  std::ostringstream out;
  klopfdog::core::run_protocol(read("step,cs,us\n0,0,0\n1,1,0\n2,1,1\n"), network, config, out);
  EXPECT_EQ(out.str(),
            "step,m:A,w:A:cs,action\n"
            "0,0,0,\n"
            "1,0,0,\n"
            "2,1,0.20000000000000004,A\n");
}

#include <gtest/gtest.h>

#include <sstream>

#include "brain_fixtures.hpp"
#include "klopfdog/core/csv.hpp"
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

TEST(Csv, SplitsPlainCells) {
  using klopfdog::core::split_csv_line;
  using Cells = std::vector<std::string>;
  EXPECT_EQ(split_csv_line("step,cs,us"), (Cells{"step", "cs", "us"}));
  EXPECT_EQ(split_csv_line("0,1,\r"), (Cells{"0", "1", ""}));  // a file saved on Windows
  EXPECT_EQ(split_csv_line(",,"), (Cells{"", "", ""}));
  EXPECT_EQ(split_csv_line(" a , b"), (Cells{" a ", " b"}));  // spaces are the reader's to trim
  EXPECT_EQ(split_csv_line(""), Cells{});
  EXPECT_EQ(split_csv_line("\r"), Cells{});
  EXPECT_EQ(split_csv_line("one"), (Cells{"one"}));
}

TEST(Protocol, ReadsAFileSavedOnWindows) {
  const auto protocol = read("step,cs,us\r\n0,1,0\r\n\r\n1,0,1\r\n");
  ASSERT_EQ(protocol.rows(), 2u);
  EXPECT_EQ(protocol.row(0)[0], 1.0);
  EXPECT_EQ(protocol.row(1)[1], 1.0);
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

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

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

namespace {
// The training a person gives, as `klopfdog protocol` runs it (one brain step a
// row): five rounds of the three back buttons, each with its own US, the US two
// steps after the button, both held 10 steps; then one button alone.
struct Binding {
  const char *button, *us, *action;
};
constexpr Binding kBindings[] = {
    {"back_front", "ball", "forward"}, {"back_middle", "chin", "sit"}, {"back_rear", "chest", "backward"}};
constexpr int kRounds = 5;
constexpr int kProbeRows = 10;

std::string person_training(bool in_turns, const char* probe) {
  const std::vector<std::string> columns{"ball",      "head",  "back_front", "back_middle",
                                         "back_rear", "chest", "chin"};
  std::string csv = "step";
  for (const auto& column : columns) csv += "," + column;
  csv += "\n";
  int step = 0;
  auto row = [&](const char* a, const char* b) {
    csv += std::to_string(step++);
    for (const auto& column : columns) csv += (column == a || column == b) ? ",1" : ",0";
    csv += "\n";
  };
  for (int i = 0; i < 5; ++i) row("", "");
  for (int n = 0; n < 3 * kRounds; ++n) {
    const Binding& binding = kBindings[in_turns ? n % 3 : n / kRounds];
    for (int i = 0; i < 12; ++i) row(binding.button, i >= 2 ? binding.us : "");
    for (int i = 0; i < 20; ++i) row("", "");
  }
  for (int i = 0; i < kProbeRows; ++i) row(probe, "");
  return csv;
}

// The action column of the last `rows` rows of a trace.
std::vector<std::string> last_actions(const std::string& trace, int rows) {
  std::vector<std::string> actions;
  std::istringstream in(trace);
  for (std::string line; std::getline(in, line);) actions.push_back(line.substr(line.rfind(',') + 1));
  return {actions.end() - rows, actions.end()};
}
}  // namespace

TEST(Protocol, ThreeButtonsTrainedTogetherEachSelectsOnlyItsOwnAction) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    const auto config = klopfdog::test::natural_training_brain(model);
    for (bool in_turns : {true, false}) {
      for (const auto& binding : kBindings) {
        std::istringstream in(person_training(in_turns, binding.button));
        const auto protocol = klopfdog::core::read_protocol(in, config, "training.csv");
        klopfdog::core::Network network(config);
        std::ostringstream trace;
        klopfdog::core::run_protocol(protocol, network, config, trace);
        for (const auto& action : last_actions(trace.str(), kProbeRows)) {
          EXPECT_EQ(action, binding.action)
              << model_name(model) << (in_turns ? ", in turns: " : ", one after another: ") << binding.button
              << " alone";
        }
      }
    }
  }
}

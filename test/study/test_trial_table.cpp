// The trial table, the CSV every study writes and merge and the report read.
#include <gtest/gtest.h>

#include <sstream>

#include "klopfdog/study/trial_table.hpp"

namespace klopfdog::study {
namespace {

TrialRow a_row() {
  TrialRow r;
  r.version = "0.1.0";
  r.study_seed = 7;
  r.subject = 3;
  r.phase = "training";
  r.set = "natural";
  r.action = "task";
  r.time_s = 191.25;
  r.parameters = "think_mean_s=2";
  r.shard = "2/4";
  return r;
}

TEST(TrialTable, ARowReadsBackAsWritten) {
  std::stringstream table;
  write_table(table, {a_row()});
  const auto rows = read_table(table, "trials.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(format_row(rows[0]), format_row(a_row()));
  EXPECT_EQ(rows[0].shard, "2/4");
}

// A table written before rows carried their shard is still read, as one whole study.
TEST(TrialTable, ATableFromBeforeTheShardColumnReadsAsAWholeStudy) {
  const std::string header = trial_header().substr(0, trial_header().rfind(','));
  const std::string row = format_row(a_row());
  std::stringstream old(header + "\n" + row.substr(0, row.rfind(',')) + "\n");
  const auto rows = read_table(old, "old.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].shard, "1/1");
  EXPECT_EQ(rows[0].subject, 3);
  EXPECT_DOUBLE_EQ(rows[0].time_s, 191.25);
  // Its rows have the old count of columns: a present-day row in it is refused.
  std::stringstream mixed(header + "\n" + row + "\n");
  EXPECT_THROW(read_table(mixed, "mixed.csv"), TableError);
}

TEST(TrialTable, AnotherHeaderOrARaggedRowIsRefusedNamingTheLine) {
  std::stringstream foreign("step,ball\n0,1\n");
  EXPECT_THROW(read_table(foreign, "protocol.csv"), TableError);
  std::stringstream ragged(trial_header() + "\n1,2,3\n");
  try {
    read_table(ragged, "trials.csv");
    ADD_FAILURE() << "a ragged row was read";
  } catch (const TableError& e) {
    EXPECT_NE(std::string(e.what()).find("trials.csv:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace klopfdog::study

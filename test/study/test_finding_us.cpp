// Fig. 8's finding with the default subject parameters, on the real simulator: for
// every action the natural set's US is found faster, on average, than the
// unnatural set's. Four subjects, 24 searches: about 45 s of wall time on 2 cores.
#include <gtest/gtest.h>

#include <map>

#include "klopfdog/study/bridge_arena.hpp"
#include "klopfdog/study/study.hpp"

namespace klopfdog::study {
namespace {

// Fig. 8's finding with the default subject parameters: for every action the
// natural set's US is found faster, on average, than the unnatural set's.
TEST(FindingUs, DefaultSubjectsFindTheNaturalUsFasterForAllThreeActions) {
  StudyConfig config;
  config.seed = 2004;
  config.subjects = 4;
  config.training = false;
  config.config_dir = KLOPFDOG_CONFIG_DIR;
  config.arena = simulated_dog();
  std::vector<int> subjects(static_cast<std::size_t>(config.subjects));
  for (int i = 0; i < config.subjects; ++i) subjects[static_cast<std::size_t>(i)] = i;
  const auto rows = run_subjects(config, subjects, 2, {});
  ASSERT_EQ(rows.size(), 24u);
  std::map<std::string, std::vector<double>> times;
  for (const auto& row : rows) {
    ASSERT_EQ(row.success, 1) << row.set << " " << row.action;
    times[row.set + ":" + row.action].push_back(row.time_s);
  }
  const auto mean = [&](const std::string& key) {
    double sum = 0;
    for (double t : times[key]) sum += t;
    return sum / static_cast<double>(times[key].size());
  };
  for (const char* action : {"forward", "sit", "backward"}) {
    EXPECT_LT(mean(std::string("natural:") + action), mean(std::string("unnatural:") + action)) << action;
  }
}

}  // namespace
}  // namespace klopfdog::study

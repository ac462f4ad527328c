// Virtual subjects on the real simulator: training with the natural set's training
// variant, a sabotaged run, determinism, and finding the US.
#include <gtest/gtest.h>

#include "klopfdog/core/config_file.hpp"
#include "klopfdog/study/bridge_arena.hpp"
#include "klopfdog/study/phases.hpp"
#include "klopfdog/study/sim_arena.hpp"
#include "klopfdog/study/study.hpp"

namespace klopfdog::study {
namespace {

core::BrainConfig brain(const char* file) {
  return core::load_brain_config(std::string(KLOPFDOG_CONFIG_DIR) + "/" + file);
}

TrainingPlan natural_plan() { return plan_for({"ball", "chin", "chest"}, {"chest", "head", "ball"}); }

TEST(Training, NaturalTrainingVariantConditionsAllThreeButtonsAndPassesTheTaskWithin300s) {
  const auto config = brain("natural-training.yaml");
  SimArena arena({config, 1, true});
  Subject subject(SubjectParameters{}, 1);
  const auto result = train_and_perform(subject, arena, natural_plan());
  EXPECT_TRUE(result.success) << result.verdict.reason;
  EXPECT_LT(result.time_s, 300.0) << "pairings " << result.pairings[0] << "+" << result.pairings[1] << "+"
                                  << result.pairings[2] << ", probes " << result.probes << ", slips "
                                  << result.slips << ", task attempts " << result.task_attempts;
  const char* buttons[] = {"back_front", "back_middle", "back_rear"};
  for (std::size_t i = 0; i < 3; ++i) {
    const int neuron = config.neuron_index(actions::action_name(actions::kBrainActions[i]));
    const int button = config.input_index(buttons[i]);
    EXPECT_GT(arena.net_weight(neuron, button), config.threshold) << buttons[i];
    EXPECT_GE(result.pairings[i], 1);
  }
  EXPECT_GE(result.verdict.forward_m, 0.3);
  EXPECT_GE(result.verdict.sit_s, 2.0);
  EXPECT_LE(result.verdict.closest_return_m, 0.15);
}

TEST(Training, ButtonsPairedWithTheWrongUsAreJudgedAFailure) {
  SimArena arena({brain("natural-training.yaml"), 12, true});
  SubjectParameters careless;
  careless.max_task_attempts = 1;
  Subject subject(careless, 12);
  auto plan = natural_plan();
  plan.us = {Gesture::kHandAtChest, Gesture::kPressChin, Gesture::kShowBall};  // forward <- backward's US
  plan.trust_any_response = true;
  const auto result = train_and_perform(subject, arena, plan);
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.verdict.reason.find("never went 0.30 m forward"), std::string::npos)
      << result.verdict.reason;
}

TEST(Training, TheSameSeedGivesIdenticalRows) {
  StudyConfig config;
  config.seed = 5;
  config.sets = SetChoice::kNatural;
  config.finding = false;
  config.config_dir = KLOPFDOG_CONFIG_DIR;
  config.arena = simulated_dog();
  const auto first = run_subject(config, 0);
  const auto second = run_subject(config, 0);
  ASSERT_EQ(first.size(), 1u);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(format_row(first[0]), format_row(second[0]));
}

TEST(Training, ShardsHoldExactlyTheSubjectsOfASingleRun) {
  std::vector<int> all;
  for (int k = 1; k <= 3; ++k) {
    for (int i : shard_subjects(10, k, 3)) all.push_back(i);
  }
  std::sort(all.begin(), all.end());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(all[static_cast<std::size_t>(i)], i);
  StudyConfig config;
  EXPECT_EQ(subject_seed(config, 3), derive_seed(config.seed, 3));
  EXPECT_NE(subject_seed(config, 3), subject_seed(config, 4));
}

}  // namespace
}  // namespace klopfdog::study

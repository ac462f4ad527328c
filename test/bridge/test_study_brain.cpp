// The study brain swaps behaviour sets when asked on BRAIN_SELECT: each install
// starts afresh, a bad request is refused and the running brain goes on, and the
// frame acked carries across a swap.
#include <gtest/gtest.h>

#include "klopfdog/bridge/study_brain.hpp"
#include "klopfdog/core/config_file.hpp"
#include "lcm_test_support.hpp"

namespace klopfdog {
namespace {

class LastStateSink final : public bridge::BrainSink {
 public:
  void stimulus_event(const lcmt_stimulus_event&) noexcept override {}
  void brain_state(const lcmt_brain_state& m) noexcept override { state = m; }
  void action_command(const lcmt_action_command& m) noexcept override { command = m; }
  lcmt_brain_state state;
  lcmt_action_command command;
};

lcmt_brain_select request(std::int64_t id, const std::string& set, std::int8_t phase,
                          const std::string& action = "") {
  lcmt_brain_select select;
  bridge::prepare(select);
  select.request = id;
  select.set = set;
  select.phase = phase;
  select.action = action;
  return select;
}

constexpr auto kTraining = lcmt_brain_select::PHASE_TRAINING;
constexpr auto kFinding = lcmt_brain_select::PHASE_FINDING_US;

class StudyBrainTest : public ::testing::Test {
 protected:
  StudyBrainTest()
      : sets_(core::load_study_sets(test::config_path("study-sets.yaml"))), brain_(sets_, sink_) {}

  // `seconds` of frames every 32 ms, the given stimuli held.
  void feed(double seconds, std::initializer_list<const char*> held = {}) {
    hal::Stimuli stimuli{};
    for (const char* name : held) stimuli[static_cast<std::size_t>(test::stimulus(name))] = 1.0;
    for (double t = 0; t < seconds; t += 0.032) {
      brain_.on_update(test::make_frame(utime_, frame_, stimuli));
      utime_ += 32000;
      frame_ += 4;
    }
  }
  // Pairs back_middle with the chin (sit's US while training the natural set).
  void train_sit() {
    for (int i = 0; i < 4; ++i) {
      feed(0.2, {"back_middle"});
      feed(1.0, {"back_middle", "chin"});
      feed(2.0);
    }
  }
  double back_middle_to_sit() const {
    const auto& n = brain_.active().network();
    const auto& config = brain_.active().config();
    return n.net_weight(config.neuron_index("sit"), config.input_index("back_middle"));
  }

  core::StudySets sets_;
  LastStateSink sink_;
  bridge::StudyBrain brain_;
  std::int64_t utime_ = 1'000'000, frame_ = 0;
};

TEST_F(StudyBrainTest, StartsWithTheStartSetsTrainingBrainAndAnnouncesIt) {
  const auto& hello = brain_.announcement();
  EXPECT_EQ(hello.request, -1);
  EXPECT_TRUE(hello.accepted);
  EXPECT_EQ(hello.set, "natural");
  EXPECT_EQ(hello.phase, kTraining);
  EXPECT_EQ(hello.config, "natural-training.yaml");
  EXPECT_EQ(hello.us, "ball+chin+chest");
  EXPECT_EQ(hello.after_frame_number, -1);
  EXPECT_EQ(bridge::validate(hello), nullptr);
  EXPECT_EQ(brain_.active().network().neurons(), 3);
}

TEST_F(StudyBrainTest, AFindingTrialRunsOneBehaviourAloneAndTrainingStartsAfresh) {
  train_sit();
  ASSERT_GT(back_middle_to_sit(), 0.5) << "the natural set learned the button";
  ASSERT_GT(brain_.active().steps(), 100);
  const auto& found = brain_.select(request(7, "unnatural", kFinding, "sit"));
  EXPECT_TRUE(found.accepted);
  EXPECT_EQ(found.request, 7);
  EXPECT_EQ(found.config, "unnatural.yaml");
  EXPECT_EQ(found.us, "head");
  EXPECT_EQ(found.after_frame_number, frame_ - 4) << "installed after the last frame handled";
  EXPECT_EQ(bridge::validate(found), nullptr);
  EXPECT_EQ(brain_.active().network().neurons(), 1);
  EXPECT_EQ(brain_.active().steps(), 0) << "the installed brain counts its steps afresh";
  EXPECT_EQ(brain_.active().last_frame_number(), frame_ - 4) << "the ack carries on";

  feed(0.5, {"head"});  // the unnatural set's sit US, alone
  EXPECT_EQ(sink_.state.num_neurons, 1);
  EXPECT_EQ(sink_.command.action_name, "sit");

  ASSERT_TRUE(brain_.select(request(8, "natural", kTraining)).accepted);
  const core::Network fresh(sets_.sets[0].training);
  const auto& config = sets_.sets[0].training;
  EXPECT_EQ(back_middle_to_sit(),
            fresh.net_weight(config.neuron_index("sit"), config.input_index("back_middle")))
      << "the natural set starts afresh, not from what it learned before";
  EXPECT_EQ(brain_.active().network().steps(), 0);
  EXPECT_EQ(brain_.installs(), 2);
}

TEST_F(StudyBrainTest, ABadRequestIsRefusedAndTheRunningBrainGoesOn) {
  train_sit();
  const double learned = back_middle_to_sit();
  const auto& unknown = brain_.select(request(3, "sporty", kTraining));
  EXPECT_FALSE(unknown.accepted);
  EXPECT_EQ(unknown.reason, "no such set in the study-sets file");
  EXPECT_EQ(unknown.set, "natural") << "names what runs on";
  EXPECT_EQ(bridge::validate(unknown), nullptr);
  const auto& no_behaviour = brain_.select(request(4, "natural", kFinding, "stop"));
  EXPECT_FALSE(no_behaviour.accepted);
  EXPECT_EQ(no_behaviour.reason, "the set has no such behaviour");
  EXPECT_EQ(back_middle_to_sit(), learned) << "nothing was reset";
  EXPECT_EQ(brain_.installs(), 0);
}

TEST(StudyBrainMessages, MalformedSelectsAreRefusedByValidation) {
  auto good = request(1, "natural", kFinding, "sit");
  EXPECT_EQ(bridge::validate(good), nullptr);
  auto bad = good;
  bad.phase = 5;
  EXPECT_STREQ(bridge::validate(bad), "unknown phase");
  bad = good;
  bad.action = "";
  EXPECT_STREQ(bridge::validate(bad), "finding US needs an action");
  bad = request(1, "natural", kTraining, "sit");
  EXPECT_STREQ(bridge::validate(bad), "an action given for training");
  bad = good;
  bad.set = "na/tural";
  EXPECT_NE(bridge::validate(bad), nullptr);
  bad = good;
  bad.request = -2;
  EXPECT_NE(bridge::validate(bad), nullptr);
  bad = good;
  bad.schema_version = 9;
  EXPECT_STREQ(bridge::validate(bad), "unknown schema_version");
}

}  // namespace
}  // namespace klopfdog

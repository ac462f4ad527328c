// Action semantics (klopfdog/robot/actions.hpp), on the real motion module.
#include <gtest/gtest.h>

#include <vector>

#include "klopfdog/robot/actions.hpp"

using namespace klopfdog;
using actions::ActionEvent;
using actions::ActionExecutor;

namespace {

struct Rig {
  motion::MotionGenerator motion{motion::kStand};
  ActionExecutor executor{motion};
  std::vector<ActionEvent> events;
  double targets[ers7::kJointCount];
  void run_s(double seconds) {
    const int frames = static_cast<int>(seconds * 1000.0 / ers7::kFrameMs);
    for (int i = 0; i < frames; ++i) {
      executor.next_frame(targets);
      ActionEvent e;
      while (executor.pop_event(&e)) events.push_back(e);
    }
  }
  void command(actions::Action a) {
    executor.command(a);
    ActionEvent e;
    while (executor.pop_event(&e)) events.push_back(e);
  }
  int count(actions::EventKind kind, actions::Action action) const {
    int n = 0;
    for (const auto& e : events) n += e.kind == kind && e.action == action;
    return n;
  }
};

}  // namespace

TEST(Actions, WalkBoutRunsOutThenFinishesStanding) {
  Rig rig;
  rig.command(actions::kForward);
  EXPECT_EQ(rig.count(actions::kStarted, actions::kForward), 1);
  rig.run_s(0.5);
  EXPECT_TRUE(rig.motion.walking());
  EXPECT_EQ(rig.count(actions::kFinished, actions::kForward), 0);
  rig.run_s(4.0);
  EXPECT_EQ(rig.count(actions::kFinished, actions::kForward), 1);
  EXPECT_TRUE(rig.motion.settled());
  EXPECT_EQ(rig.motion.current(), motion::kStand);
}

TEST(Actions, RepeatedCommandsExtendTheWalkWithoutRestarting) {
  Rig rig;
  for (int i = 0; i < 30; ++i) {  // re-commanded every 96 ms for ~2.9 s
    rig.command(actions::kForward);
    rig.run_s(0.096);
  }
  EXPECT_EQ(rig.count(actions::kStarted, actions::kForward), 1);
  EXPECT_EQ(rig.count(actions::kFinished, actions::kForward), 0);
  EXPECT_TRUE(rig.motion.walking());
}

TEST(Actions, SitStaysUntilAnotherActionAndWalkingFromSitStandsFirst) {
  Rig rig;
  rig.command(actions::kSit);
  rig.run_s(4.0);
  EXPECT_EQ(rig.count(actions::kFinished, actions::kSit), 1);
  EXPECT_EQ(rig.motion.last_key_pose(), motion::kPoseSit);
  rig.run_s(5.0);  // "none": the dog stays sitting
  EXPECT_EQ(rig.motion.last_key_pose(), motion::kPoseSit);
  rig.command(actions::kBackward);
  EXPECT_EQ(rig.count(actions::kStarted, actions::kBackward), 1);
  bool stood_on_the_way = false;
  for (int i = 0; i < 500 && !rig.motion.walking(); ++i) {
    rig.run_s(0.008);
    stood_on_the_way = stood_on_the_way || rig.motion.last_key_pose() == motion::kPoseStand;
  }
  EXPECT_TRUE(rig.motion.walking());
  EXPECT_TRUE(stood_on_the_way);
}

TEST(Actions, ADifferentActionPreemptsTheRunningOne) {
  Rig rig;
  rig.command(actions::kForward);
  rig.run_s(0.3);
  rig.command(actions::kSit);
  EXPECT_EQ(rig.count(actions::kPreempted, actions::kForward), 1);
  EXPECT_EQ(rig.count(actions::kStarted, actions::kSit), 1);
  rig.run_s(5.0);
  EXPECT_EQ(rig.count(actions::kFinished, actions::kSit), 1);
  EXPECT_EQ(rig.count(actions::kFinished, actions::kForward), 0);
}

TEST(Actions, StopHaltsAWalk) {
  Rig rig;
  rig.command(actions::kForward);
  rig.run_s(0.5);
  rig.command(actions::kStop);
  rig.run_s(3.0);
  EXPECT_FALSE(rig.motion.walking());
  EXPECT_EQ(rig.count(actions::kFinished, actions::kStop), 1);
}

TEST(Actions, ABlockedBodyRefusesCommandsWithTheReason) {
  Rig rig;
  rig.executor.set_block(actions::kPaused);
  rig.command(actions::kForward);
  ASSERT_FALSE(rig.events.empty());
  EXPECT_EQ(rig.events.back().kind, actions::kRefused);
  EXPECT_EQ(rig.events.back().reason, actions::kPaused);
  rig.run_s(1.0);
  EXPECT_FALSE(rig.motion.walking());
  rig.executor.set_block(actions::kNotBlocked);
  rig.command(actions::kForward);
  EXPECT_EQ(rig.count(actions::kStarted, actions::kForward), 1);
}

TEST(Actions, BlockingHaltsARunningWalk) {
  Rig rig;
  rig.command(actions::kForward);
  rig.run_s(0.5);
  rig.executor.set_block(actions::kEmergencyStop);
  ActionEvent e;
  while (rig.executor.pop_event(&e)) rig.events.push_back(e);
  EXPECT_EQ(rig.count(actions::kPreempted, actions::kForward), 1);
  rig.run_s(3.0);
  EXPECT_FALSE(rig.motion.walking());
}

TEST(Actions, NamesRoundTrip) {
  for (int a = 0; a < actions::kActionCount; ++a) {
    actions::Action parsed;
    ASSERT_TRUE(actions::parse_action(actions::action_name(static_cast<actions::Action>(a)), &parsed));
    EXPECT_EQ(parsed, a);
  }
  actions::Action unused;
  EXPECT_FALSE(actions::parse_action("roll", &unused));
}

// One list of the actions a brain drives, in the task's order, each named and parsed alike.
TEST(Actions, TheBrainsActionsAreForwardSitBackward) {
  ASSERT_EQ(actions::kBrainActionCount, 3);
  const char* const names[] = {"forward", "sit", "backward"};
  for (int i = 0; i < actions::kBrainActionCount; ++i) {
    EXPECT_STREQ(actions::action_name(actions::kBrainActions[i]), names[i]);
    actions::Action parsed = actions::kNone;
    ASSERT_TRUE(actions::parse_action(names[i], &parsed));
    EXPECT_EQ(parsed, actions::kBrainActions[i]);
  }
}

// The experimenter's logic alone, with a recording stand-in for the console's LCM:
// a trial starts only when the brain confirms its install, a refusal or a silent
// brain starts nothing, a finding trial ends on its behaviour only once the dog has
// been seen without it, and a new request ends a running trial as failed.
#include <gtest/gtest.h>

#include <vector>

#include "klopfdog/robot/actions.hpp"
#include "klopfdog/study/experimenter.hpp"

namespace klopfdog {
namespace {

using Clock = study::Experimenter::Clock;

class Recorder final : public study::ExperimenterOutput {
 public:
  void select(const lcmt_brain_select& request) override { requests.push_back(request); }
  void mark(std::int64_t utime, const std::string& note) override { marks.push_back({utime, note}); }
  void say(const std::string& line) override { said.push_back(line); }
  struct Mark {
    std::int64_t utime;
    std::string note;
  };
  std::vector<lcmt_brain_select> requests;
  std::vector<Mark> marks;
  std::vector<std::string> said;
};

lcmt_brain_installed answer_to(const lcmt_brain_select& request, std::int64_t utime, bool accepted = true) {
  lcmt_brain_installed answer{};
  answer.schema_version = lcmt_brain_installed::SCHEMA_VERSION;
  answer.utime = utime;
  answer.request = request.request;
  answer.accepted = accepted;
  answer.reason = accepted ? "" : "no such set in the study-sets file";
  answer.set = accepted ? request.set : "natural";
  answer.phase = request.phase;
  answer.action = request.action;
  answer.config = request.set + ".yaml";
  answer.us = "back";
  return answer;
}

lcmt_sensor_frame frame_at(std::int64_t utime, actions::Action action) {
  lcmt_sensor_frame frame{};
  frame.utime = utime;
  frame.action = static_cast<std::int8_t>(action);
  return frame;
}

class ExperimenterTest : public ::testing::Test {
 protected:
  ExperimenterTest() : experimenter_(4, "9.9.9", out_) { experimenter_.begin(now_); }
  void confirm_last(std::int64_t utime) {
    experimenter_.on_installed(answer_to(out_.requests.back(), utime));
  }

  Recorder out_;
  Clock::time_point now_ = Clock::now();
  study::Experimenter experimenter_;
};

TEST_F(ExperimenterTest, ATrialStartsWhenTheBrainConfirmsAndEndsOnTheBehaviourOnceArmed) {
  ASSERT_EQ(out_.requests.size(), 1u) << "begin installs the natural set";
  EXPECT_EQ(out_.requests[0].set, "natural");
  confirm_last(1'000'000);
  EXPECT_TRUE(out_.marks.empty()) << "installing a set is no trial";

  ASSERT_TRUE(experimenter_.key('s', now_));
  EXPECT_EQ(out_.requests.back().phase, lcmt_brain_select::PHASE_FINDING_US);
  EXPECT_EQ(out_.requests.back().action, "sit");
  EXPECT_TRUE(out_.marks.empty()) << "no start before the brain's answer";
  confirm_last(2'000'000);
  ASSERT_EQ(out_.marks.size(), 1u);
  EXPECT_EQ(out_.marks[0].utime, 2'000'000) << "stamped with the frame the install followed";
  EXPECT_EQ(out_.marks[0].note,
            "event=start;subject=4;phase=finding_us;set=natural;action=sit;us=back;config=natural.yaml;"
            "version=9.9.9");

  experimenter_.on_update(frame_at(2'032'000, actions::kSit));  // still sitting from before: not found yet
  EXPECT_TRUE(experimenter_.trial_running());
  experimenter_.on_update(frame_at(2'064'000, actions::kNone));
  experimenter_.on_update(frame_at(3'200'000, actions::kSit));
  EXPECT_FALSE(experimenter_.trial_running());
  ASSERT_EQ(out_.marks.size(), 2u);
  EXPECT_EQ(out_.marks[1].utime, 3'200'000);
  EXPECT_EQ(out_.marks[1].note, "event=end;success=1");
  EXPECT_EQ(experimenter_.trials_done(), 1);
}

TEST_F(ExperimenterTest, ARefusalAStaleAnswerOrNoFrameYetStartNothing) {
  confirm_last(0);
  experimenter_.key('T', now_);
  experimenter_.on_installed(answer_to(out_.requests.back(), 5'000'000, /*accepted=*/false));
  EXPECT_TRUE(out_.marks.empty());
  EXPECT_NE(out_.said.back().find("refused"), std::string::npos) << out_.said.back();

  experimenter_.key('T', now_);
  auto stale = answer_to(out_.requests.back(), 5'000'000);
  stale.request -= 1;  // the answer to an earlier request
  experimenter_.on_installed(stale);
  EXPECT_TRUE(out_.marks.empty());

  confirm_last(0);  // the brain has handled no frame: there is no body time to stamp
  EXPECT_TRUE(out_.marks.empty());
  EXPECT_NE(out_.said.back().find("no sensor frame"), std::string::npos) << out_.said.back();
}

TEST_F(ExperimenterTest, ASilentBrainIsNamedAfterTheTimeout) {
  experimenter_.tick(now_ + std::chrono::milliseconds(1500));
  EXPECT_TRUE(out_.said.empty());
  experimenter_.tick(now_ + study::Experimenter::kAnswerTimeout);
  ASSERT_FALSE(out_.said.empty());
  EXPECT_NE(out_.said.back().find("no study brain answered request 0"), std::string::npos);
}

TEST_F(ExperimenterTest, ANewRequestEndsARunningTrialAsFailedAndTheExperimenterCanEndOne) {
  confirm_last(1'000'000);
  experimenter_.key('T', now_);
  confirm_last(2'000'000);
  experimenter_.on_update(frame_at(9'000'000, actions::kNone));
  experimenter_.key('U', now_);  // another set while training runs
  ASSERT_EQ(out_.marks.size(), 2u);
  EXPECT_EQ(out_.marks[1].note, "event=end;success=0");
  confirm_last(9'000'000);
  EXPECT_EQ(experimenter_.set(), "unnatural");
  experimenter_.key('F', now_);
  EXPECT_EQ(out_.requests.back().set, "unnatural") << "trials use the confirmed set";
  confirm_last(9'500'000);
  experimenter_.key('x', now_);
  EXPECT_EQ(out_.marks.back().note, "event=end;success=0");
  EXPECT_FALSE(experimenter_.key('q', now_)) << "quitting is the console's, not the experimenter's";
  EXPECT_EQ(experimenter_.trials_done(), 2);
}

}  // namespace
}  // namespace klopfdog

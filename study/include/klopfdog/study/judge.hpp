// The paper's task (section 3), judged from the simulator's ground truth: using
// only the three back buttons, the dog goes forward a little way, sits down there,
// and goes backward to around the start. docs/study.md gives the thresholds.
#pragma once

#include <string>

#include "klopfdog/study/arena.hpp"

namespace klopfdog::study {

struct TaskThresholds {
  double forward_m = 0.30;      // the least distance forward, along the heading at the start
  double sit_hold_s = 2.0;      // the least time sitting, once forward_m is reached
  double back_within_m = 0.15;  // how near the start the dog must come back, after the sit
};

struct Verdict {
  bool success = false;
  std::string reason;             // why it failed, or "ok"
  double forward_m = 0.0;         // the farthest forward progress before the sit
  double sit_s = 0.0;             // the longest sit after going forward
  double closest_return_m = 0.0;  // the closest approach to the start after the sit
  double finished_at_s = 0.0;     // arena time when the last condition was met
};

// Feed every observation of the task from its start; ask for the verdict at any time.
class TaskJudge {
 public:
  explicit TaskJudge(const Observation& start, TaskThresholds thresholds = {});
  void observe(const Observation& now);
  bool done() const { return stage_ == Stage::kDone; }
  bool failed() const { return !failure_.empty(); }
  Verdict verdict() const;
  double forward_progress() const { return progress_; }  // along the start heading, now
  double distance_from_start() const { return distance_; }

 private:
  enum class Stage { kForward, kSit, kBack, kDone };
  TaskThresholds thresholds_;
  Observation start_;
  Stage stage_ = Stage::kForward;
  std::string failure_;
  double progress_ = 0.0, distance_ = 0.0;
  double best_forward_ = 0.0, sit_began_s_ = -1.0, best_sit_s_ = 0.0, closest_ = 1e9, finished_s_ = 0.0;
};

// Which stimuli the task allows: only the three back buttons. Anything else on
// (a US given during the task) is a failure.
bool only_buttons(const hal::Stimuli& stimuli);

}  // namespace klopfdog::study

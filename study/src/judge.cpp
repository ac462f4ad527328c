#include "klopfdog/study/judge.hpp"

#include <cmath>
#include <cstdio>

namespace klopfdog::study {

namespace {

std::string number(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

bool only_buttons(const hal::Stimuli& stimuli) {
  using hal::Stimulus;
  for (auto s : {Stimulus::kBall, Stimulus::kHead, Stimulus::kChest, Stimulus::kChin}) {
    if (stimuli[static_cast<std::size_t>(s)] > 0.0) return false;
  }
  return true;
}

TaskJudge::TaskJudge(const Observation& start, TaskThresholds thresholds)
    : thresholds_(thresholds), start_(start) {}

void TaskJudge::observe(const Observation& now) {
  const double dx = now.x_m - start_.x_m, dy = now.y_m - start_.y_m;
  progress_ = dx * std::cos(start_.heading_rad) + dy * std::sin(start_.heading_rad);
  distance_ = std::hypot(dx, dy);
  if (stage_ == Stage::kDone) closest_ = std::fmin(closest_, distance_);
  if (stage_ == Stage::kDone || failed()) return;
  if (now.fallen) {
    failure_ = "the dog fell over";
    return;
  }
  if (!only_buttons(now.stimuli)) {
    failure_ = "a stimulus other than the back buttons was given during the task";
    return;
  }
  const bool sitting = now.posture == hal::Posture::kSitting;
  switch (stage_) {
    case Stage::kForward:
      best_forward_ = std::fmax(best_forward_, progress_);
      if (best_forward_ >= thresholds_.forward_m) stage_ = Stage::kSit;
      break;
    case Stage::kSit:
      if (!sitting) {
        best_forward_ = std::fmax(best_forward_, progress_);
        sit_began_s_ = -1.0;
        break;
      }
      if (sit_began_s_ < 0.0) sit_began_s_ = now.time_s;
      best_sit_s_ = std::fmax(best_sit_s_, now.time_s - sit_began_s_);
      if (best_sit_s_ >= thresholds_.sit_hold_s) stage_ = Stage::kBack;
      break;
    case Stage::kBack:
      closest_ = std::fmin(closest_, distance_);
      if (closest_ <= thresholds_.back_within_m) {
        stage_ = Stage::kDone;
        finished_s_ = now.time_s;
      }
      break;
    case Stage::kDone: break;
  }
}

Verdict TaskJudge::verdict() const {
  Verdict v;
  v.forward_m = best_forward_;
  v.sit_s = best_sit_s_;
  v.closest_return_m = closest_ > 1e8 ? distance_ : closest_;
  v.finished_at_s = finished_s_;
  v.success = stage_ == Stage::kDone;
  if (v.success) {
    v.reason = "ok";
  } else if (failed()) {
    v.reason = failure_;
  } else if (stage_ == Stage::kForward) {
    v.reason = "never went " + number(thresholds_.forward_m, 2) + " m forward (farthest " +
               number(best_forward_, 2) + " m)";
  } else if (stage_ == Stage::kSit) {
    v.reason = "did not sit for " + number(thresholds_.sit_hold_s, 1) + " s after going forward (longest " +
               number(best_sit_s_, 1) + " s)";
  } else {
    v.reason = "did not come back within " + number(thresholds_.back_within_m, 2) +
               " m of the start (closest " + number(v.closest_return_m, 2) + " m)";
  }
  return v;
}

}  // namespace klopfdog::study

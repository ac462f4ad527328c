// Turns the body's 32 ms sensor updates into brain steps of period_ms each.
//
// A brain step happens on every sensor update whose timestamp crosses a period
// boundary (floor(utime / period) grows). The step sees, for each input, the
// largest value of any update since the previous step, so a touch shorter than a
// period is never lost. Time comes only from the updates' timestamps, never from
// a clock, so a replayed log steps exactly as the live session did.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>

namespace klopfdog::core {

class PeriodSampler {
 public:
  PeriodSampler(int period_ms, int inputs);

  // Feeds one sensor update. Returns true when the brain should step now, with
  // sample() as its input. A timestamp that goes backwards (a body restarted)
  // starts a new timeline: the sampler forgets what it had and steps at once.
  bool feed(std::int64_t utime_us, std::span<const double> stimuli) noexcept;

  std::span<const double> sample() const noexcept {
    return {held_.data(), static_cast<std::size_t>(held_.size())};
  }
  bool restarted() const noexcept { return restarted_; }  // the last feed began a new timeline
  std::int64_t period_us() const noexcept { return period_us_; }

 private:
  std::int64_t period_us_;
  std::int64_t last_period_ = 0;
  std::int64_t last_utime_ = 0;
  bool started_ = false;
  bool restarted_ = false;
  bool fresh_ = true;  // the held values belong to a step already taken
  Eigen::VectorXd held_;
};

}  // namespace klopfdog::core

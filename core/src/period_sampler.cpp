#include "klopfdog/core/period_sampler.hpp"

#include <algorithm>
#include <stdexcept>

namespace klopfdog::core {

PeriodSampler::PeriodSampler(int period_ms, int inputs)
    : period_us_(static_cast<std::int64_t>(period_ms) * 1000), held_(Eigen::VectorXd::Zero(inputs)) {
  if (period_ms < 1) throw std::invalid_argument("period_ms must be >= 1");
}

bool PeriodSampler::feed(std::int64_t utime_us, std::span<const double> stimuli) noexcept {
  restarted_ = started_ && utime_us < last_utime_;
  if (fresh_ || restarted_) held_.setZero();
  fresh_ = false;
  const auto count = std::min<std::size_t>(stimuli.size(), static_cast<std::size_t>(held_.size()));
  for (std::size_t i = 0; i < count; ++i) {
    const double value = stimuli[i];
    if (value > held_(static_cast<Eigen::Index>(i))) held_(static_cast<Eigen::Index>(i)) = value;
  }
  const std::int64_t period =
      utime_us >= 0 ? utime_us / period_us_ : -((-utime_us + period_us_ - 1) / period_us_);
  const bool step = !started_ || restarted_ || period > last_period_;
  started_ = true;
  last_utime_ = utime_us;
  if (step) {
    last_period_ = period;
    fresh_ = true;
  }
  return step;
}

}  // namespace klopfdog::core

#include "klopfdog/bridge/rate_limited_log.hpp"

namespace klopfdog::bridge {

void RateLimitedLog::report(const char* channel, const char* problem) noexcept {
  const auto now = std::chrono::steady_clock::now();
  if (logged_once_ && now - last_ < interval_) {
    ++suppressed_;
    return;
  }
  if (out_) {
    std::fprintf(out_, "%s: dropped a message on %s: %s (%lld more dropped since the last report)\n", who_,
                 channel, problem, suppressed_);
  }
  suppressed_ = 0;
  last_ = now;
  logged_once_ = true;
}

}  // namespace klopfdog::bridge

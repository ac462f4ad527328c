// MCOOP's GetSystemTime on the host: the monotonic clock (CLOCK_MONOTONIC), seconds and
// microseconds, as Aperios gives the time since the robot booted. An object's figures
// (KlopfBody's round trips and "motion t_us=") are on the same clock as a host test's
// std::chrono::steady_clock.
#include <MCOOP.h>
#include <time.h>

extern "C" sError GetSystemTime(SystemTime* sysTime) {
  if (sysTime == nullptr) return sFAIL;
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  sysTime->seconds = static_cast<longword>(now.tv_sec);
  sysTime->useconds = static_cast<longword>(now.tv_nsec / 1000);
  return sSUCCESS;
}

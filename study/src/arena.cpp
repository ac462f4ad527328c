#include "klopfdog/study/arena.hpp"

namespace klopfdog::study {

void Arena::release_hands() {
  for (int t = 0; t < hal::kTouchSensorCount; ++t) release(static_cast<hal::TouchSensor>(t));
  remove_hand();
  hide_ball();
}

void Arena::wait(double seconds) {
  const double until = observation().time_s + seconds;
  while (observation().time_s + 1e-9 < until) advance();
}

}  // namespace klopfdog::study

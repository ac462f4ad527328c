#include "klopfdog/robot/stimuli.hpp"

namespace klopfdog::hal {

namespace {
double as_stimulus(bool on) { return on ? 1.0 : 0.0; }
}  // namespace

bool StimulusDeriver::touch(int index, int raw, const TouchThreshold& threshold) noexcept {
  bool& on = touch_on_[static_cast<std::size_t>(index)];
  on = on ? raw >= threshold.off : raw >= threshold.on;
  return on;
}

// The IR measures slower than it is sampled, so one short reading alone is not a hand.
bool StimulusDeriver::hand_at_chest(const SensorUpdate& update) const noexcept {
  const double below = calibration_.chest_hand_below_m[static_cast<std::size_t>(update.posture)];
  const int last = update.sample_count - 1;
  if (last < 0) return false;
  const int previous = last > 0 ? last - 1 : last;
  return update.samples[static_cast<std::size_t>(last)].chest_distance_m < below &&
         update.samples[static_cast<std::size_t>(previous)].chest_distance_m < below;
}

const Stimuli& StimulusDeriver::derive(const SensorUpdate& update) noexcept {
  const SensorSample& now = update.latest();
  const bool front = touch(1, now.back_front_touch, calibration_.back_front);
  const bool middle = touch(2, now.back_middle_touch, calibration_.back_middle);
  const bool rear = touch(3, now.back_rear_touch, calibration_.back_rear);
  auto set = [this](Stimulus s, bool on) { stimuli_[static_cast<std::size_t>(s)] = as_stimulus(on); };
  set(Stimulus::kBall, update.ball.seen && update.ball.area >= calibration_.ball.min_area);
  set(Stimulus::kHead, touch(0, now.head_touch, calibration_.head));
  set(Stimulus::kBackFront, front);
  set(Stimulus::kBackMiddle, middle);
  set(Stimulus::kBackRear, rear);
  set(Stimulus::kBack, front || middle || rear);
  set(Stimulus::kChest, hand_at_chest(update));
  set(Stimulus::kChin, now.chin);
  return stimuli_;
}

}  // namespace klopfdog::hal

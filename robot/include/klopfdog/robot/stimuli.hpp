// The one place where raw sensor updates become the brain's stimuli, each 0 or 1.
//
//   ball         the detector sees the ball, with at least ball.min_area of the image
//   head         head touch sensor on (raw >= on; off again below off: hysteresis)
//   back_front, back_middle, back_rear   the three back buttons, likewise
//   back         any of the three back buttons
//   chest        a hand at the chest: the chest IR reads closer than the posture's
//                chest.hand_below_m in both of the update's last two samples. The
//                thresholds sit below what the floor or a wall reads in each posture, so
//                sitting, lying or walking up to a wall never fakes it.
//   chin         chin switch closed
//
// Thresholds come from the per-robot calibration file (calibration.hpp).
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "klopfdog/robot/calibration.hpp"
#include "klopfdog/robot/hal.hpp"

namespace klopfdog::hal {

enum class Stimulus : int {
  kBall = 0,
  kHead,
  kBackFront,
  kBackMiddle,
  kBackRear,
  kBack,
  kChest,
  kChin,
  kCount
};
inline constexpr int kStimulusCount = static_cast<int>(Stimulus::kCount);
inline constexpr std::array<std::string_view, kStimulusCount> kStimulusNames{
    "ball", "head", "back_front", "back_middle", "back_rear", "back", "chest", "chin"};

using Stimuli = std::array<double, kStimulusCount>;

class StimulusDeriver {
 public:
  explicit StimulusDeriver(const Calibration& calibration) : calibration_(calibration) {}

  // Derives the stimuli of one sensor update. Keeps the touch sensors' on/off state between
  // updates for the hysteresis; allocates nothing.
  const Stimuli& derive(const SensorUpdate& update) noexcept;
  const Stimuli& stimuli() const noexcept { return stimuli_; }

 private:
  bool touch(int index, int raw, const TouchThreshold& threshold) noexcept;
  bool hand_at_chest(const SensorUpdate& update) const noexcept;

  Calibration calibration_;
  std::array<bool, 4> touch_on_{};  // head, back front, middle, rear
  Stimuli stimuli_{};
};

}  // namespace klopfdog::hal

// Per-robot calibration: touch thresholds, the chest hand distance for each posture
// and the ball's colour. Thresholds differ from robot to robot and room to room, so
// they live in a file (config/calibration/*.yaml); the defaults are the ERS-7's
// published thresholds (docs/hal.md has the sources).
#pragma once

#include <array>
#include <string>

#include "klopfdog/robot/ers7.hpp"
#include "klopfdog/robot/hal.hpp"

namespace klopfdog::hal {

struct TouchThreshold {
  int on;   // raw at or above this turns the sensor on
  int off;  // raw below this turns it off again; off <= on
};

// A box in YCrCb chroma that the ball's pixels fall in, and the smallest blob that is
// a ball: what the ball detector (vision.hpp) looks for, one type for the calibration
// and the detector. The default is the colour channel 0 of Sony's BallTrackingHead7
// sample for the ERS-7 (Cr 150..230, Cb 120..190), in OpenCV's 8-bit YCrCb (128 = no chroma).
struct BallColourRange {
  int cr_min = 150;
  int cr_max = 230;
  int cb_min = 120;
  int cb_max = 190;
  int min_pixels = 12;  // a smaller blob is noise, not a ball (about a 4x4 px disc at 208x160)

  bool operator==(const BallColourRange&) const = default;
};

struct BallCalibration {
  BallColourRange colour;
  double min_area = 0.0;  // the ball stimulus needs at least this fraction of the image
};

inline constexpr int kPostureCount = 5;

struct Calibration {
  std::string robot = "ers7-default";
  TouchThreshold head{ers7::kHeadTouchOn, ers7::kHeadTouchOn};
  TouchThreshold back_front{ers7::kBackFrontTouchOn, ers7::kBackFrontTouchOn};
  TouchThreshold back_middle{ers7::kBackMiddleTouchOn, 10};
  TouchThreshold back_rear{ers7::kBackRearTouchOn, 10};
  // Indexed by Posture: standing, walking, sitting, lying, moving.
  std::array<double, kPostureCount> chest_hand_below_m{0.12, 0.12, 0.12, 0.12, 0.12};
  BallCalibration ball;
};

// The calibration file's reader is tools/calibration/calibration_file.hpp: YAML reading
// is core's (klopfdog_brain_config), and the HAL depends on nothing of core's.

}  // namespace klopfdog::hal

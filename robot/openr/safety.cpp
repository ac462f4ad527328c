#include "safety.hpp"

#include <math.h>

namespace klopfdog {
namespace openr {

namespace {
const double kTooLittleForce = 3.0; /* m/s^2 */
const double kFallenCos = 0.5;      /* 60 degrees from up */
const double kUprightCos = 0.906;   /* 25 degrees from up */
}  // namespace

bool FallDetector::add_sample(double forward, double left, double up) {
  const double magnitude = sqrt(forward * forward + left * left + up * up);
  if (magnitude < kTooLittleForce) return fallen();
  const double cos_tilt = up / magnitude;
  if (cos_tilt < kFallenCos) {
    if (tilted_ < kFallSamples) ++tilted_;
  } else if (!fallen()) {
    tilted_ = 0;
  }
  upright_ = cos_tilt > kUprightCos ? (upright_ < kUprightSamples ? upright_ + 1 : upright_) : 0;
  return fallen();
}

motion::KeyPose nearest_key_pose(const double joints[ers7::kJointCount]) {
  const motion::KeyPose candidates[3] = {motion::kPoseStand, motion::kPoseSit, motion::kPoseLie};
  motion::KeyPose best = motion::kPoseStand;
  double best_distance = 1e30;
  for (int c = 0; c < 3; ++c) {
    const motion::Pose pose = motion::key_pose(candidates[c]);
    double distance = 0.0;
    for (int j = 0; j < ers7::kLegCount * 3; ++j) {
      const double d = joints[j] - pose.joints[j];
      distance += d * d;
    }
    if (distance < best_distance) {
      best_distance = distance;
      best = candidates[c];
    }
  }
  return best;
}

motion::Motion motion_holding(motion::KeyPose pose) {
  switch (pose) {
    case motion::kPoseSit: return motion::kSit;
    case motion::kPoseLie: return motion::kLie;
    default: return motion::kStand;
  }
}

bool ramp_toward(double current[ers7::kJointCount], const double target[ers7::kJointCount], double max_step) {
  bool there = true;
  for (int j = 0; j < ers7::kJointCount; ++j) {
    const double d = target[j] - current[j];
    if (d > max_step) {
      current[j] += max_step;
      there = false;
    } else if (d < -max_step) {
      current[j] -= max_step;
      there = false;
    } else {
      current[j] = target[j];
    }
  }
  return there;
}

PowerLimits default_power_limits() {
  PowerLimits limits;
  limits.battery_low_percent = 20;
  limits.battery_critical_percent = 10;
  limits.over_temperature_c = 60.0;
  return limits;
}

}  // namespace openr
}  // namespace klopfdog

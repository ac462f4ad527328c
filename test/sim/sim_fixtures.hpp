// Helpers shared by the simulated-dog tests: a world driven by the motion module.
#pragma once

#include <cmath>
#include <functional>

#include "klopfdog/robot/motion.hpp"
#include "klopfdog/sim/dog_world.hpp"

namespace klopfdog::sim::testing {

inline JointAngles first_frame(motion::Motion initial) {
  motion::MotionGenerator generator(initial);
  JointAngles targets{};
  generator.next_frame(targets.data());
  return targets;
}

inline DogWorldConfig config_for(motion::Motion initial, std::uint64_t seed = 7) {
  DogWorldConfig config;
  config.seed = seed;
  config.initial_joints = first_frame(initial);
  return config;
}

// A dog and its motion generator, stepped together frame by frame.
struct DrivenDog {
  explicit DrivenDog(motion::Motion initial, DogWorldConfig config) : generator(initial), world(config) {}
  explicit DrivenDog(motion::Motion initial = motion::kStand) : DrivenDog(initial, config_for(initial)) {}

  void frame() {
    JointAngles targets{};
    generator.next_frame(targets.data());
    world.set_joint_targets(targets);
    world.step_frame();
  }
  // Runs for `seconds`, calling `check` after every frame.
  void run(double seconds, const std::function<void(const WorldSample&)>& check = {}) {
    const int frames = static_cast<int>(std::lround(seconds / motion::kFrameSeconds));
    for (int i = 0; i < frames; ++i) {
      frame();
      if (check) check(world.sensors());
    }
  }

  motion::MotionGenerator generator;
  DogWorld world;
};

// Cosine of the angle between the torso's up axis and the world's: 1 upright.
inline double uprightness(const WorldSample& frame) { return frame.torso.rotation[8]; }

// Nose-up pitch of the torso, radians.
inline double pitch(const WorldSample& frame) { return std::asin(frame.torso.rotation[6]); }

// Height of a point on the torso (torso frame) above the floor.
inline double torso_point_height(const WorldSample& frame, double x, double z) {
  const auto& r = frame.torso.rotation;
  return frame.torso.position.z + r[6] * x + r[8] * z;
}

}  // namespace klopfdog::sim::testing

namespace klopfdog::sim::testing {

// A world point in the torso's frame.
inline Vec3 in_torso_frame(const WorldSample& frame, Vec3 world) {
  const auto& r = frame.torso.rotation;
  const Vec3 d{world.x - frame.torso.position.x, world.y - frame.torso.position.y,
               world.z - frame.torso.position.z};
  return {r[0] * d.x + r[3] * d.y + r[6] * d.z, r[1] * d.x + r[4] * d.y + r[7] * d.z,
          r[2] * d.x + r[5] * d.y + r[8] * d.z};
}

}  // namespace klopfdog::sim::testing

// The ODE-simulated ERS-7: a dog of the robot's kinematics and mass on a floor,
// with optional walls, a pink ball and the trainer's hands. It takes joint targets
// every 8 ms frame and reports a plain sensor frame. Model and figures: docs/simulator.md.
//
// Coordinates: world x, y on the floor, z up; body frames x forward, y left, z up.
// Deterministic: the same config (seed included) and the same calls give a
// bit-identical trajectory. No wall clock, no unseeded randomness.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "klopfdog/robot/ers7.hpp"
#include "klopfdog/robot/hal.hpp"
#include "klopfdog/sim/geometry.hpp"

namespace klopfdog::sim {

using JointAngles = std::array<double, ers7::kJointCount>;

// A chest IR distance below this is a hand at the chest. Hand: 0.1 m (the sensor's
// floor); the floor and walls read well above it in every posture (docs/simulator.md).
inline constexpr double kChestHandThresholdM = 0.120;
inline constexpr double kHeadNearIrMinMm = 50.0;
inline constexpr double kHeadNearIrMaxMm = 500.0;
inline constexpr double kHeadFarIrMinMm = 200.0;
inline constexpr double kHeadFarIrMaxMm = 1500.0;
inline constexpr double kBallRadius = 0.04;

// What a distance ray hit. The dog's own body is invisible to its rays.
enum class RayHit { kNothing = 0, kFloor, kWall, kHand, kBall };

struct BodyState {
  Vec3 position;  // torso centre
  Rotation rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 4> quaternion{1, 0, 0, 0};  // w, x, y, z
  Vec3 linear_velocity;
  Vec3 angular_velocity;
};

// The world after an 8 ms frame: what the dog's own sensors read, in the HAL's names and
// units (the one sample type from the sensor to the brain), and the ground truth beside it.
struct WorldSample {
  double time_s = 0.0;
  std::int64_t frame_number = 0;
  // The accelerometer is the specific force in the torso frame: about (0, 0, +9.81) at
  // rest. A touch sensor reads 0 released, about 40..60 pressed.
  hal::SensorSample reading;  // before the first frame: every IR at the end of its range
  std::array<Vec3, ers7::kLegCount> paw_positions{};  // ground truth, world frame: the paw spheres' centres
  RayHit chest_ir_hit = RayHit::kNothing;
  BodyState torso;
  CameraPose camera;  // the nose camera, on the front of the head, looking along the head's forward axis
  Vec3 ball_position;
  bool ball_visible = false;
};

struct DogWorldConfig {
  std::uint64_t seed = 1;
  double physics_step_s = 0.002;  // 1 ms and 2 ms are tested; a frame holds a whole number of steps
  int solver_iterations = 10;
  JointAngles initial_joints{};  // the pose the dog is placed in, e.g. a MotionGenerator's first frame
};

// A wall or any static box the tests place.
struct WallBox {
  Vec3 centre;
  Vec3 half_extents{0.5, 0.05, 0.25};
  double yaw_rad = 0.0;
};

// A box-shaped part of the dog or the room as the camera sees it.
struct ShapeBox {
  Vec3 centre;
  Vec3 half_extents;
  Rotation rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

class DogWorld;

// The hands of the person training the dog.
class Trainer {
 public:
  void press(hal::TouchSensor sensor);
  void release(hal::TouchSensor sensor);
  void release_all();
  // A hand held just in front of the chest, following the dog, seen only by the chest IR.
  void hold_hand_at_chest();
  void remove_hand();
  // Shows the ball `ahead_m` in front of the torso along its heading, `left_m` to the
  // side, its centre `height_m` above the floor; the trainer holds it there.
  void show_ball_in_front(double ahead_m, double left_m = 0.0, double height_m = kBallRadius);
  void show_ball_at(Vec3 world_position);
  void move_ball(Vec3 world_position);  // shows it too
  void hide_ball();                     // the ball is removed from the world

 private:
  friend class DogWorld;
  explicit Trainer(DogWorld& world) : world_(&world) {}
  DogWorld* world_;
};

class DogWorld {
 public:
  // Builds the dog in config.initial_joints, lets it settle onto the floor (before
  // time 0), and reads the first sensor frame.
  explicit DogWorld(const DogWorldConfig& config);
  ~DogWorld();
  DogWorld(const DogWorld&) = delete;
  DogWorld& operator=(const DogWorld&) = delete;

  // Targets for the next frame (radians, ers7::Joint order); the servos ramp to
  // them over the frame.
  void set_joint_targets(const JointAngles& targets);
  void set_joint_targets(const double targets[ers7::kJointCount]);
  // A limp joint's motor has no force (a servo whose gain is disabled): the joint
  // swings freely within its stops. Off again, the servo drives it to its target.
  void set_joint_limp(int joint, bool limp);
  bool joint_limp(int joint) const;
  // Advances one 8 ms frame (several physics steps) and refreshes sensors(). A dog at
  // rest (its targets held and its pose unchanged for 0.2 s) is not integrated until
  // new targets, a limp joint or a wall could move it: time goes on, it stays put.
  void step_frame();
  bool at_rest() const;
  std::int64_t resting_frames() const;  // frames spent at rest since construction

  const WorldSample& sensors() const;
  double time_s() const;
  Trainer& trainer() { return trainer_; }

  // Returns the wall's index among the room's boxes.
  std::size_t add_wall(const WallBox& wall);
  std::size_t wall_count() const;
  ShapeBox wall(std::size_t index) const;
  // The dog's torso and head as boxes, for a third-person view.
  ShapeBox torso_box() const;
  ShapeBox head_box() const;

  double physics_step_s() const;
  double total_mass_kg() const;

 private:
  friend class Trainer;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Trainer trainer_;
};

}  // namespace klopfdog::sim

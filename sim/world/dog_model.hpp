// The dog's bodies, joints and geoms in ODE: built once, never reallocated.
// Internal to klopfdog_sim_world.
#pragma once

#include <ode/ode.h>

#include <array>
#include <vector>

#include "klopfdog/robot/ers7.hpp"
#include "klopfdog/sim/dog_world.hpp"

namespace klopfdog::sim::detail {

enum class GeomRole { kFloor, kWall, kDogPart, kPaw };

// Attached to every colliding geom with dGeomSetData, so the contact callback knows
// what touched what.
struct GeomTag {
  GeomRole role = GeomRole::kDogPart;
  int paw = -1;
};

struct ServoSpec {
  double max_torque_nm;
  double max_speed_rad_s;
};

inline constexpr Vec3 add(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

// Where things sit on the body (torso frame), shared by the builder and the sensors.
inline constexpr Vec3 kTorsoHalfExtents{0.1, 0.05, 0.04};
inline constexpr double kShoulderBelowCentre = 0.01;
inline constexpr double kPawRadius = 0.012;
inline constexpr Vec3 kHeadHalfExtents{0.06, 0.04, 0.035};
inline constexpr Vec3 kNoseInHead{0.06, 0.0, -0.015};  // camera and head IR, head-body frame
inline constexpr Vec3 kChestIrInTorso{0.095, 0.0, 0.0};
inline constexpr double kChestIrDownDeg = 12.0;  // below the torso's forward axis

// Where a servo's angle lives: a hinge, one axis of a universal joint (two servo axes
// meeting in a point), or kept by the model. The tail's two joints and the mouth are
// kinematic: like the ears they are light and touch nothing, yet a body each on a hinge
// cost a sixth of the solver's rows. Their servos turn the kept angle at the servo's speed,
// and the torso and the head carry their masses (docs/simulator.md#physics-model).
enum class ServoAxis { kHinge, kUniversalFirst, kUniversalSecond, kKinematic };

struct DogModel {
  dBodyID torso = nullptr;
  dBodyID head = nullptr;
  // Where the torso's and the head's boxes have their centres, in their bodies' frames
  // (the bodies' origins are their mass centres, the carried parts included).
  Vec3 torso_centre_in_body{};
  Vec3 head_centre_in_body{};
  std::vector<dBodyID> bodies;                            // every body, torso first
  std::array<dJointID, ers7::kJointCount> joints{};       // null for a kinematic joint
  std::array<ServoAxis, ers7::kJointCount> servo_axes{};  // kKinematic where joints[] is null
  std::array<double, ers7::kJointCount> kinematic_rad{};  // a kinematic joint's angle
  std::array<ServoSpec, ers7::kJointCount> servos{};
  std::array<dGeomID, ers7::kLegCount> paws{};
  dGeomID torso_geom = nullptr;
  dGeomID head_geom = nullptr;
  std::vector<dGeomID> geoms;  // every dog geom
  GeomTag part_tag{GeomRole::kDogPart, -1};
  std::array<GeomTag, ers7::kLegCount> paw_tags{};
};

// Builds the dog in its zero pose (legs straight down, neck upright, tail straight
// back), torso centre at `torso_centre`, its geoms in `space`.
void build_dog(DogModel& dog, dWorldID world, dSpaceID space, Vec3 torso_centre);

// A servo's angle, and one of its joint's parameters (dParamVel, dParamFMax, dParamLoStop,
// dParamHiStop) for that servo's axis; a kinematic joint has none.
double servo_angle(const DogModel& dog, int joint);
void set_servo(const DogModel& dog, int joint, int parameter, double value);

// Sets each servo's stops to the ERS-7 joint limits (done once the dog is in a pose
// inside them).
void set_joint_stops(const DogModel& dog);

}  // namespace klopfdog::sim::detail

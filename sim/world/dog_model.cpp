// Builds the simulated ERS-7: torso, head on a three-joint neck, a two-joint tail, a
// jaw, and four legs of rotor, elevator and knee. Masses follow Webots' ERS-7 model
// where it has them, the rest shares out the ERS-7's 1.65 kg (docs/simulator.md).
#include "dog_model.hpp"

#include <cmath>

namespace klopfdog::sim::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTorsoMass = 0.55;
constexpr double kHipMass = 0.05;
constexpr double kUpperLegMass = 0.073;
constexpr double kLowerLegMass = 0.073;
constexpr double kNeckMass = 0.05;
constexpr double kNeckPanMass = 0.03;
constexpr double kHeadMass = 0.17;
constexpr double kJawMass = 0.02;
constexpr double kTailBaseMass = 0.02;
constexpr double kTailMass = 0.03;

constexpr ServoSpec kLegServo{5.45, 10.0};  // Webots' knee torque, for every leg joint
constexpr ServoSpec kHeadServo{2.0, 6.0};
constexpr ServoSpec kSmallServo{0.5, 6.0};

Vec3 add(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

dBodyID new_body(DogModel& dog, dWorldID world, Vec3 position, const dMass& mass) {
  dBodyID body = dBodyCreate(world);
  dBodySetPosition(body, position.x, position.y, position.z);
  dBodySetMass(body, &mass);
  dog.bodies.push_back(body);
  return body;
}

dBodyID box_body(DogModel& dog, dWorldID world, Vec3 position, Vec3 half, double kg) {
  dMass mass;
  dMassSetBoxTotal(&mass, kg, 2 * half.x, 2 * half.y, 2 * half.z);
  return new_body(dog, world, position, mass);
}

dBodyID sphere_body(DogModel& dog, dWorldID world, Vec3 position, double radius, double kg) {
  dMass mass;
  dMassSetSphereTotal(&mass, kg, radius);
  return new_body(dog, world, position, mass);
}

// A capsule along the world z axis (legs in the zero pose hang straight down).
dBodyID capsule_body(DogModel& dog, dWorldID world, Vec3 position, double radius, double length, double kg) {
  dMass mass;
  dMassSetCapsuleTotal(&mass, kg, 3, radius, length);
  return new_body(dog, world, position, mass);
}

dGeomID attach_geom(DogModel& dog, dGeomID geom, dBodyID body, Vec3 offset, GeomTag* tag) {
  dGeomSetBody(geom, body);
  if (offset.x != 0.0 || offset.y != 0.0 || offset.z != 0.0)
    dGeomSetOffsetPosition(geom, offset.x, offset.y, offset.z);
  dGeomSetData(geom, tag);
  dog.geoms.push_back(geom);
  return geom;
}

// ODE's hinge angle grows as body 1 turns positively about the axis relative to body 2,
// so the child goes first: a positive angle turns the child positively about `axis`.
void hinge(DogModel& dog, dWorldID world, int joint, dBodyID child, dBodyID parent, Vec3 anchor, Vec3 axis,
           ServoSpec servo) {
  dJointID j = dJointCreateHinge(world, nullptr);
  dJointAttach(j, child, parent);
  dJointSetHingeAnchor(j, anchor.x, anchor.y, anchor.z);
  dJointSetHingeAxis(j, axis.x, axis.y, axis.z);
  dJointSetHingeParam(j, dParamFMax, servo.max_torque_nm);
  dJointSetHingeParam(j, dParamVel, 0.0);
  dog.joints[joint] = j;
  dog.servos[joint] = servo;
}

void build_leg(DogModel& dog, dWorldID world, dSpaceID space, Vec3 torso_centre, int leg) {
  const bool front = leg < ers7::kLeftBack;
  const bool left = leg == ers7::kLeftFront || leg == ers7::kLeftBack;
  const double outward = front ? 1.0 : -1.0;  // rotor and knee: positive swings the paw outward
  const double side = left ? 1.0 : -1.0;
  const double lower_length = front ? ers7::kLowerLegFront : ers7::kLowerLegRear;
  const Vec3 shoulder = add(
      torso_centre, {outward * ers7::kShoulderForward, side * ers7::kShoulderLateral, -kShoulderBelowCentre});
  const Vec3 knee = add(shoulder, {0, 0, -ers7::kUpperLeg});
  // Turning +y moves a hanging paw backward, so "outward" is -y for front legs.
  const Vec3 pitch_axis{0, -outward, 0};

  dBodyID hip = sphere_body(dog, world, shoulder, 0.015, kHipMass);
  dBodyID upper = capsule_body(dog, world, add(shoulder, {0, 0, -ers7::kUpperLeg / 2}), 0.011,
                               ers7::kUpperLeg, kUpperLegMass);
  dBodyID lower =
      capsule_body(dog, world, add(knee, {0, 0, -lower_length / 2}), 0.01, lower_length, kLowerLegMass);
  dog.leg_bodies[3 * leg] = hip;
  dog.leg_bodies[3 * leg + 1] = upper;
  dog.leg_bodies[3 * leg + 2] = lower;

  hinge(dog, world, ers7::leg_joint(leg, 0), hip, dog.torso, shoulder, pitch_axis, kLegServo);
  hinge(dog, world, ers7::leg_joint(leg, 1), upper, hip, shoulder, {side, 0, 0},
        kLegServo);  // +x lifts a left paw out
  hinge(dog, world, ers7::leg_joint(leg, 2), lower, upper, knee, pitch_axis, kLegServo);

  attach_geom(dog, dCreateCapsule(space, 0.011, ers7::kUpperLeg - 0.022), upper, {}, &dog.part_tag);
  // The shin's capsule stops short of the paw, so only the paw sphere meets the floor in stride.
  attach_geom(dog, dCreateCapsule(space, 0.009, lower_length / 2), lower, {0, 0, lower_length / 4},
              &dog.part_tag);
  dog.paw_tags[leg] = {GeomRole::kPaw, leg};
  dog.paws[leg] = attach_geom(dog, dCreateSphere(space, kPawRadius), lower, {0, 0, -lower_length / 2},
                              &dog.paw_tags[leg]);
}

void build_head(DogModel& dog, dWorldID world, dSpaceID space, Vec3 torso_centre) {
  const Vec3 neck_base = add(torso_centre, {0.1, 0, 0.03});
  const Vec3 head_joint = add(neck_base, {0.02, 0, 0.06});  // the ERS-7's neck leans forward
  dBodyID neck = capsule_body(dog, world, add(neck_base, {0.01, 0, 0.03}), 0.015, 0.05, kNeckMass);
  dBodyID pan = sphere_body(dog, world, head_joint, 0.015, kNeckPanMass);
  dog.head = box_body(dog, world, add(head_joint, {0.05, 0, 0.015}), kHeadHalfExtents, kHeadMass);
  dBodyID jaw = box_body(dog, world, add(head_joint, {0.05, 0, -0.035}), {0.03, 0.02, 0.0075}, kJawMass);

  // Negative tilt leans forward, positive nod lifts the nose, negative mouth opens the jaw.
  hinge(dog, world, ers7::kNeckTilt, neck, dog.torso, neck_base, {0, -1, 0}, kHeadServo);
  hinge(dog, world, ers7::kNeckPan, pan, neck, head_joint, {0, 0, 1}, kHeadServo);
  hinge(dog, world, ers7::kNeckNod, dog.head, pan, head_joint, {0, -1, 0}, kHeadServo);
  hinge(dog, world, ers7::kMouth, jaw, dog.head, add(head_joint, {0.01, 0, -0.025}), {0, -1, 0}, kSmallServo);

  dog.head_geom = attach_geom(
      dog, dCreateBox(space, 2 * kHeadHalfExtents.x, 2 * kHeadHalfExtents.y, 2 * kHeadHalfExtents.z),
      dog.head, {}, &dog.part_tag);
}

void build_tail(DogModel& dog, dWorldID world, Vec3 torso_centre) {
  const Vec3 tail_root = add(torso_centre, {-0.1, 0, 0.03});
  dBodyID base = sphere_body(dog, world, tail_root, 0.01, kTailBaseMass);
  dBodyID tail = box_body(dog, world, add(tail_root, {-0.035, 0, 0}), {0.035, 0.008, 0.008}, kTailMass);
  hinge(dog, world, ers7::kTailTilt, base, dog.torso, tail_root, {0, 1, 0},
        kSmallServo);                                                                 // positive lifts it
  hinge(dog, world, ers7::kTailPan, tail, base, tail_root, {0, 0, -1}, kSmallServo);  // positive swings left
}

}  // namespace

void build_dog(DogModel& dog, dWorldID world, dSpaceID space, Vec3 torso_centre) {
  dog.bodies.reserve(24);
  dog.geoms.reserve(16);
  dog.torso = box_body(dog, world, torso_centre, kTorsoHalfExtents, kTorsoMass);
  dog.torso_geom = attach_geom(
      dog, dCreateBox(space, 2 * kTorsoHalfExtents.x, 2 * kTorsoHalfExtents.y, 2 * kTorsoHalfExtents.z),
      dog.torso, {}, &dog.part_tag);
  for (int leg = 0; leg < ers7::kLegCount; ++leg) build_leg(dog, world, space, torso_centre, leg);
  build_head(dog, world, space, torso_centre);
  build_tail(dog, world, torso_centre);
}

void set_joint_stops(const DogModel& dog) {
  for (int j = 0; j < ers7::kJointCount; ++j) {
    const double margin = 0.02;  // the motion module stays inside; the stops only catch a fall
    dJointSetHingeParam(dog.joints[j], dParamLoStop, ers7::kJointLimits[j].min_deg * kPi / 180.0 - margin);
    dJointSetHingeParam(dog.joints[j], dParamHiStop, ers7::kJointLimits[j].max_deg * kPi / 180.0 + margin);
  }
}

}  // namespace klopfdog::sim::detail

// Builds the simulated ERS-7: torso, head on a three-joint neck, and four legs of rotor,
// elevator and knee; the neck's pan and nod and a hind leg's rotor and elevator are one
// universal joint each, the tail's two joints and the mouth are kinematic (dog_model.hpp).
// Masses follow Webots' ERS-7 model where it has them, the rest shares out the ERS-7's
// 1.65 kg (docs/simulator.md).
#include "dog_model.hpp"

#include <cmath>
#include <initializer_list>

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

dBodyID new_body(DogModel& dog, dWorldID world, Vec3 position, const dMass& mass) {
  dBodyID body = dBodyCreate(world);
  dBodySetPosition(body, position.x, position.y, position.z);
  dBodySetMass(body, &mass);
  dog.bodies.push_back(body);
  return body;
}

// A light part with no body of its own: its mass, and where it sits from its carrier's
// centre. A kinematic joint's part, or the small link between two servo axes that meet
// in one point (the link's centre is that point, so it moves with either side).
struct CarriedPart {
  double kg;
  Vec3 at;
};

// A body of `mass` whose shape is centred at `shape_centre`, carrying `parts`. ODE wants
// the mass centre at the body's origin, so the body sits there and `shape_in_body` says
// where the shape's centre is in the body's frame (its geom's offset).
dBodyID carrier_body(DogModel& dog, dWorldID world, Vec3 shape_centre, dMass mass,
                     std::initializer_list<CarriedPart> parts, Vec3* shape_in_body) {
  for (const CarriedPart& part : parts) {
    dMass carried;
    dMassSetSphereTotal(&carried, part.kg, 0.01);
    dMassTranslate(&carried, part.at.x, part.at.y, part.at.z);
    dMassAdd(&mass, &carried);
  }
  const Vec3 mass_centre{mass.c[0], mass.c[1], mass.c[2]};
  dMassTranslate(&mass, -mass_centre.x, -mass_centre.y, -mass_centre.z);
  *shape_in_body = {-mass_centre.x, -mass_centre.y, -mass_centre.z};
  return new_body(dog, world, add(shape_centre, mass_centre), mass);
}

dMass box_mass(Vec3 half, double kg) {
  dMass mass;
  dMassSetBoxTotal(&mass, kg, 2 * half.x, 2 * half.y, 2 * half.z);
  return mass;
}

// A hind leg's rotor and elevator are one universal joint (see build_leg).
bool hip_is_universal(int leg) { return leg >= ers7::kLeftBack; }

Vec3 shoulder_in_torso(int leg) {
  const bool front = leg < ers7::kLeftBack;
  const bool left = leg == ers7::kLeftFront || leg == ers7::kLeftBack;
  return {(front ? 1.0 : -1.0) * ers7::kShoulderForward, (left ? 1.0 : -1.0) * ers7::kShoulderLateral,
          -kShoulderBelowCentre};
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
  dog.servo_axes[joint] = ServoAxis::kHinge;
}

// Two servo axes that meet in one point (a leg's rotor and elevator, the neck's pan and
// nod) as one ODE universal joint instead of two hinges and the small link between them:
// the same motion with one body and six solver rows fewer. `first_axis` is fixed in the
// parent and `second_axis` in the child, as the two hinges' axes were; the child goes
// first, so both angles grow as the hinges' did.
void universal(DogModel& dog, dWorldID world, int first_joint, int second_joint, dBodyID child,
               dBodyID parent, Vec3 anchor, Vec3 first_axis, Vec3 second_axis, ServoSpec servo) {
  dJointID j = dJointCreateUniversal(world, nullptr);
  dJointAttach(j, child, parent);
  dJointSetUniversalAnchor(j, anchor.x, anchor.y, anchor.z);
  // Axis 2 first: ODE checks each axis against the other's default (x, then y), and the
  // neck's nod axis is y.
  dJointSetUniversalAxis2(j, first_axis.x, first_axis.y, first_axis.z);
  dJointSetUniversalAxis1(j, second_axis.x, second_axis.y, second_axis.z);
  for (int joint : {first_joint, second_joint}) {
    dog.joints[joint] = j;
    dog.servos[joint] = servo;
  }
  dog.servo_axes[second_joint] = ServoAxis::kUniversalFirst;
  dog.servo_axes[first_joint] = ServoAxis::kUniversalSecond;
  for (int joint : {first_joint, second_joint}) {
    set_servo(dog, joint, dParamFMax, servo.max_torque_nm);
    set_servo(dog, joint, dParamVel, 0.0);
  }
}

void build_leg(DogModel& dog, dWorldID world, dSpaceID space, Vec3 torso_centre, int leg) {
  const bool front = leg < ers7::kLeftBack;
  const bool left = leg == ers7::kLeftFront || leg == ers7::kLeftBack;
  const double outward = front ? 1.0 : -1.0;  // rotor and knee: positive swings the paw outward
  const double side = left ? 1.0 : -1.0;
  const double lower_length = front ? ers7::kLowerLegFront : ers7::kLowerLegRear;
  const Vec3 shoulder = add(torso_centre, shoulder_in_torso(leg));
  const Vec3 knee = add(shoulder, {0, 0, -ers7::kUpperLeg});
  // Turning +y moves a hanging paw backward, so "outward" is -y for front legs.
  const Vec3 pitch_axis{0, -outward, 0};

  dBodyID upper = capsule_body(dog, world, add(shoulder, {0, 0, -ers7::kUpperLeg / 2}), 0.011,
                               ers7::kUpperLeg, kUpperLegMass);
  dBodyID lower =
      capsule_body(dog, world, add(knee, {0, 0, -lower_length / 2}), 0.01, lower_length, kLowerLegMass);

  // The rotor turns about the pitch axis, the elevator (+x lifts a left paw out) about the
  // leg's forward axis; they meet at the shoulder. A hind leg's are one universal joint,
  // the torso carrying its hip link; a front leg keeps two hinges and the link between
  // them (docs/simulator.md#physics-model says why).
  if (hip_is_universal(leg)) {
    universal(dog, world, ers7::leg_joint(leg, 0), ers7::leg_joint(leg, 1), upper, dog.torso, shoulder,
              pitch_axis, {side, 0, 0}, kLegServo);
  } else {
    dBodyID hip = sphere_body(dog, world, shoulder, 0.015, kHipMass);
    hinge(dog, world, ers7::leg_joint(leg, 0), hip, dog.torso, shoulder, pitch_axis, kLegServo);
    hinge(dog, world, ers7::leg_joint(leg, 1), upper, hip, shoulder, {side, 0, 0}, kLegServo);
  }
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
  // The head carries the jaw (the mouth is kinematic), 50 mm below its centre, and the pan
  // link at the neck's head joint, where pan and nod meet.
  const Vec3 head_centre = add(head_joint, {0.05, 0, 0.015});
  dog.head =
      carrier_body(dog, world, head_centre, box_mass(kHeadHalfExtents, kHeadMass),
                   {{kJawMass, {0, 0, -0.05}}, {kNeckPanMass, {-0.05, 0, -0.015}}}, &dog.head_centre_in_body);

  // Negative tilt leans forward, positive nod lifts the nose, negative mouth opens the jaw.
  hinge(dog, world, ers7::kNeckTilt, neck, dog.torso, neck_base, {0, -1, 0}, kHeadServo);
  universal(dog, world, ers7::kNeckPan, ers7::kNeckNod, dog.head, neck, head_joint, {0, 0, 1}, {0, -1, 0},
            kHeadServo);
  dog.servos[ers7::kMouth] = kSmallServo;

  dog.head_geom = attach_geom(
      dog, dCreateBox(space, 2 * kHeadHalfExtents.x, 2 * kHeadHalfExtents.y, 2 * kHeadHalfExtents.z),
      dog.head, dog.head_centre_in_body, &dog.part_tag);
}

}  // namespace

void build_dog(DogModel& dog, dWorldID world, dSpaceID space, Vec3 torso_centre) {
  dog.bodies.reserve(16);                      // 13: torso, neck, head, three a front leg, two a hind leg
  dog.servo_axes.fill(ServoAxis::kKinematic);  // the mouth and the tail stay so
  dog.geoms.reserve(16);
  // The torso carries the tail (kinematic: its root 100 mm behind the centre and 30 mm up,
  // its 70 mm stick beyond) and the hind legs' hip links at their shoulders.
  dog.torso = carrier_body(dog, world, torso_centre, box_mass(kTorsoHalfExtents, kTorsoMass),
                           {{kTailBaseMass, {-0.1, 0, 0.03}},
                            {kTailMass, {-0.135, 0, 0.03}},
                            {kHipMass, shoulder_in_torso(ers7::kLeftBack)},
                            {kHipMass, shoulder_in_torso(ers7::kRightBack)}},
                           &dog.torso_centre_in_body);
  dog.torso_geom = attach_geom(
      dog, dCreateBox(space, 2 * kTorsoHalfExtents.x, 2 * kTorsoHalfExtents.y, 2 * kTorsoHalfExtents.z),
      dog.torso, dog.torso_centre_in_body, &dog.part_tag);
  for (int leg = 0; leg < ers7::kLegCount; ++leg) build_leg(dog, world, space, torso_centre, leg);
  build_head(dog, world, space, torso_centre);
  dog.servos[ers7::kTailTilt] = kSmallServo;
  dog.servos[ers7::kTailPan] = kSmallServo;
}

double servo_angle(const DogModel& dog, int joint) {
  const dJointID j = dog.joints[joint];
  switch (dog.servo_axes[joint]) {
    case ServoAxis::kHinge: return dJointGetHingeAngle(j);
    case ServoAxis::kUniversalFirst: return dJointGetUniversalAngle1(j);
    case ServoAxis::kUniversalSecond: return dJointGetUniversalAngle2(j);
    case ServoAxis::kKinematic: break;
  }
  return dog.kinematic_rad[joint];
}

void set_servo(const DogModel& dog, int joint, int parameter, double value) {
  const dJointID j = dog.joints[joint];
  switch (dog.servo_axes[joint]) {
    case ServoAxis::kHinge: return dJointSetHingeParam(j, parameter, value);
    case ServoAxis::kUniversalFirst: return dJointSetUniversalParam(j, parameter, value);
    case ServoAxis::kUniversalSecond: return dJointSetUniversalParam(j, parameter + dParamGroup, value);
    case ServoAxis::kKinematic: return;
  }
}

void set_joint_stops(const DogModel& dog) {
  for (int j = 0; j < ers7::kJointCount; ++j) {
    const double margin = 0.02;  // the motion module stays inside; the stops only catch a fall
    set_servo(dog, j, dParamLoStop, ers7::kJointLimits[j].min_deg * kPi / 180.0 - margin);
    set_servo(dog, j, dParamHiStop, ers7::kJointLimits[j].max_deg * kPi / 180.0 + margin);
  }
}

}  // namespace klopfdog::sim::detail

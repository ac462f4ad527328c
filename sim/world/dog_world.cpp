// Stepping, servos, contacts, sensors and the trainer's hands of the simulated ERS-7.
#include "klopfdog/sim/dog_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dog_model.hpp"

namespace klopfdog::sim {

namespace {

using detail::DogModel;
using detail::GeomRole;
using detail::GeomTag;

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;
constexpr double kFrameS = ers7::kFrameMs / 1000.0;
constexpr double kServoGainPerS = 50.0;  // velocity command per radian of error
// Contacts as a stiff, well-damped spring, independent of the step: 50 kN/m, 500 N s/m.
constexpr double kContactStiffness = 5.0e4;
constexpr double kContactDamping = 500.0;
constexpr double kPawFriction = 1.5;
constexpr double kBodyFriction = 0.5;
constexpr int kMaxContactsPerPair = 4;
constexpr double kPlacementHeight = 1.0;  // the dog is posed in the air, then set down
constexpr double kPoseInAirS = 0.6;
constexpr double kSettleOnFloorS = 0.5;
// A dog whose targets have not changed for a whole window, no joint limp, and whose
// torso and joints stayed within these bounds of where they were at the window's
// start, is at rest: it is no longer integrated (docs/simulator.md#rest). The joint
// bound is above the solver's own chatter of a standing dog's servos (up to 15 mrad in
// a leg, 85 mrad in the neck from one frame to the next); the torso, which carries
// the weight, then keeps within about 0.1 mm and 2 mrad.
constexpr int kRestWindowFrames = 12;             // 0.1 s
constexpr double kRestJointToleranceRad = 0.12;   // 7 degrees
constexpr double kRestTorsoToleranceM = 0.0005;   // 0.5 mm
constexpr double kRestTorsoToleranceRot = 0.003;  // about 0.17 degrees, per rotation entry

void init_ode_once() {
  static const bool initialised = [] {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    return true;
  }();
  (void)initialised;
}

Vec3 to_vec(const dReal* v) { return {v[0], v[1], v[2]}; }

Rotation to_rotation(const dReal* r) {  // ODE's 3x4 padded matrix -> row-major 3x3
  return {r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10]};
}

// Point in a body's frame -> world.
Vec3 body_point(dBodyID body, Vec3 local) {
  dVector3 out;
  dBodyGetRelPointPos(body, local.x, local.y, local.z, out);
  return to_vec(out);
}

Vec3 body_vector(dBodyID body, Vec3 local) {
  dVector3 out;
  dBodyVectorToWorld(body, local.x, local.y, local.z, out);
  return to_vec(out);
}

// splitmix64: a tiny, portable, seeded generator for sensor noise.
std::uint64_t next_random(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// What an IR sensor with the range [low_mm, high_mm] reads for a hit `metres` away, in metres.
double ir_distance_m(double metres, double low_mm, double high_mm) {
  return std::clamp(metres * 1000.0, low_mm, high_mm) / 1000.0;
}

}  // namespace

struct DogWorld::Impl {
  explicit Impl(const DogWorldConfig& config);
  ~Impl();

  void step_physics();
  void drive_servos();
  void collide();
  void collide_pair(dGeomID a, dGeomID b);
  void pose_in_air();
  void set_down_on_floor();
  void rotate_and_lift(double nose_up_pitch);
  void refresh_sensors();
  void note_motion();
  void watch_for_rest();
  void come_to_rest();
  void place_hand();
  double cast(Vec3 origin, Vec3 direction, double max_length, RayHit* hit);
  int touch_value(bool pressed);

  DogWorldConfig config;
  int steps_per_frame = 4;
  dWorldID world = nullptr;
  dSpaceID dog_space = nullptr;
  dSpaceID room_space = nullptr;
  dJointGroupID contacts = nullptr;
  dGeomID floor = nullptr;
  dGeomID hand = nullptr;
  dGeomID ball = nullptr;
  dGeomID ray = nullptr;
  DogModel dog;
  std::vector<dGeomID> walls;
  std::vector<WallBox> wall_specs;
  GeomTag floor_tag{GeomRole::kFloor, -1};
  GeomTag wall_tag{GeomRole::kWall, -1};

  JointAngles target{};
  JointAngles previous_target{};
  std::array<bool, ers7::kJointCount> limp{};  // torque-free: no motor force at all
  int limp_count = 0;
  int step_in_frame = 0;
  bool contacts_enabled = true;
  std::array<bool, ers7::kLegCount> paw_touching{};
  double contact_erp = 0.2;
  double contact_cfm = 1e-4;

  bool hand_at_chest = false;
  bool ball_shown = false;
  Vec3 ball_position{0, 0, -100};
  std::array<bool, hal::kTouchSensorCount> pressed{};

  std::uint64_t noise_state = 0;
  unsigned long solver_seed = 0;
  double time = 0.0;
  std::int64_t frame_number = 0;
  Vec3 velocity_at_frame_start;
  WorldSample frame;

  // Rest: the window's reference pose and how long the dog has kept to it.
  bool at_rest = false;
  int quiet_frames = 0;
  JointAngles window_joints{};
  BodyState window_torso;
  std::int64_t resting_frames = 0;
};

DogWorld::Impl::Impl(const DogWorldConfig& cfg) : config(cfg) {
  init_ode_once();
  const double steps = kFrameS / config.physics_step_s;
  steps_per_frame = static_cast<int>(std::lround(steps));
  if (steps_per_frame < 1 || std::fabs(steps - steps_per_frame) > 1e-9)
    throw std::invalid_argument("DogWorld: the physics step must divide the 8 ms frame");
  noise_state = config.seed;
  solver_seed = static_cast<unsigned long>(next_random(noise_state));

  world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, -kGravity);
  dWorldSetQuickStepNumIterations(world, config.solver_iterations);
  dWorldSetERP(world, 0.2);
  dWorldSetCFM(world, 1e-6);
  dWorldSetContactSurfaceLayer(world, 0.0005);
  dWorldSetAutoDisableFlag(world, 0);
  const double h = config.physics_step_s;  // spring-damper -> ERP/CFM for this step
  contact_erp = h * kContactStiffness / (h * kContactStiffness + kContactDamping);
  contact_cfm = 1.0 / (h * kContactStiffness + kContactDamping);

  dog_space = dSimpleSpaceCreate(nullptr);
  room_space = dSimpleSpaceCreate(nullptr);
  contacts = dJointGroupCreate(0);
  floor = dCreatePlane(room_space, 0, 0, 1, 0);
  dGeomSetData(floor, &floor_tag);
  hand = dCreateBox(nullptr, 0.02, 0.1, 0.08);
  ball = dCreateSphere(nullptr, kBallRadius);
  ray = dCreateRay(nullptr, 1.0);
  walls.reserve(16);
  wall_specs.reserve(16);

  detail::build_dog(dog, world, dog_space, {0, 0, kPlacementHeight});
  target = config.initial_joints;
  previous_target = target;
  pose_in_air();
  set_down_on_floor();
  time = 0.0;
  frame_number = 0;
  velocity_at_frame_start = to_vec(dBodyGetLinearVel(dog.torso));
  refresh_sensors();
}

DogWorld::Impl::~Impl() {
  dJointGroupDestroy(contacts);
  dGeomDestroy(ray);
  dGeomDestroy(ball);
  dGeomDestroy(hand);
  dSpaceDestroy(dog_space);  // destroys the geoms inside
  dSpaceDestroy(room_space);
  dWorldDestroy(world);
}

// The torso is held still in the air while the servos bring the legs into the
// initial pose; nothing touches the floor yet.
void DogWorld::Impl::pose_in_air() {
  dBodySetKinematic(dog.torso);
  contacts_enabled = false;
  const int steps = static_cast<int>(std::lround(kPoseInAirS / config.physics_step_s));
  for (int i = 0; i < steps; ++i) step_physics();
}

// Tilts the posed dog so its four paws are level, lowers it onto the floor, and lets
// it settle under its own weight.
void DogWorld::Impl::set_down_on_floor() {
  Vec3 front{0, 0, 0};
  Vec3 rear{0, 0, 0};
  for (int leg = 0; leg < ers7::kLegCount; ++leg) {
    dVector3 local;
    const dReal* p = dGeomGetPosition(dog.paws[leg]);
    dBodyGetPosRelPoint(dog.torso, p[0], p[1], p[2], local);
    Vec3& pair = leg < ers7::kLeftBack ? front : rear;
    pair.x += local[0] / 2;
    pair.z += local[2] / 2;
  }
  rotate_and_lift(std::atan2(rear.z - front.z, front.x - rear.x));
  for (dBodyID body : dog.bodies) {
    dBodySetLinearVel(body, 0, 0, 0);
    dBodySetAngularVel(body, 0, 0, 0);
  }
  dBodySetDynamic(dog.torso);
  detail::set_joint_stops(dog);
  contacts_enabled = true;
  const int steps = static_cast<int>(std::lround(kSettleOnFloorS / config.physics_step_s));
  for (int i = 0; i < steps; ++i) step_physics();
}

void DogWorld::Impl::rotate_and_lift(double nose_up_pitch) {
  dMatrix3 turn;
  dRFromAxisAndAngle(turn, 0, 1, 0, -nose_up_pitch);  // turning about +y lowers the nose
  const Vec3 centre = to_vec(dBodyGetPosition(dog.torso));
  for (dBodyID body : dog.bodies) {
    const dReal* p = dBodyGetPosition(body);
    const dReal offset[3] = {p[0] - centre.x, p[1] - centre.y, p[2] - centre.z};
    dVector3 turned;
    dMultiply0_331(turned, turn, offset);
    dBodySetPosition(body, centre.x + turned[0], centre.y + turned[1], centre.z + turned[2]);
    dMatrix3 rotation;
    dMultiply0_333(rotation, turn, dBodyGetRotation(body));
    dBodySetRotation(body, rotation);
  }
  double lowest = 1e9;
  for (dGeomID geom : dog.geoms) {
    dReal box[6];
    dGeomGetAABB(geom, box);
    lowest = std::min(lowest, static_cast<double>(box[4]));
  }
  const double lift = 0.001 - lowest;
  for (dBodyID body : dog.bodies) {
    const dReal* p = dBodyGetPosition(body);
    dBodySetPosition(body, p[0], p[1], p[2] + lift);
  }
}

void DogWorld::Impl::drive_servos() {
  const double progress = static_cast<double>(step_in_frame + 1) / steps_per_frame;
  for (int j = 0; j < ers7::kJointCount; ++j) {
    if (limp[static_cast<std::size_t>(j)]) continue;
    const double goal = previous_target[j] + progress * (target[j] - previous_target[j]);
    const double limit = dog.servos[j].max_speed_rad_s;
    if (dog.servo_axes[j] == detail::ServoAxis::kKinematic) {  // turns toward the goal at the servo's speed
      const double most = limit * config.physics_step_s;
      dog.kinematic_rad[j] += std::clamp(goal - dog.kinematic_rad[j], -most, most);
      continue;
    }
    const double rate = (target[j] - previous_target[j]) / kFrameS;  // feed-forward of the motion
    const double error = goal - detail::servo_angle(dog, j);
    detail::set_servo(dog, j, dParamVel, std::clamp(rate + kServoGainPerS * error, -limit, limit));
  }
}

void DogWorld::Impl::collide_pair(dGeomID a, dGeomID b) {
  const auto* tag_a = static_cast<const GeomTag*>(dGeomGetData(a));
  const auto* tag_b = static_cast<const GeomTag*>(dGeomGetData(b));
  if (tag_a == nullptr || tag_b == nullptr) return;
  dContact touch[kMaxContactsPerPair];
  const int count = dCollide(a, b, kMaxContactsPerPair, &touch[0].geom, sizeof(dContact));
  if (count == 0) return;
  const GeomTag* paw =
      tag_a->role == GeomRole::kPaw ? tag_a : (tag_b->role == GeomRole::kPaw ? tag_b : nullptr);
  if (paw != nullptr) paw_touching[paw->paw] = true;
  for (int i = 0; i < count; ++i) {
    dSurfaceParameters& surface = touch[i].surface;
    surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    surface.mu = paw != nullptr ? kPawFriction : kBodyFriction;
    surface.soft_erp = contact_erp;
    surface.soft_cfm = contact_cfm;
    dJointID joint = dJointCreateContact(world, contacts, &touch[i]);
    dJointAttach(joint, dGeomGetBody(touch[i].geom.g1), dGeomGetBody(touch[i].geom.g2));
  }
}

void DogWorld::Impl::collide() {
  dJointGroupEmpty(contacts);  // the group keeps its memory for the next step
  paw_touching.fill(false);
  if (!contacts_enabled) return;
  // Dog against room only: the dog's parts never collide with each other.
  dSpaceCollide2(reinterpret_cast<dGeomID>(dog_space), reinterpret_cast<dGeomID>(room_space), this,
                 [](void* self, dGeomID a, dGeomID b) { static_cast<Impl*>(self)->collide_pair(a, b); });
}

void DogWorld::Impl::step_physics() {
  drive_servos();
  collide();
  // ODE's solver shuffles constraints with a global generator: give each world its own
  // seed stream, so two worlds in one process do not disturb each other.
  dRandSetSeed(solver_seed);
  dWorldQuickStep(world, config.physics_step_s);
  solver_seed = dRandGetSeed();
  time += config.physics_step_s;
}

void DogWorld::Impl::place_hand() {
  if (!hand_at_chest) return;
  const double down = detail::kChestIrDownDeg * kPi / 180.0;
  const Vec3 local = {detail::kChestIrInTorso.x + 0.05 * std::cos(down), 0.0,
                      detail::kChestIrInTorso.z - 0.05 * std::sin(down)};
  const Vec3 centre = body_point(dog.torso, detail::add(local, dog.torso_centre_in_body));
  dGeomSetPosition(hand, centre.x, centre.y, centre.z);
  dGeomSetRotation(hand, dBodyGetRotation(dog.torso));
}

double DogWorld::Impl::cast(Vec3 origin, Vec3 direction, double max_length, RayHit* hit) {
  dGeomRaySet(ray, origin.x, origin.y, origin.z, direction.x, direction.y, direction.z);
  dGeomRaySetLength(ray, max_length);
  double nearest = max_length;
  *hit = RayHit::kNothing;
  auto test = [&](dGeomID geom, RayHit kind) {
    dContactGeom contact;
    if (dCollide(ray, geom, 1, &contact, sizeof(contact)) > 0 && contact.depth < nearest) {
      nearest = contact.depth;
      *hit = kind;
    }
  };
  test(floor, RayHit::kFloor);
  for (dGeomID wall : walls) test(wall, RayHit::kWall);
  if (hand_at_chest) test(hand, RayHit::kHand);
  if (ball_shown) test(ball, RayHit::kBall);
  return nearest;
}

int DogWorld::Impl::touch_value(bool is_pressed) {
  if (!is_pressed) return 0;
  return 40 + static_cast<int>(next_random(noise_state) % 21);  // about 40..60, as a finger reads
}

void DogWorld::Impl::refresh_sensors() {
  frame.time_s = time;
  frame.frame_number = frame_number;
  hal::SensorSample& reading = frame.reading;
  for (int j = 0; j < ers7::kJointCount; ++j) reading.joint_angles_rad[j] = detail::servo_angle(dog, j);
  reading.paw_contact = paw_touching;
  for (int leg = 0; leg < ers7::kLegCount; ++leg)
    frame.paw_positions[leg] = to_vec(dGeomGetPosition(dog.paws[leg]));

  BodyState& torso = frame.torso;
  torso.position = to_vec(dGeomGetPosition(dog.torso_geom));  // the box's centre
  torso.rotation = to_rotation(dBodyGetRotation(dog.torso));
  const dReal* q = dBodyGetQuaternion(dog.torso);
  torso.quaternion = {q[0], q[1], q[2], q[3]};
  torso.linear_velocity = to_vec(dBodyGetLinearVel(dog.torso));
  torso.angular_velocity = to_vec(dBodyGetAngularVel(dog.torso));

  const Vec3& v = torso.linear_velocity;
  const Vec3 specific_force{(v.x - velocity_at_frame_start.x) / kFrameS,
                            (v.y - velocity_at_frame_start.y) / kFrameS,
                            (v.z - velocity_at_frame_start.z) / kFrameS + kGravity};
  dVector3 in_body;
  dBodyVectorFromWorld(dog.torso, specific_force.x, specific_force.y, specific_force.z, in_body);
  reading.accelerometer_mps2 = {in_body[0], in_body[1], in_body[2]};
  velocity_at_frame_start = v;

  frame.camera.position = body_point(dog.head, detail::add(detail::kNoseInHead, dog.head_centre_in_body));
  frame.camera.forward = body_vector(dog.head, {1, 0, 0});
  frame.camera.up = body_vector(dog.head, {0, 0, 1});

  place_hand();
  const double down = detail::kChestIrDownDeg * kPi / 180.0;
  const Vec3 chest_origin =
      body_point(dog.torso, detail::add(detail::kChestIrInTorso, dog.torso_centre_in_body));
  const Vec3 chest_direction = body_vector(dog.torso, {std::cos(down), 0, -std::sin(down)});
  const double chest = cast(chest_origin, chest_direction, 2.0, &frame.chest_ir_hit);
  reading.chest_distance_m = ir_distance_m(chest, ers7::kChestIrMinMm, ers7::kChestIrMaxMm);
  RayHit head_hit = RayHit::kNothing;
  const double ahead = cast(frame.camera.position, frame.camera.forward, 2.0, &head_hit);
  reading.head_near_distance_m = ir_distance_m(ahead, kHeadNearIrMinMm, kHeadNearIrMaxMm);
  reading.head_far_distance_m = ir_distance_m(ahead, kHeadFarIrMinMm, kHeadFarIrMaxMm);

  // Every sensor draws its noise, the chin switch too, so the noise does not depend on what is pressed.
  for (int s = 0; s < hal::kTouchSensorCount; ++s)
    hal::set_touch_reading(reading, static_cast<hal::TouchSensor>(s), touch_value(pressed[s]));
  frame.ball_position = ball_position;
  frame.ball_visible = ball_shown;
}

// Anything that can move a resting dog ends its rest and restarts the window.
void DogWorld::Impl::note_motion() {
  at_rest = false;
  quiet_frames = 0;
}

void DogWorld::Impl::watch_for_rest() {
  if (at_rest) return;
  const bool still_targets = target == previous_target && limp_count == 0 && contacts_enabled;
  bool within = still_targets && quiet_frames > 0;
  for (int j = 0; within && j < ers7::kJointCount; ++j)
    within = std::fabs(frame.reading.joint_angles_rad[j] - window_joints[j]) <= kRestJointToleranceRad;
  if (within) {
    const Vec3& p = frame.torso.position;
    const Vec3& p0 = window_torso.position;
    within = std::fabs(p.x - p0.x) <= kRestTorsoToleranceM && std::fabs(p.y - p0.y) <= kRestTorsoToleranceM &&
             std::fabs(p.z - p0.z) <= kRestTorsoToleranceM;
    for (std::size_t i = 0; within && i < frame.torso.rotation.size(); ++i)
      within = std::fabs(frame.torso.rotation[i] - window_torso.rotation[i]) <= kRestTorsoToleranceRot;
  }
  if (!within) {  // a new window starts here
    quiet_frames = still_targets ? 1 : 0;
    window_joints = frame.reading.joint_angles_rad;
    window_torso = frame.torso;
    return;
  }
  if (++quiet_frames >= kRestWindowFrames) come_to_rest();
}

// The world is held as it is, velocities included, so a dog that moves again goes on
// from exactly the state it rested in: a pause, not a change of state. (Zeroing the
// velocities instead gave walks of the same spread of heading over 12 seeds.)
void DogWorld::Impl::come_to_rest() { at_rest = true; }

DogWorld::DogWorld(const DogWorldConfig& config) : impl_(std::make_unique<Impl>(config)), trainer_(*this) {}

DogWorld::~DogWorld() = default;

void DogWorld::set_joint_targets(const JointAngles& targets) {
  if (targets != impl_->target) impl_->note_motion();
  impl_->previous_target = impl_->target;
  impl_->target = targets;
}

void DogWorld::set_joint_targets(const double targets[ers7::kJointCount]) {
  JointAngles copy;
  std::copy(targets, targets + ers7::kJointCount, copy.begin());
  set_joint_targets(copy);
}

void DogWorld::set_joint_limp(int joint, bool limp) {
  Impl& w = *impl_;
  const auto at = static_cast<std::size_t>(joint);
  if (w.limp[at] != limp) {
    w.note_motion();
    w.limp_count += limp ? 1 : -1;
  }
  w.limp[at] = limp;
  // A limp kinematic joint stays where it is: it has no parameters.
  detail::set_servo(w.dog, joint, dParamVel, 0.0);
  detail::set_servo(w.dog, joint, dParamFMax, limp ? 0.0 : w.dog.servos[at].max_torque_nm);
}

bool DogWorld::joint_limp(int joint) const { return impl_->limp[static_cast<std::size_t>(joint)]; }

void DogWorld::step_frame() {
  Impl& w = *impl_;
  if (w.at_rest) {  // the clock runs on exactly as the steps would have moved it
    for (int i = 0; i < w.steps_per_frame; ++i) w.time += w.config.physics_step_s;
    ++w.resting_frames;
  } else {
    for (w.step_in_frame = 0; w.step_in_frame < w.steps_per_frame; ++w.step_in_frame) w.step_physics();
    w.step_in_frame = 0;
  }
  ++w.frame_number;
  w.refresh_sensors();
  w.watch_for_rest();
  w.previous_target = w.target;  // a frame without new targets holds them
}

bool DogWorld::at_rest() const { return impl_->at_rest; }
std::int64_t DogWorld::resting_frames() const { return impl_->resting_frames; }

const WorldSample& DogWorld::sensors() const { return impl_->frame; }
double DogWorld::time_s() const { return impl_->time; }
double DogWorld::physics_step_s() const { return impl_->config.physics_step_s; }

double DogWorld::total_mass_kg() const {
  double total = 0.0;
  for (dBodyID body : impl_->dog.bodies) {
    dMass mass;
    dBodyGetMass(body, &mass);
    total += mass.mass;
  }
  return total;
}

std::size_t DogWorld::add_wall(const WallBox& wall) {
  Impl& w = *impl_;
  dGeomID box =
      dCreateBox(w.room_space, 2 * wall.half_extents.x, 2 * wall.half_extents.y, 2 * wall.half_extents.z);
  dGeomSetPosition(box, wall.centre.x, wall.centre.y, wall.centre.z);
  dMatrix3 rotation;
  dRFromAxisAndAngle(rotation, 0, 0, 1, wall.yaw_rad);
  dGeomSetRotation(box, rotation);
  dGeomSetData(box, &w.wall_tag);
  w.walls.push_back(box);
  w.note_motion();
  w.wall_specs.push_back(wall);
  return w.walls.size() - 1;
}

std::size_t DogWorld::wall_count() const { return impl_->walls.size(); }

ShapeBox DogWorld::wall(std::size_t index) const {
  const dGeomID box = impl_->walls.at(index);
  return {to_vec(dGeomGetPosition(box)), impl_->wall_specs[index].half_extents,
          to_rotation(dGeomGetRotation(box))};
}

ShapeBox DogWorld::torso_box() const {
  const dGeomID g = impl_->dog.torso_geom;
  return {to_vec(dGeomGetPosition(g)), detail::kTorsoHalfExtents, to_rotation(dGeomGetRotation(g))};
}

ShapeBox DogWorld::head_box() const {
  const dGeomID g = impl_->dog.head_geom;
  return {to_vec(dGeomGetPosition(g)), detail::kHeadHalfExtents, to_rotation(dGeomGetRotation(g))};
}

void Trainer::press(hal::TouchSensor sensor) { world_->impl_->pressed[static_cast<int>(sensor)] = true; }
void Trainer::release(hal::TouchSensor sensor) { world_->impl_->pressed[static_cast<int>(sensor)] = false; }
void Trainer::release_all() { world_->impl_->pressed.fill(false); }

void Trainer::hold_hand_at_chest() {
  world_->impl_->hand_at_chest = true;
  world_->impl_->place_hand();
}

void Trainer::remove_hand() { world_->impl_->hand_at_chest = false; }

void Trainer::show_ball_in_front(double ahead_m, double left_m, double height_m) {
  const WorldSample& now = world_->sensors();
  const Rotation& r = now.torso.rotation;
  const double heading = std::atan2(r[3], r[0]);  // the torso's x axis on the floor
  const Vec3 at{now.torso.position.x + ahead_m * std::cos(heading) - left_m * std::sin(heading),
                now.torso.position.y + ahead_m * std::sin(heading) + left_m * std::cos(heading), height_m};
  show_ball_at(at);
}

void Trainer::show_ball_at(Vec3 world_position) {
  DogWorld::Impl& w = *world_->impl_;
  w.ball_shown = true;
  w.ball_position = world_position;
  dGeomSetPosition(w.ball, world_position.x, world_position.y, world_position.z);
  w.frame.ball_position = world_position;
  w.frame.ball_visible = true;
}

void Trainer::move_ball(Vec3 world_position) { show_ball_at(world_position); }

void Trainer::hide_ball() {
  DogWorld::Impl& w = *world_->impl_;
  w.ball_shown = false;
  w.ball_position = {0, 0, -100};  // far below the floor, out of every ray and view
  dGeomSetPosition(w.ball, 0, 0, -100);
  w.frame.ball_position = w.ball_position;
  w.frame.ball_visible = false;
}

}  // namespace klopfdog::sim

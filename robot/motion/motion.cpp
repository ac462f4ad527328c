/* Key poses, the route between them, and a trot gait. See motion.hpp for the
 * semantics and sign conventions, docs/motion.md for the reasoning. */
#include "klopfdog/robot/motion.hpp"

#include <cmath>

namespace klopfdog {
namespace motion {

namespace {

const double kPi = 3.14159265358979323846;

double deg(double degrees) { return degrees * kPi / 180.0; }

/* +1 for front legs, -1 for rear legs: "outward" along the body. */
double outward_sign(int leg) { return leg < ers7::kLeftBack ? 1.0 : -1.0; }

double lower_leg_length(int leg) {
  return leg < ers7::kLeftBack ? ers7::kLowerLegFront : ers7::kLowerLegRear;
}

/* A posture described the way one would place a dog: torso pitch (nose up positive),
 * where each paw sits relative to its shoulder in the world (forward, and how far
 * below), and the head and tail. The paws of a posture all rest on one floor. */
struct PostureSpec {
  double pitch;
  double front_drop;  /* front paw centre below the front shoulder, metres */
  double front_ahead; /* front paw ahead of the front shoulder */
  double rear_ahead;  /* rear paw ahead of the rear shoulder */
  double elevator;
  double neck_tilt, neck_pan, neck_nod, tail_tilt, tail_pan, mouth;
};

PostureSpec posture_spec(KeyPose pose) {
  PostureSpec stand = {0.0, 0.115, 0.005, 0.0, deg(6), deg(-10), 0.0, deg(5), deg(35), 0.0, deg(-5)};
  PostureSpec spec = stand;
  switch (pose) {
    case kPoseStand: break;
    case kPoseSitHalf: /* rear half lowered, front legs unchanged: a safe way down */
      spec.pitch = deg(11);
      spec.front_drop = 0.12;
      spec.front_ahead = 0.0;
      spec.rear_ahead = 0.012;
      spec.neck_tilt = deg(-18);
      break;
    case kPoseSit:
      spec.pitch = deg(22);
      spec.front_drop = 0.125;
      spec.front_ahead = 0.0;
      spec.rear_ahead = 0.02;
      spec.neck_tilt = deg(-28);
      spec.tail_tilt = deg(15);
      break;
    case kPoseCrouch: /* all four legs bent: the torso low and level */
      spec.front_drop = 0.08;
      spec.front_ahead = 0.0;
      spec.neck_tilt = deg(-15);
      break;
    case kPoseLie: /* belly down, front paws forward, hind legs stretched back */
      spec.front_drop = 0.028;
      spec.front_ahead = 0.13;
      spec.rear_ahead = -0.13;
      spec.elevator = deg(4);
      spec.neck_tilt = deg(-20);
      spec.tail_tilt = deg(10);
      break;
    default: break;
  }
  return spec;
}

/* The rear paws rest on the same floor as the front ones, so their drop follows
 * from the pitch and the shoulder spacing. */
double rear_drop(const PostureSpec& spec) {
  return spec.front_drop - 2.0 * ers7::kShoulderForward * std::sin(spec.pitch);
}

/* World offset (ahead, drop) of a paw from its shoulder -> leg frame (u, w). */
void world_to_leg(int leg, double pitch, double ahead, double drop, double* u, double* w) {
  const double along_body = ahead * std::cos(pitch) - drop * std::sin(pitch);
  *u = outward_sign(leg) * along_body;
  *w = ahead * std::sin(pitch) + drop * std::cos(pitch);
}

void set_leg(Pose* pose, int leg, double elevator, double u, double w) {
  double rotor = 0.0;
  double knee = 0.0;
  leg_inverse_kinematics(leg, u, w, &rotor, &knee);
  pose->joints[ers7::leg_joint(leg, 0)] = rotor;
  pose->joints[ers7::leg_joint(leg, 1)] = elevator;
  pose->joints[ers7::leg_joint(leg, 2)] = knee;
}

/* Legs whose paws swing together in the trot: LF with RB, RF with LB. */
double trot_offset(int leg) { return (leg == ers7::kLeftFront || leg == ers7::kRightBack) ? 0.0 : 0.5; }

/* Paw offset along the body (forward positive) and lift at cycle position p. */
void gait_paw_offset(const GaitParameters& gait, double p, double* ahead, double* lift) {
  if (p < gait.duty) {
    const double s = p / gait.duty;
    *ahead = gait.stride_m * (0.5 - s);
    *lift = 0.0;
    return;
  }
  const double s = (p - gait.duty) / (1.0 - gait.duty);
  *ahead = gait.stride_m * (-0.5 + 0.5 * (1.0 - std::cos(kPi * s)));
  *lift = gait.lift_m * std::sin(kPi * s);
}

/* The route graph is a tree rooted at stand. */
KeyPose parent_of(KeyPose pose) {
  switch (pose) {
    case kPoseSit: return kPoseSitHalf;
    case kPoseLie: return kPoseCrouch;
    default: return kPoseStand;
  }
}

KeyPose next_hop(KeyPose from, KeyPose to) {
  if (from == to) return from;
  KeyPose below = to; /* walk up from `to`; if we meet `from`, step down toward `to` */
  while (below != kPoseStand) {
    if (parent_of(below) == from) return below;
    below = parent_of(below);
  }
  return parent_of(from);
}

double nominal_segment_s(KeyPose a, KeyPose b) {
  if (a == kPoseLie || b == kPoseLie) return 0.8;
  return 0.6;
}

double largest_change(const Pose& a, const Pose& b) {
  double largest = 0.0;
  for (int j = 0; j < ers7::kJointCount; ++j) {
    const double change = std::fabs(a.joints[j] - b.joints[j]);
    if (change > largest) largest = change;
  }
  return largest;
}

}  // namespace

GaitParameters default_gait() {
  GaitParameters gait;
  gait.period_s = 0.48;
  gait.stride_m = 0.045;
  gait.lift_m = 0.02;
  gait.duty = 0.65; /* a trot with four-paw support between the diagonal swings: steadier in yaw and roll */
  gait.ramp_cycles = 1.0;
  return gait;
}

void leg_forward_kinematics(int leg, double rotor, double knee, double* u, double* w) {
  const double upper = ers7::kUpperLeg;
  const double lower = lower_leg_length(leg);
  *u = upper * std::sin(rotor) + lower * std::sin(rotor + knee);
  *w = upper * std::cos(rotor) + lower * std::cos(rotor + knee);
}

bool leg_inverse_kinematics(int leg, double u, double w, double* rotor, double* knee) {
  const double upper = ers7::kUpperLeg;
  const double lower = lower_leg_length(leg);
  const double reach_sq = u * u + w * w;
  const double cos_knee = (reach_sq - upper * upper - lower * lower) / (2.0 * upper * lower);
  if (cos_knee > 1.0 || cos_knee < -1.0) return false;
  const double k = std::acos(cos_knee); /* the bent-knee branch: k >= 0 */
  *knee = k;
  *rotor = std::atan2(u, w) - std::atan2(lower * std::sin(k), upper + lower * std::cos(k));
  return true;
}

double clamp_to_limit(int joint, double radians) {
  const double low = deg(ers7::kJointLimits[joint].min_deg);
  const double high = deg(ers7::kJointLimits[joint].max_deg);
  if (radians < low) return low;
  if (radians > high) return high;
  return radians;
}

Pose key_pose(KeyPose which) {
  const PostureSpec spec = posture_spec(which);
  Pose pose;
  for (int leg = 0; leg < ers7::kLegCount; ++leg) {
    const bool front = leg < ers7::kLeftBack;
    const double drop = front ? spec.front_drop : rear_drop(spec);
    const double ahead = front ? spec.front_ahead : spec.rear_ahead;
    double u = 0.0;
    double w = 0.0;
    world_to_leg(leg, spec.pitch, ahead, drop, &u, &w);
    set_leg(&pose, leg, spec.elevator, u, w);
  }
  pose.joints[ers7::kNeckTilt] = spec.neck_tilt;
  pose.joints[ers7::kNeckPan] = spec.neck_pan;
  pose.joints[ers7::kNeckNod] = spec.neck_nod;
  pose.joints[ers7::kTailTilt] = spec.tail_tilt;
  pose.joints[ers7::kTailPan] = spec.tail_pan;
  pose.joints[ers7::kMouth] = spec.mouth;
  for (int j = 0; j < ers7::kJointCount; ++j) pose.joints[j] = clamp_to_limit(j, pose.joints[j]);
  return pose;
}

KeyPose pose_of(Motion motion) {
  switch (motion) {
    case kSit: return kPoseSit;
    case kLie: return kPoseLie;
    default: return kPoseStand;
  }
}

const char* motion_name(Motion motion) {
  static const char* const names[kMotionCount] = {"stand", "walk_forward", "walk_backward", "sit", "lie"};
  return (motion >= 0 && motion < kMotionCount) ? names[motion] : "unknown";
}

MotionGenerator::MotionGenerator(Motion initial, const GaitParameters& gait)
    : gait_(gait),
      requested_(initial),
      mode_(kModeHold),
      node_(pose_of(initial)),
      segment_to_(pose_of(initial)),
      segment_frame_(0),
      segment_frames_(0),
      gait_cycle_(0.0),
      gait_amplitude_(0.0),
      gait_direction_(1.0),
      frames_in_motion_(0) {
  for (int p = 0; p < kKeyPoseCount; ++p) poses_[p] = key_pose(static_cast<KeyPose>(p));
}

void MotionGenerator::request(Motion motion) {
  if (motion == requested_) return;
  requested_ = motion;
  frames_in_motion_ = 0;
}

Phase MotionGenerator::phase() const {
  if (mode_ == kModeGait) {
    const bool full_stride = wanted_gait_direction() == gait_direction_ && gait_amplitude_ >= 1.0;
    return full_stride ? kRunning : kTransitioning;
  }
  const bool posture = requested_ != kWalkForward && requested_ != kWalkBackward;
  return (mode_ == kModeHold && posture && node_ == pose_of(requested_)) ? kSettled : kTransitioning;
}

double MotionGenerator::wanted_gait_direction() const {
  if (requested_ == kWalkForward) return 1.0;
  if (requested_ == kWalkBackward) return -1.0;
  return 0.0;
}

void MotionGenerator::plan() {
  if (wanted_gait_direction() != 0.0) {
    if (node_ != kPoseStand) {
      start_segment(next_hop(node_, kPoseStand));
      return;
    }
    mode_ = kModeGait;
    gait_amplitude_ = 0.0;
    gait_cycle_ = 0.0;
    gait_direction_ = wanted_gait_direction();
    return;
  }
  const KeyPose target = pose_of(requested_);
  if (node_ != target) start_segment(next_hop(node_, target));
}

void MotionGenerator::start_segment(KeyPose to) {
  const double nominal = nominal_segment_s(node_, to);
  /* Cosine easing peaks at pi/2 times the mean rate; keep that peak at 80 % of the bound. */
  const double needed = (kPi / 2.0) * largest_change(poses_[node_], poses_[to]) / (0.8 * kMaxFrameChangeRad);
  const int nominal_frames = static_cast<int>(std::ceil(nominal / kFrameSeconds));
  const int needed_frames = static_cast<int>(std::ceil(needed));
  mode_ = kModeSegment;
  segment_to_ = to;
  segment_frame_ = 0;
  segment_frames_ = nominal_frames > needed_frames ? nominal_frames : needed_frames;
}

void MotionGenerator::advance_segment(double targets[ers7::kJointCount]) {
  ++segment_frame_;
  const double s = static_cast<double>(segment_frame_) / segment_frames_;
  const double blend = 0.5 * (1.0 - std::cos(kPi * s));
  const Pose& from = poses_[node_];
  const Pose& to = poses_[segment_to_];
  for (int j = 0; j < ers7::kJointCount; ++j)
    targets[j] = from.joints[j] + blend * (to.joints[j] - from.joints[j]);
  if (segment_frame_ >= segment_frames_) {
    node_ = segment_to_;
    mode_ = kModeHold;
  }
}

void MotionGenerator::advance_gait(double targets[ers7::kJointCount]) {
  const double ramp_step = kFrameSeconds / (gait_.ramp_cycles * gait_.period_s);
  const double wanted = wanted_gait_direction();
  if (wanted == gait_direction_) {
    gait_amplitude_ = gait_amplitude_ + ramp_step > 1.0 ? 1.0 : gait_amplitude_ + ramp_step;
  } else {
    gait_amplitude_ = gait_amplitude_ - ramp_step < 0.0 ? 0.0 : gait_amplitude_ - ramp_step;
  }
  gait_cycle_ += kFrameSeconds / gait_.period_s;
  gait_cycle_ -= std::floor(gait_cycle_);
  write_gait_targets(targets);
  if (gait_amplitude_ > 0.0 || wanted == gait_direction_) return;
  if (wanted != 0.0) {
    gait_direction_ = wanted; /* reversing: the stride is zero now, so flip in place */
    return;
  }
  mode_ = kModeHold; /* amplitude zero: the targets are exactly the stand pose */
  node_ = kPoseStand;
}

void MotionGenerator::write_gait_targets(double targets[ers7::kJointCount]) const {
  const Pose& stand = poses_[kPoseStand];
  for (int j = 0; j < ers7::kJointCount; ++j) targets[j] = stand.joints[j];
  for (int leg = 0; leg < ers7::kLegCount; ++leg) {
    double u = 0.0;
    double w = 0.0;
    leg_forward_kinematics(leg, stand.joints[ers7::leg_joint(leg, 0)], stand.joints[ers7::leg_joint(leg, 2)],
                           &u, &w);
    double p = gait_cycle_ + trot_offset(leg);
    p -= std::floor(p);
    double ahead = 0.0;
    double lift = 0.0;
    gait_paw_offset(gait_, p, &ahead, &lift);
    u += outward_sign(leg) * gait_direction_ * gait_amplitude_ * ahead;
    w -= gait_amplitude_ * lift;
    double rotor = 0.0;
    double knee = 0.0;
    if (!leg_inverse_kinematics(leg, u, w, &rotor, &knee)) continue; /* keep the stand angles */
    targets[ers7::leg_joint(leg, 0)] = rotor;
    targets[ers7::leg_joint(leg, 2)] = knee;
  }
}

void MotionGenerator::next_frame(double targets[ers7::kJointCount]) {
  ++frames_in_motion_;
  if (mode_ == kModeHold) plan();
  if (mode_ == kModeSegment) {
    advance_segment(targets);
  } else if (mode_ == kModeGait) {
    advance_gait(targets);
  } else {
    for (int j = 0; j < ers7::kJointCount; ++j) targets[j] = poses_[node_].joints[j];
  }
  for (int j = 0; j < ers7::kJointCount; ++j) targets[j] = clamp_to_limit(j, targets[j]);
}

}  // namespace motion
}  // namespace klopfdog

/* Motion for the ERS-7: joint-angle targets at the robot's 8 ms frames for stand,
 * walk forward, walk backward, sit and lie, with safe transitions between them.
 *
 * C++98 and free of heap allocation, because the on-robot code runs this same
 * module (Sony's OPEN-R toolchain is gcc 3.3). No simulator in here.
 *
 * Sign conventions (klopfdog's, shared with sim/; check against the robot before
 * trusting them on hardware), all angles in radians:
 *   rotor     positive swings the leg outward: front legs forward, rear legs backward;
 *   elevator  positive abducts the leg (paw moves away from the body's midline);
 *   knee      positive bends the knee; front elbows point back, rear knees forward;
 *   neck tilt negative leans the neck forward/down; pan positive turns the head left;
 *   neck nod  positive lifts the nose; tail tilt positive lifts the tail;
 *   tail pan  positive swings the tail left; mouth more negative opens it.
 *
 * Semantics (docs/motion.md has the durations):
 *   - request(m) sets the target motion; it never jumps. The generator follows a
 *     route of key poses: stand is the hub, sit and lie hang off it through one
 *     intermediate pose each (stand - sit_half - sit, stand - crouch - lie), and a
 *     walk starts and ends at stand. So a sitting dog stands up before it walks.
 *   - A segment between two key poses, once begun, is finished before the route
 *     is re-planned (at most 0.8 s); a walk being left winds its stride down to
 *     zero over one gait cycle first.
 *   - phase(): kTransitioning while on the way to the requested motion; kRunning
 *     while a walk is in full stride; kSettled once a requested posture (stand,
 *     sit, lie) has been reached and is being held. Walks never settle.
 *   - settled() is phase() == kSettled: the HAL's "finished" for a posture.
 *   - Every target is within ers7::kJointLimits, and no target changes by more than
 *     kMaxFrameChangeRad between consecutive frames. */
#ifndef KLOPFDOG_ROBOT_MOTION_HPP
#define KLOPFDOG_ROBOT_MOTION_HPP

#include "klopfdog/robot/ers7.hpp"

namespace klopfdog {
namespace motion {

enum Motion { kStand = 0, kWalkForward, kWalkBackward, kSit, kLie, kMotionCount };

enum Phase { kTransitioning = 0, kRunning, kSettled };

/* Key poses of the route graph; the intermediate ones are never requested directly. */
enum KeyPose { kPoseStand = 0, kPoseSitHalf, kPoseSit, kPoseCrouch, kPoseLie, kKeyPoseCount };

static const double kFrameSeconds = ers7::kFrameMs / 1000.0;

/* Largest change of any joint target from one frame to the next (11.25 rad/s): the
 * gait's knees need it at the start of a swing. */
static const double kMaxFrameChangeRad = 0.09;

/* Trot gait: diagonal leg pairs swing together. */
struct GaitParameters {
  double period_s;    /* one full cycle of every leg */
  double stride_m;    /* paw travel during stance, along the body */
  double lift_m;      /* paw lift at the top of a swing */
  double duty;        /* fraction of the cycle a paw is on the ground */
  double ramp_cycles; /* cycles to grow the stride from zero, or shrink it to zero */
};

GaitParameters default_gait();

struct Pose {
  double joints[ers7::kJointCount];
};

/* The joint angles of a key pose. */
Pose key_pose(KeyPose pose);

/* The key pose a posture motion holds; walks map to stand. */
KeyPose pose_of(Motion motion);

const char* motion_name(Motion motion);

/* Planar leg kinematics in klopfdog's leg frame: u along the body, positive outward
 * (forward for front legs, backward for rear legs), w downward from the shoulder. */
void leg_forward_kinematics(int leg, double rotor, double knee, double* u, double* w);
/* Returns false (and leaves the outputs alone) when the paw is out of reach. */
bool leg_inverse_kinematics(int leg, double u, double w, double* rotor, double* knee);

double clamp_to_limit(int joint, double radians);

class MotionGenerator {
 public:
  /* Starts settled in the posture of `initial` (walks start at stand, then walk). */
  explicit MotionGenerator(Motion initial = kStand, const GaitParameters& gait = default_gait());

  void request(Motion motion);
  /* Advances one 8 ms frame and writes the joint targets for it. */
  void next_frame(double targets[ers7::kJointCount]);

  Motion current() const { return requested_; }
  Phase phase() const;
  bool settled() const { return phase() == kSettled; }
  /* Seconds since current() was requested (or since construction). */
  double time_in_motion_s() const { return frames_in_motion_ * kFrameSeconds; }
  /* The last key pose the generator passed through or holds; while walking, stand. */
  KeyPose last_key_pose() const { return node_; }
  /* True while the gait (not a posture segment) produces the targets. */
  bool walking() const { return mode_ == kModeGait; }

 private:
  enum Mode { kModeHold = 0, kModeSegment, kModeGait };

  void plan();
  void start_segment(KeyPose to);
  void advance_segment(double targets[ers7::kJointCount]);
  void advance_gait(double targets[ers7::kJointCount]);
  void write_gait_targets(double targets[ers7::kJointCount]) const;
  double wanted_gait_direction() const;

  GaitParameters gait_;
  Pose poses_[kKeyPoseCount];
  Motion requested_;
  Mode mode_;
  KeyPose node_;
  KeyPose segment_to_;
  int segment_frame_;
  int segment_frames_;
  double gait_cycle_;     /* position within the cycle, 0..1 */
  double gait_amplitude_; /* 0 = standing still, 1 = full stride */
  double gait_direction_; /* +1 forward, -1 backward */
  long frames_in_motion_;
};

}  // namespace motion
}  // namespace klopfdog

#endif

/* Facts about the Sony AIBO ERS-7 that every layer shares: joints and their
 * limits, sensor thresholds, geometry and timing. Sources: docs/ers7.md.
 * C++98, so that the on-robot code can include it. */
#ifndef KLOPFDOG_ROBOT_ERS7_HPP
#define KLOPFDOG_ROBOT_ERS7_HPP

namespace klopfdog {
namespace ers7 {

/* Joint order follows Tekkotsu's ERS7Info.h: each leg rotor, elevator, knee; legs
 * left front, right front, left back, right back; then head, tail and mouth. */
enum Joint {
  kLeftFrontRotor = 0,
  kLeftFrontElevator,
  kLeftFrontKnee,
  kRightFrontRotor,
  kRightFrontElevator,
  kRightFrontKnee,
  kLeftBackRotor,
  kLeftBackElevator,
  kLeftBackKnee,
  kRightBackRotor,
  kRightBackElevator,
  kRightBackKnee,
  kNeckTilt,
  kNeckPan,
  kNeckNod,
  kTailTilt,
  kTailPan,
  kMouth,
  kJointCount
};

enum Leg { kLeftFront = 0, kRightFront, kLeftBack, kRightBack, kLegCount };

inline int leg_joint(int leg, int part) { return leg * 3 + part; } /* part 0 rotor, 1 elevator, 2 knee */

/* Joint limits in degrees (Tekkotsu ERS7Info.h, agreeing with Sony's Model Information). */
struct JointLimit {
  double min_deg;
  double max_deg;
};
static const JointLimit kJointLimits[kJointCount] = {
    {-115.0, 130.0}, {-10.0, 88.0}, {-25.0, 122.0}, /* left front */
    {-115.0, 130.0}, {-10.0, 88.0}, {-25.0, 122.0}, /* right front */
    {-130.0, 115.0}, {-10.0, 88.0}, {-25.0, 122.0}, /* left back */
    {-130.0, 115.0}, {-10.0, 88.0}, {-25.0, 122.0}, /* right back */
    {-75.0, 0.0},    {-88.0, 88.0}, {-15.0, 45.0},  /* neck tilt, pan, nod */
    {5.0, 60.0},     {-45.0, 45.0},                 /* tail tilt, pan */
    {-55.0, -3.0},                                  /* mouth */
};

static const char* const kJointNames[kJointCount] = {
    "lf_rotor",  "lf_elevator", "lf_knee",  "rf_rotor",  "rf_elevator", "rf_knee",
    "lb_rotor",  "lb_elevator", "lb_knee",  "rb_rotor",  "rb_elevator", "rb_knee",
    "neck_tilt", "neck_pan",    "neck_nod", "tail_tilt", "tail_pan",    "mouth"};

/* Timing: joint commands and sensor samples come in 8 ms frames, four to a buffer,
 * so the robot delivers a sensor update and takes a command buffer every 32 ms. */
static const int kFrameMs = 8;
static const int kFramesPerUpdate = 4;
static const int kSensorUpdateMs = kFrameMs * kFramesPerUpdate;

/* Geometry (metres) and mass (kilograms). */
static const double kShoulderForward = 0.065;  /* shoulders at +-65 mm fore/aft of the body centre */
static const double kShoulderLateral = 0.0625; /* and +-62.5 mm to the side */
static const double kUpperLeg = 0.0695;
static const double kLowerLegFront = 0.0654;
static const double kLowerLegRear = 0.0676;
static const double kMass = 1.65;

/* Camera: 208 x 160 layer, 56.9 x 45.2 degrees field of view, 30 frames a second. */
static const int kCameraWidth = 208;
static const int kCameraHeight = 160;
static const double kCameraHorizontalFovDeg = 56.9;
static const double kCameraVerticalFovDeg = 45.2;
static const int kCameraFps = 30;

/* Touch sensors read an AD value of about 0..80; these are the on thresholds of
 * Sony's Model Information for ERS-7 (section 3.2). */
static const int kHeadTouchOn = 9;
static const int kBackFrontTouchOn = 12;
static const int kBackMiddleTouchOn = 14;
static const int kBackRearTouchOn = 14;
static const int kTouchFullScale = 80;

/* The chest IR distance sensor measures about 100..900 mm. */
static const double kChestIrMinMm = 100.0;
static const double kChestIrMaxMm = 900.0;

}  // namespace ers7
}  // namespace klopfdog

#endif

// Host only: the robot behind the stand-in. On an ERS-7, the system object
// OVirtualRobotComm plays the effector's commands one 8 ms frame at a time and
// delivers sensor frames and camera layers; on the host the runtime does the
// OPEN-R side (queues, frames, Ready, the head IR's turns) and this port is the
// body: the simulator implements it (sim/openr_port), so robot/ knows nothing of sim/.
#pragma once

#include <OPENR/ODataFormats.h>

#include <array>
#include <cstdint>
#include <tuple>

#include "klopfdog/robot/ers7.hpp"
#include "klopfdog/robot/ers7_sensors.hpp"

namespace openr_host {

// The ERS-7's primitives (Model Information for ERS-7, appendix A.1).
enum class PrimitiveKind { kJoint, kEar, kLed2, kLed3, kSensor, kCamera, kSpeaker, kMic };

// The sensor vector's channels: the ERS-7's sensors in ers7::Sensor's order, the one list
// klopfdog's body object reads them by.
using SensorChannel = klopfdog::ers7::Sensor;
inline constexpr int kSensorChannelCount = klopfdog::ers7::kSensorCount;

// The ears (Joint4: two states, a plunger each), left then right. Kinematic only: the
// angle an ear is drawn and logged at in ojoint4_STATE1 (ours; Sony gives none).
inline constexpr int kEarCount = 2;
inline constexpr double kEarUpRad = 0.5;

// The LEDs in appendix A.1's order: six LED2 (on/off) on the head, fourteen LED3
// face lights (intensity, mode A/B), six LED3 back lights.
inline constexpr int kLed2Count = 6;
inline constexpr int kFaceLedCount = 14;
inline constexpr int kBackLedCount = 6;
inline constexpr int kLedCount = kLed2Count + kFaceLedCount + kBackLedCount;

struct PrimitiveInfo {
  const char* locator;
  PrimitiveKind kind;
  int index;  // the ers7::Joint, the ear, the LED, or the SensorChannel
};

// Nullptr for an id the design does not have.
const PrimitiveInfo* primitive_info(OPrimitiveID id);
int design_count();
int find_primitive(const char* locator);  // -1 when the design has no such locator
// The locator of an ers7::Joint, and of an ear.
const char* joint_locator(int joint);
const char* ear_locator(int ear);

// A joint's servo gain as OPENR's gain calls leave it (Level2 Reference Guide,
// OPENR::EnableJointGain/DisableJointGain/SetJointGain).
struct JointGain {
  bool touched = false;  // no gain call yet: the joint holds where the world placed it
  bool enabled = false;  // EnableJointGain; DisableJointGain clears it and the values
  std::uint16_t p = 0, i = 0, d = 0, p_shift = 0, i_shift = 0, d_shift = 0;

  // The six values in OPENR::SetJointGain's order; touched and enabled stay as they are.
  void set_values(std::uint16_t pg, std::uint16_t ig, std::uint16_t dg, std::uint16_t ps, std::uint16_t is,
                  std::uint16_t ds) {
    std::tie(p, i, d, p_shift, i_shift, d_shift) = std::tie(pg, ig, dg, ps, is, ds);
  }
};

// What the objects have switched on.
struct PowerState {
  bool motor_power = false;
  std::array<JointGain, klopfdog::ers7::kJointCount> gain{};
  // The servo drives the joint to its target.
  bool joint_driven(int joint) const {
    const JointGain& g = gain[static_cast<std::size_t>(joint)];
    return motor_power && g.enabled && g.p != 0;
  }
  // No torque at all: motor power off, the gain disabled, or enabled with no gain
  // values set since. (A joint no gain call has touched holds: the docs do not say what
  // the servos do before a program's first gain call.)
  bool joint_limp(int joint) const {
    return gain[static_cast<std::size_t>(joint)].touched && !joint_driven(joint);
  }
};

// One 8 ms frame of what the effector plays: each joint's target where a command
// buffer covers it this frame (else the joint keeps its last target), the ears'
// states and the LEDs as they stand.
struct EffectorFrame {
  std::array<std::int32_t, klopfdog::ers7::kJointCount> joint_urad{};
  std::array<bool, klopfdog::ers7::kJointCount> joint_commanded{};
  std::array<int, kEarCount> ear{};       // ojoint4_STATE0 / ojoint4_STATE1
  std::array<int, kLedCount> led{};       // intensity 0..255 (an LED2 is 0 or 255)
  std::array<int, kLedCount> led_mode{};  // oled3_MODE_A / oled3_MODE_B (face lights)
};

// Units in the sensor frames: joints micro-radians (OJointValue), accelerometer
// micro-m/s^2 (forward, left, up; +9.81e6 up at rest), IR distances micrometres,
// touch sensors raw AD (value and signal alike), switches oswitchON/oswitchOFF.
class OVirtualRobotComm {
 public:
  virtual ~OVirtualRobotComm() = default;
  // One 8 ms frame: plays `frame` as far as `power` allows (a limp joint has no
  // torque; an undriven one holds), then writes the resulting sample into entry
  // `sample` (0..3) of each primitive of `sensors`, whose entries (primitive ids,
  // offsets) the runtime has laid out. Both head IR sensors are written every frame;
  // the runtime applies their turns.
  virtual void play_frame(const EffectorFrame& frame, const PowerState& power,
                          OSensorFrameVectorData& sensors, int sample) = 0;
  // Writes the robot as it stands into entry `sample`, without playing a frame.
  virtual void write_sample(OSensorFrameVectorData& sensors, int sample) const = 0;
  // Writes a new camera image into the layers `image` lays out (H, M, L: Y, Cr, Cb
  // rows interleaved per image row, the last row the tag; C: CDT) when one is due;
  // false when it is not yet time. `field_counter` goes into each layer's tag row.
  virtual bool capture(OFbkImageVectorData& image, std::uint16_t field_counter) = 0;
};

}  // namespace openr_host

// Host only: the robot behind the stand-in. On an ERS-7, the system object
// OVirtualRobotComm delivers sensor frames and camera layers and plays joint
// commands; on the host it is this port, and the simulator implements it
// (sim/openr_port), so robot/ knows nothing of sim/.
#pragma once

#include <OPENR/ODataFormats.h>

#include <array>

#include "klopfdog/robot/ers7.hpp"

namespace openr_host {

// The ERS-7's primitives as the stand-in's robot design lists them.
enum class PrimitiveKind { kJoint, kSensor, kCamera };

enum class SensorChannel : int {
  kAccelForward = 0,
  kAccelLeft,
  kAccelUp,
  kChestIr,
  kHeadTouch,
  kBackFrontTouch,
  kBackMiddleTouch,
  kBackRearTouch,
  kChin,
  kHeadNearIr,
  kHeadFarIr,
  kPawLeftFront,
  kPawRightFront,
  kPawLeftBack,
  kPawRightBack,
  kCount
};
inline constexpr int kSensorChannelCount = static_cast<int>(SensorChannel::kCount);

struct PrimitiveInfo {
  const char* locator;
  PrimitiveKind kind;
  int index;  // the ers7::Joint, or the SensorChannel
};

// Nullptr for an id the design does not have.
const PrimitiveInfo* primitive_info(OPrimitiveID id);

// What the objects have switched on: the port must not move an unpowered joint.
struct PowerState {
  bool motor_power = false;
  std::array<bool, klopfdog::ers7::kJointCount> gain{};
  bool joint_driven(int joint) const { return motor_power && gain[static_cast<std::size_t>(joint)]; }
};

// Units in the sensor frames: joints micro-radians (OJointValue), accelerometer
// micro-m/s^2 (forward, left, up; +9.81e6 up at rest), IR distances micrometres,
// touch sensors raw AD, switches 0/1.
class OVirtualRobotComm {
 public:
  virtual ~OVirtualRobotComm() = default;
  // One 32 ms update: plays `commands` (four 8 ms frames; nullptr when none came in
  // time, so the joints hold) as far as `power` allows, and writes the four sensor
  // frames that result into `sensors`, whose entries (primitive ids, offsets) the
  // runtime has laid out.
  virtual void update(const OCommandVectorData* commands, const PowerState& power,
                      OSensorFrameVectorData& sensors) = 0;
  // Writes a new camera layer (layer H: Y, Cr, Cb rows interleaved) when one is due;
  // false when it is not yet time.
  virtual bool capture(OFbkImageVectorData& image) = 0;
};

}  // namespace openr_host

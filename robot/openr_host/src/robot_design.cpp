// The ERS-7's primitives, as OPENR::OpenPrimitive finds them: every CPC primitive
// locator of Sony's Model Information for ERS-7, appendix A.1 (joints, ears, LEDs,
// sensors, camera, speaker, microphones). An OPrimitiveID is the row's index.
#include <cstring>

#include "internal.hpp"

namespace openr_host {
namespace {
using K = PrimitiveKind;
using S = SensorChannel;
constexpr int ch(S s) { return static_cast<int>(s); }
constexpr PrimitiveInfo kDesign[] = {
    // The 18 servo joints in ers7::Joint order.
    {"PRM:/r2/c1-Joint2:21", K::kJoint, 0},
    {"PRM:/r2/c1/c2-Joint2:22", K::kJoint, 1},
    {"PRM:/r2/c1/c2/c3-Joint2:23", K::kJoint, 2},
    {"PRM:/r4/c1-Joint2:41", K::kJoint, 3},
    {"PRM:/r4/c1/c2-Joint2:42", K::kJoint, 4},
    {"PRM:/r4/c1/c2/c3-Joint2:43", K::kJoint, 5},
    {"PRM:/r3/c1-Joint2:31", K::kJoint, 6},
    {"PRM:/r3/c1/c2-Joint2:32", K::kJoint, 7},
    {"PRM:/r3/c1/c2/c3-Joint2:33", K::kJoint, 8},
    {"PRM:/r5/c1-Joint2:51", K::kJoint, 9},
    {"PRM:/r5/c1/c2-Joint2:52", K::kJoint, 10},
    {"PRM:/r5/c1/c2/c3-Joint2:53", K::kJoint, 11},
    {"PRM:/r1/c1-Joint2:11", K::kJoint, 12},
    {"PRM:/r1/c1/c2-Joint2:12", K::kJoint, 13},
    {"PRM:/r1/c1/c2/c3-Joint2:13", K::kJoint, 14},
    {"PRM:/r6/c1-Joint2:61", K::kJoint, 15},
    {"PRM:/r6/c2-Joint2:62", K::kJoint, 16},
    {"PRM:/r1/c1/c2/c3/c4-Joint2:14", K::kJoint, 17},
    // The sensors.
    {"PRM:/a1-Sensor:a1", K::kSensor, ch(S::kAccelForward)},
    {"PRM:/a2-Sensor:a2", K::kSensor, ch(S::kAccelLeft)},
    {"PRM:/a3-Sensor:a3", K::kSensor, ch(S::kAccelUp)},
    {"PRM:/p1-Sensor:p1", K::kSensor, ch(S::kChestIr)},
    {"PRM:/r1/c1/c2/c3/t1-Sensor:t1", K::kSensor, ch(S::kHeadTouch)},
    {"PRM:/t4-Sensor:t4", K::kSensor, ch(S::kBackFrontTouch)},
    {"PRM:/t3-Sensor:t3", K::kSensor, ch(S::kBackMiddleTouch)},
    {"PRM:/t2-Sensor:t2", K::kSensor, ch(S::kBackRearTouch)},
    {"PRM:/r1/c1/c2/c3/c4/s5-Sensor:s5", K::kSensor, ch(S::kChin)},
    {"PRM:/r1/c1/c2/c3/p1-Sensor:p1", K::kSensor, ch(S::kHeadNearIr)},
    {"PRM:/r1/c1/c2/c3/p2-Sensor:p2", K::kSensor, ch(S::kHeadFarIr)},
    {"PRM:/r2/c1/c2/c3/c4-Sensor:24", K::kSensor, ch(S::kPawLeftFront)},
    {"PRM:/r4/c1/c2/c3/c4-Sensor:44", K::kSensor, ch(S::kPawRightFront)},
    {"PRM:/r3/c1/c2/c3/c4-Sensor:34", K::kSensor, ch(S::kPawLeftBack)},
    {"PRM:/r5/c1/c2/c3/c4-Sensor:54", K::kSensor, ch(S::kPawRightBack)},
    {"PRM:/b1-Sensor:b1", K::kSensor, ch(S::kWirelessSwitch)},
    {"PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1", K::kCamera, 0},
    // The ears (Joint4), after everything the sensor vector carries.
    {"PRM:/r1/c1/c2/c3/e5-Joint4:15", K::kEar, 0},
    {"PRM:/r1/c1/c2/c3/e6-Joint4:16", K::kEar, 1},
    // LED2: head lights, mode indicator, wireless light.
    {"PRM:/r1/c1/c2/c3/l1-LED2:l1", K::kLed2, 0},
    {"PRM:/r1/c1/c2/c3/l2-LED2:l2", K::kLed2, 1},
    {"PRM:/r1/c1/c2/c3/l3-LED2:l3", K::kLed2, 2},
    {"PRM:/r1/c1/c2/c3/l4-LED2:l4", K::kLed2, 3},
    {"PRM:/r1/c1/c2/c3/l5-LED2:l5", K::kLed2, 4},
    {"PRM:/r1/c1/c2/c3/l6-LED2:l6", K::kLed2, 5},
    // LED3: face lights 1..14, then the back lights.
    {"PRM:/r1/c1/c2/c3/la-LED3:la", K::kLed3, 6},
    {"PRM:/r1/c1/c2/c3/lb-LED3:lb", K::kLed3, 7},
    {"PRM:/r1/c1/c2/c3/lc-LED3:lc", K::kLed3, 8},
    {"PRM:/r1/c1/c2/c3/ld-LED3:ld", K::kLed3, 9},
    {"PRM:/r1/c1/c2/c3/le-LED3:le", K::kLed3, 10},
    {"PRM:/r1/c1/c2/c3/lf-LED3:lf", K::kLed3, 11},
    {"PRM:/r1/c1/c2/c3/lg-LED3:lg", K::kLed3, 12},
    {"PRM:/r1/c1/c2/c3/lh-LED3:lh", K::kLed3, 13},
    {"PRM:/r1/c1/c2/c3/li-LED3:li", K::kLed3, 14},
    {"PRM:/r1/c1/c2/c3/lj-LED3:lj", K::kLed3, 15},
    {"PRM:/r1/c1/c2/c3/lk-LED3:lk", K::kLed3, 16},
    {"PRM:/r1/c1/c2/c3/ll-LED3:ll", K::kLed3, 17},
    {"PRM:/r1/c1/c2/c3/lm-LED3:lm", K::kLed3, 18},
    {"PRM:/r1/c1/c2/c3/ln-LED3:ln", K::kLed3, 19},
    {"PRM:/lu-LED3:lu", K::kLed3, 20},
    {"PRM:/lv-LED3:lv", K::kLed3, 21},
    {"PRM:/lw-LED3:lw", K::kLed3, 22},
    {"PRM:/lx-LED3:lx", K::kLed3, 23},
    {"PRM:/ly-LED3:ly", K::kLed3, 24},
    {"PRM:/lz-LED3:lz", K::kLed3, 25},
    {"PRM:/s1-Speaker:S1", K::kSpeaker, 0},
    {"PRM:/r1/c1/c2/c3/m1-Mic:M1", K::kMic, 0},
};
constexpr int kDesignCount = static_cast<int>(sizeof kDesign / sizeof kDesign[0]);
constexpr int kFirstEar = 35;
static_assert(kDesign[kFirstEar].kind == K::kEar, "the ears' rows");
}  // namespace

const PrimitiveInfo* primitive_info(OPrimitiveID id) {
  return id < static_cast<OPrimitiveID>(kDesignCount) ? &kDesign[id] : nullptr;
}

int design_count() { return kDesignCount; }

int find_primitive(const char* locator) {
  for (int i = 0; i < kDesignCount; ++i) {
    if (std::strcmp(kDesign[i].locator, locator) == 0) return i;
  }
  return -1;
}

const char* joint_locator(int joint) {
  return joint >= 0 && joint < klopfdog::ers7::kJointCount ? kDesign[joint].locator : nullptr;
}

// The type of a primitive's entry in the sensor vector, by the unit ODataFormats.h gives
// each type and Model Information for ERS-7 chapter 3 each sensor: joints odataJOINT_VALUE,
// the accelerometer odataACCELERATION (10^-6 m/s^2), the distance sensors odataLENGTH
// (10^-6 m), the paw, chin and wireless switches odataSWITCH; the touch sensors' AD value
// has no dimension.
ODataType sensor_data_type(const PrimitiveInfo& info) {
  if (info.kind == PrimitiveKind::kJoint) return odataJOINT_VALUE;
  if (info.kind != PrimitiveKind::kSensor) return odataUNDEF;
  switch (static_cast<SensorChannel>(info.index)) {
    case SensorChannel::kAccelForward:
    case SensorChannel::kAccelLeft:
    case SensorChannel::kAccelUp: return odataACCELERATION;
    case SensorChannel::kChestIr:
    case SensorChannel::kHeadNearIr:
    case SensorChannel::kHeadFarIr: return odataLENGTH;
    case SensorChannel::kChin:
    case SensorChannel::kPawLeftFront:
    case SensorChannel::kPawRightFront:
    case SensorChannel::kPawLeftBack:
    case SensorChannel::kPawRightBack:
    case SensorChannel::kWirelessSwitch: return odataSWITCH;
    default: return odataNO_DIMENSION;
  }
}

const char* ear_locator(int ear) {
  return ear >= 0 && ear < kEarCount ? kDesign[kFirstEar + ear].locator : nullptr;
}

}  // namespace openr_host

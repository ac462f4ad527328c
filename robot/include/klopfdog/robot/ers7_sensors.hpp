/* The ERS-7's sensors besides the joints and the camera, in the order of Sony's Model
 * Information for ERS-7 (appendix A.1): the one list that klopfdog's body object reads
 * them by (robot/openr) and that the host's stand-in numbers its sensor channels by
 * (robot/openr_host). C++98, so that the on-robot code can include it. */
#ifndef KLOPFDOG_ROBOT_ERS7_SENSORS_HPP
#define KLOPFDOG_ROBOT_ERS7_SENSORS_HPP

namespace klopfdog {
namespace ers7 {

enum Sensor {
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
  kPawLeftFront, /* the paws in ers7::Leg order */
  kPawRightFront,
  kPawLeftBack,
  kPawRightBack,
  kWirelessSwitch, /* last: the one sensor klopfdog's body object does not read */
  kSensorCount
};

}  // namespace ers7
}  // namespace klopfdog

#endif

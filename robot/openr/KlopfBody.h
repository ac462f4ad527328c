/* KlopfBody: klopfdog's on-robot OPEN-R object. Every 32 ms it takes the sensor
 * frame (four 8 ms samples) from OVirtualRobotComm, keeps the safety rules (start-up,
 * fall, pause, emergency stop, battery, temperature), runs the motion module and
 * the action semantics shared with the simulator, answers each of the effector's
 * Ready events with a joint-command buffer of four 8 ms frames, and trades frames,
 * camera layers, health and commands with the PC through the link (link.hpp).
 * docs/openr.md has the wiring and the sequences. C++98; no heap after DoStart. */
#ifndef KLOPFDOG_ROBOT_OPENR_KLOPFBODY_H
#define KLOPFDOG_ROBOT_OPENR_KLOPFBODY_H

#include <OPENR/ODataFormats.h>
#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/ObjcommEvent.h>
#include <OPENR/RCRegion.h>

#include "ant_link.hpp"
#include "def.h"
#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/ers7_sensors.hpp"
#include "klopfdog/robot/motion.hpp"
#include "link.hpp"
#include "safety.hpp"

namespace klopfdog {
namespace openr {

/* The sensors the object reads besides the joints: every one before the wireless LAN
 * switch, in ers7::Sensor order. */
const int kBodySensorCount = ers7::kWirelessSwitch;

extern const char* const kJointLocators[ers7::kJointCount];
extern const char* const kSensorLocators[kBodySensorCount];

const Port kLinkPort = 59100;

}  // namespace openr
}  // namespace klopfdog

namespace klopfdog {
namespace openr {
/* The round trips' clock: the system's time (MCOOP's GetSystemTime), on the dog as on the host. */
class SystemLinkClock : public LinkClock {
 public:
  virtual uint32_t now_us() const;
};
}  // namespace openr
}  // namespace klopfdog

class KlopfBody : public OObject {
 public:
  KlopfBody();

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void ReadyJoint(const OReadyEvent& event);
  void NotifySensor(const ONotifyEvent& event);
  void NotifyImage(const ONotifyEvent& event);
  void ListenCont(ANTENVMSG msg);
  void ReceiveCont(ANTENVMSG msg);
  void SendCont(ANTENVMSG msg);
  void CloseCont(ANTENVMSG msg);

  /* The link seam: the transport (and tests) take frames out and put commands in here. */
  klopfdog::openr::LinkMailbox& link() { return mailbox_; }
  const klopfdog::openr::AntLink& transport() const { return ant_link_; }
  klopfdog::openr::AntLink& transport() { return ant_link_; }
  /* Host only: the link settings every KlopfBody made after this uses, instead of the
   * memory stick's KLOPFDOG.CFG. */
  static void use_link_config(const klopfdog::openr::LinkConfig& config);
  klopfdog::openr::SafetyState state() const { return state_; }
  const klopfdog::actions::ActionExecutor& executor() const { return executor_; }
  long sensor_frames() const { return sensor_frames_; }
  long command_buffers() const { return command_buffers_; }

 private:
  enum { kCommandRegions = 4, kGainGroups = 6 };

  void open_primitives();
  void load_link_settings();
  void new_command_regions();
  void resolve_sensor_indices(OSensorFrameVectorData& vector);
  void read_samples(OSensorFrameVectorData& vector);
  void watch_power();
  void take_link_commands();
  void carry_out(const klopfdog::openr::LinkCommand& command);
  void watch_fall();
  void watch_link_silence();
  void step_safety();
  void begin_power_up(klopfdog::actions::Block reason);
  void enable_gain_group(int group);
  void disable_all_gains();
  void finish_getting_up();
  void enter(klopfdog::openr::SafetyState state);
  void send_commands();
  void next_targets(double targets[klopfdog::ers7::kJointCount]);
  RCRegion* find_free_region();
  void publish();
  void publish_health();
  klopfdog::openr::HealthReport health() const;
  void report_motion();
  void print_link_figures() const;

  OPrimitiveID joint_ids_[klopfdog::ers7::kJointCount];
  OPrimitiveID sensor_ids_[klopfdog::openr::kBodySensorCount];
  int joint_index_[klopfdog::ers7::kJointCount]; /* where each primitive sits in the sensor vector */
  int sensor_index_[klopfdog::openr::kBodySensorCount];
  bool indices_resolved_;
  RCRegion* regions_[kCommandRegions];
  MemoryRegionID region_ids_[kCommandRegions];

  klopfdog::motion::MotionGenerator motion_;
  klopfdog::actions::ActionExecutor executor_;
  klopfdog::openr::FallDetector fall_;
  klopfdog::openr::PowerLimits limits_;
  klopfdog::openr::SafetyState state_;
  klopfdog::openr::SafetyState state_before_stop_;
  klopfdog::actions::Block restart_block_;
  int gain_group_;

  klopfdog::openr::LinkSensorFrame frame_;
  double measured_[klopfdog::ers7::kJointCount];
  double held_[klopfdog::ers7::kJointCount];
  double ramp_[klopfdog::ers7::kJointCount];
  double ramp_target_[klopfdog::ers7::kJointCount];
  klopfdog::motion::KeyPose getting_up_to_;

  bool motor_power_;
  bool paused_;
  bool battery_low_;
  bool battery_critical_;
  bool over_temperature_;
  int battery_percent_;
  double temperature_c_;
  bool link_heard_;
  bool link_silent_;
  long last_link_frame_;
  long sensor_frames_;
  long command_buffers_;
  long underruns_;
  bool health_dirty_;

  klopfdog::openr::LinkConfig link_config_;
  klopfdog::openr::LinkMailbox mailbox_;
  klopfdog::openr::LinkPort* link_;
  klopfdog::openr::AntLink ant_link_;
  klopfdog::openr::SystemLinkClock clock_;
  uint32_t started_us_; /* DoStart, on clock_ */
  /* What the last "motion" line said (link config report_motion). */
  klopfdog::actions::Action reported_action_;
  bool reported_walking_;
  klopfdog::openr::SafetyState reported_state_;
};

#endif

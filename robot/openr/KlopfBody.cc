#include "KlopfBody.h"

#include <MCOOP.h>
#include <OPENR/OFbkImage.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>
#include <string.h>

#include "entry.h"

using namespace klopfdog;
using namespace klopfdog::openr;

namespace klopfdog {
namespace openr {

/* ers7::Joint order; legs r2 left front, r4 right front, r3 left back, r5 right back. */
const char* const kJointLocators[ers7::kJointCount] = {
    "PRM:/r2/c1-Joint2:21", "PRM:/r2/c1/c2-Joint2:22", "PRM:/r2/c1/c2/c3-Joint2:23",
    "PRM:/r4/c1-Joint2:41", "PRM:/r4/c1/c2-Joint2:42", "PRM:/r4/c1/c2/c3-Joint2:43",
    "PRM:/r3/c1-Joint2:31", "PRM:/r3/c1/c2-Joint2:32", "PRM:/r3/c1/c2/c3-Joint2:33",
    "PRM:/r5/c1-Joint2:51", "PRM:/r5/c1/c2-Joint2:52", "PRM:/r5/c1/c2/c3-Joint2:53",
    "PRM:/r1/c1-Joint2:11", "PRM:/r1/c1/c2-Joint2:12", "PRM:/r1/c1/c2/c3-Joint2:13",
    "PRM:/r6/c1-Joint2:61", "PRM:/r6/c2-Joint2:62",    "PRM:/r1/c1/c2/c3/c4-Joint2:14"};

const char* const kSensorLocators[kBodySensorCount] = {"PRM:/a1-Sensor:a1",
                                                       "PRM:/a2-Sensor:a2",
                                                       "PRM:/a3-Sensor:a3",
                                                       "PRM:/p1-Sensor:p1",
                                                       "PRM:/r1/c1/c2/c3/t1-Sensor:t1",
                                                       "PRM:/t4-Sensor:t4",
                                                       "PRM:/t3-Sensor:t3",
                                                       "PRM:/t2-Sensor:t2",
                                                       "PRM:/r1/c1/c2/c3/c4/s5-Sensor:s5",
                                                       "PRM:/r1/c1/c2/c3/p1-Sensor:p1",
                                                       "PRM:/r1/c1/c2/c3/p2-Sensor:p2",
                                                       "PRM:/r2/c1/c2/c3/c4-Sensor:24",
                                                       "PRM:/r4/c1/c2/c3/c4-Sensor:44",
                                                       "PRM:/r3/c1/c2/c3/c4-Sensor:34",
                                                       "PRM:/r5/c1/c2/c3/c4-Sensor:54"};

}  // namespace openr
}  // namespace klopfdog

namespace {

/* PID gains per joint (P, I, D) and the shifts, the ERS-7 values Tekkotsu uses. */
struct Gain {
  word p, i, d;
};
const Gain kGains[ers7::kJointCount] = {
    {0x16, 0x04, 0x08}, {0x14, 0x04, 0x06}, {0x23, 0x04, 0x05}, {0x16, 0x04, 0x08}, {0x14, 0x04, 0x06},
    {0x23, 0x04, 0x05}, {0x16, 0x04, 0x08}, {0x14, 0x04, 0x06}, {0x23, 0x04, 0x05}, {0x16, 0x04, 0x08},
    {0x14, 0x04, 0x06}, {0x23, 0x04, 0x05}, {0x0A, 0x08, 0x0C}, {0x0D, 0x08, 0x0B}, {0x10, 0x08, 0x0C},
    {0x0A, 0x00, 0x18}, {0x07, 0x00, 0x11}, {0x0E, 0x08, 0x10}};
const word kPShift = 0x0E, kIShift = 0x02, kDShift = 0x0F;

/* Gains go on one group per 32 ms, the weight-bearing legs first, so that each
 * servo engages on a command that holds the angle it is at. */
const int kGroupFirst[] = {0, 3, 6, 9, 12, 15};
const int kGroupEnd[] = {3, 6, 9, 12, 15, 18};

const double kMicro = 1.0e6;
const double kRampStepRad = 0.015; /* per 8 ms: 1.9 rad/s, gentle for a dog getting up */
/* Sensor frames come from the hardware every 32 ms: the robot's wall clock. A command is
 * taken at the first frame after it arrived (up to 32 ms later), so 14 frames (448 ms)
 * from there halt the dog 448..480 ms after the last valid frame: always within 500 ms. */
const long kLinkSilenceFrames = 14;
const long kHealthEveryFrames = 8; /* a health report every 256 ms, and on every change */

}  // namespace

KlopfBody::KlopfBody()
    : indices_resolved_(false),
      motion_(motion::kStand),
      executor_(motion_),
      limits_(default_power_limits()),
      state_(kWaitingForPose),
      state_before_stop_(kWaitingForPose),
      restart_block_(actions::kNotRunning),
      gain_group_(0),
      getting_up_to_(motion::kPoseStand),
      motor_power_(false),
      paused_(false),
      battery_low_(false),
      battery_critical_(false),
      over_temperature_(false),
      battery_percent_(100),
      temperature_c_(0.0),
      link_heard_(false),
      link_silent_(false),
      last_link_frame_(0),
      sensor_frames_(0),
      command_buffers_(0),
      underruns_(0),
      health_dirty_(true),
      link_(&mailbox_),
      ant_link_(mailbox_),
      started_us_(0),
      reported_action_(actions::kActionCount),
      reported_walking_(false),
      reported_state_(kSafetyStateCount) {
  for (int i = 0; i < numOfSubject; ++i) subject[i] = 0;
  for (int i = 0; i < numOfObserver; ++i) observer[i] = 0;
  for (int i = 0; i < kCommandRegions; ++i) regions_[i] = 0;
  memset(&frame_, 0, sizeof frame_);
  memset(measured_, 0, sizeof measured_);
  memset(held_, 0, sizeof held_);
  memset(ramp_, 0, sizeof ramp_);
  memset(ramp_target_, 0, sizeof ramp_target_);
}

/* ---- lifecycle ---- */

OStatus KlopfBody::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  open_primitives();
  new_command_regions();
  load_link_settings();
  executor_.set_block(actions::kNotRunning);
  return oSUCCESS;
}

OStatus KlopfBody::DoStart(const OSystemEvent&) {
  enter(kWaitingForPose);
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  AntLink::Entries entries;
  entries.listen = Extra_Entry[entryListenCont];
  entries.receive = Extra_Entry[entryReceiveCont];
  entries.send = Extra_Entry[entrySendCont];
  entries.close = Extra_Entry[entryCloseCont];
  ant_link_.set_clock(&clock_);
  started_us_ = clock_.now_us();
  if (!ant_link_.start(myOID_, entries, kLinkPort, link_config_))
    OSYSLOG1((osyslogWARNING, "klopfdog: no link to the PC"));
  return oSUCCESS;
}

OStatus KlopfBody::DoStop(const OSystemEvent&) {
  /* Stopping objects means the system is shutting down: let the dog go limp. */
  disable_all_gains();
  OPENR::SetMotorPower(opowerOFF);
  motor_power_ = false;
  executor_.set_block(actions::kNotRunning);
  ant_link_.stop();
  print_link_figures();
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus KlopfBody::DoDestroy(const OSystemEvent&) {
  for (int i = 0; i < kCommandRegions; ++i) {
    if (regions_[i] == 0) continue;
    regions_[i]->RemoveReference();
    regions_[i] = 0;
    OPENR::DeleteCommandVectorData(region_ids_[i]);
  }
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

/* The host (emulator, tests) hands the link's settings over before boot; the dog reads its memory stick. */
namespace {
bool host_link_config_given = false;
LinkConfig host_link_config;
}  // namespace

void KlopfBody::use_link_config(const LinkConfig& config) {
  host_link_config = config;
  host_link_config_given = true;
}

void KlopfBody::load_link_settings() {
  if (host_link_config_given) {
    link_config_ = host_link_config;
    return;
  }
  char error[96];
  link_config_ = default_link_config();
  if (!load_link_config(kLinkConfigPath, &link_config_, error, sizeof error)) {
    OSYSLOG1((osyslogERROR, "klopfdog: link configuration: %s", error));
  }
}

void KlopfBody::open_primitives() {
  for (int j = 0; j < ers7::kJointCount; ++j) {
    if (OPENR::OpenPrimitive(kJointLocators[j], &joint_ids_[j]) != oSUCCESS) {
      OSYSLOG1((osyslogERROR, "klopfdog: cannot open %s", kJointLocators[j]));
      joint_ids_[j] = oprimitiveID_UNDEF;
    }
  }
  for (int s = 0; s < kBodySensorCount; ++s) {
    if (OPENR::OpenPrimitive(kSensorLocators[s], &sensor_ids_[s]) != oSUCCESS) {
      OSYSLOG1((osyslogERROR, "klopfdog: cannot open %s", kSensorLocators[s]));
      sensor_ids_[s] = oprimitiveID_UNDEF;
    }
  }
}

void KlopfBody::new_command_regions() {
  for (int i = 0; i < kCommandRegions; ++i) {
    OCommandVectorData* vector = 0;
    if (OPENR::NewCommandVectorData(ers7::kJointCount, &region_ids_[i], &vector) != oSUCCESS) {
      OSYSLOG1((osyslogERROR, "klopfdog: no memory for joint commands"));
      continue;
    }
    regions_[i] =
        new RCRegion(vector->vectorInfo.memRegionID, static_cast<offset_t>(vector->vectorInfo.offset), vector,
                     vector->vectorInfo.totalSize);
    vector->SetNumData(ers7::kJointCount);
    for (int j = 0; j < ers7::kJointCount; ++j) {
      vector->GetInfo(j)->Set(odataJOINT_COMMAND2, joint_ids_[j], ers7::kFramesPerUpdate);
    }
  }
}

/* ---- the sensor frame ---- */

void KlopfBody::resolve_sensor_indices(OSensorFrameVectorData& vector) {
  for (int j = 0; j < ers7::kJointCount; ++j) joint_index_[j] = -1;
  for (int s = 0; s < kBodySensorCount; ++s) sensor_index_[s] = -1;
  for (int i = 0; i < static_cast<int>(vector.vectorInfo.numData); ++i) {
    const OPrimitiveID id = vector.GetInfo(i)->primitiveID;
    for (int j = 0; j < ers7::kJointCount; ++j) {
      if (joint_ids_[j] == id) joint_index_[j] = i;
    }
    for (int s = 0; s < kBodySensorCount; ++s) {
      if (sensor_ids_[s] == id) sensor_index_[s] = i;
    }
  }
  indices_resolved_ = true;
}

void KlopfBody::read_samples(OSensorFrameVectorData& vector) {
  const int first = joint_index_[0] >= 0 ? joint_index_[0] : 0;
  frame_.frame_number = vector.GetInfo(first)->frameNumber;
  frame_.sample_count = ers7::kFramesPerUpdate;
  for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
    LinkSample& sample = frame_.samples[k];
    for (int j = 0; j < ers7::kJointCount; ++j) {
      const int at = joint_index_[j];
      sample.joint_urad[j] =
          at < 0 ? 0 : reinterpret_cast<const OJointValue*>(vector.GetData(at)->frame)[k].value;
    }
    slongword value[kBodySensorCount];
    for (int s = 0; s < kBodySensorCount; ++s) {
      value[s] = sensor_index_[s] < 0 ? 0 : vector.GetData(sensor_index_[s])->frame[k].value;
    }
    sample.accel_um_s2[0] = value[ers7::kAccelForward];
    sample.accel_um_s2[1] = value[ers7::kAccelLeft];
    sample.accel_um_s2[2] = value[ers7::kAccelUp];
    sample.head_touch = value[ers7::kHeadTouch];
    sample.back_front_touch = value[ers7::kBackFrontTouch];
    sample.back_middle_touch = value[ers7::kBackMiddleTouch];
    sample.back_rear_touch = value[ers7::kBackRearTouch];
    sample.chin = value[ers7::kChin];
    for (int leg = 0; leg < ers7::kLegCount; ++leg) sample.paw[leg] = value[ers7::kPawLeftFront + leg];
    sample.chest_um = value[ers7::kChestIr];
    sample.head_near_um = value[ers7::kHeadNearIr];
    sample.head_far_um = value[ers7::kHeadFarIr];
  }
  const LinkSample& latest = frame_.samples[ers7::kFramesPerUpdate - 1];
  for (int j = 0; j < ers7::kJointCount; ++j) measured_[j] = latest.joint_urad[j] / kMicro;
}

void KlopfBody::NotifySensor(const ONotifyEvent& event) {
  /* The SDK's GetInfo and GetData are non-const: the vector is taken as the samples do. */
  OSensorFrameVectorData* vector =
      const_cast<OSensorFrameVectorData*>(static_cast<const OSensorFrameVectorData*>(event.Data(0)));
  if (!indices_resolved_) resolve_sensor_indices(*vector);
  read_samples(*vector);
  ++sensor_frames_;
  watch_power();
  take_link_commands();
  watch_fall();
  watch_link_silence();
  step_safety();
  publish();
  ant_link_.pump();
  observer[event.ObsIndex()]->AssertReady();
  /* At start-up, and after a Ready we could not answer, the effector is still waiting. */
  if (subject[sbjJoint]->IsReady()) send_commands();
  report_motion();
}

void KlopfBody::NotifyImage(const ONotifyEvent& event) {
  OFbkImageVectorData* vector =
      const_cast<OFbkImageVectorData*>(static_cast<const OFbkImageVectorData*>(event.Data(0)));
  OFbkImageInfo* info = vector->GetInfo(ofbkimageLAYER_H);
  byte* data = vector->GetData(ofbkimageLAYER_H);
  const OFbkImage y(info, data, ofbkimageBAND_Y);
  const OFbkImage cr(info, data, ofbkimageBAND_Cr);
  const OFbkImage cb(info, data, ofbkimageBAND_Cb);
  CameraLayer layer;
  layer.frame_number = info->frameNumber;
  layer.width = y.Width();
  layer.height = y.Height() - 1; /* the last row is the tag (FieldCounter), not pixels */
  layer.row_stride = y.Width() + y.Skip();
  layer.y = y.Pointer();
  layer.cr = cr.Pointer();
  layer.cb = cb.Pointer();
  link_->on_camera_layer(layer);
  observer[event.ObsIndex()]->AssertReady();
}

/* ---- safety ---- */

void KlopfBody::watch_power() {
  OPowerStatus status;
  if (OPENR::GetPowerStatus(&status) != oSUCCESS) return;
  const bool paused = (status.robotStatus & orsbPAUSE) != 0;
  const int percent = status.remainingCapacity;
  /* OPowerStatus.temperature is in units of 0.1 K (Level2 Reference Guide, GetPowerStatus). */
  const double celsius = status.temperature / 10.0 - 273.15;
  const bool low =
      percent < limits_.battery_low_percent || (status.robotStatus & orsbBATTERY_CAPACITY_LOW) != 0;
  const bool critical = percent < limits_.battery_critical_percent;
  const bool hot =
      celsius >= limits_.over_temperature_c || (status.robotStatus & orsbBATTERY_OVER_TEMP_DISCHARGING) != 0;
  if (low != battery_low_ || critical != battery_critical_ || hot != over_temperature_ || paused != paused_) {
    health_dirty_ = true;
  }
  battery_low_ = low;
  battery_critical_ = critical;
  over_temperature_ = hot;
  battery_percent_ = percent;
  temperature_c_ = celsius;
  if (paused && !paused_) {
    /* The button has cut motor power in hardware. Keep it off ourselves, so that
     * releasing the button brings the dog back only through the power-up sequence. */
    OSYSLOG1((osyslogINFO, "klopfdog: paused by the chest button"));
    OPENR::SetMotorPower(opowerOFF);
    motor_power_ = false;
    disable_all_gains();
    executor_.set_block(actions::kPaused);
    enter(kPausedByButton);
  } else if (!paused && paused_) {
    OSYSLOG1((osyslogINFO, "klopfdog: pause released; powering up"));
    begin_power_up(actions::kPaused);
  }
  paused_ = paused;
}

void KlopfBody::take_link_commands() {
  LinkCommand command;
  while (link_->next_command(&command)) {
    link_heard_ = true;
    last_link_frame_ = sensor_frames_;
    if (link_silent_) health_dirty_ = true;
    link_silent_ = false;
    carry_out(command);
  }
}

void KlopfBody::carry_out(const LinkCommand& command) {
  switch (command.kind) {
    case kCommandAction: executor_.command(command.action); break;
    case kCommandEmergencyStop:
      if (state_ == kEmergencyStopped || state_ == kPausedByButton || state_ == kFallen) break;
      /* Halt at once: held_ is the last target sent, so the next buffer holds it
       * (before start-up has sent anything, the pose the dog is in). */
      if (state_ == kWaitingForPose) memcpy(held_, measured_, sizeof held_);
      state_before_stop_ = state_;
      executor_.set_block(actions::kEmergencyStop);
      enter(kEmergencyStopped);
      break;
    case kCommandResume:
      if (state_ == kEmergencyStopped) {
        if (state_before_stop_ == kRunning) {
          executor_.set_block(actions::kNotBlocked);
          enter(kRunning);
        } else {
          begin_power_up(actions::kEmergencyStop);
        }
      } else if (state_ == kFallen && fall_.upright_again()) {
        begin_power_up(actions::kFallen);
      }
      break;
    case kCommandHeartbeat: break;
  }
}

void KlopfBody::watch_fall() {
  for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
    const LinkSample& s = frame_.samples[k];
    fall_.add_sample(s.accel_um_s2[0] / kMicro, s.accel_um_s2[1] / kMicro, s.accel_um_s2[2] / kMicro);
  }
  const bool powered_state = state_ == kRunning || state_ == kGettingUp || state_ == kPoweringUp ||
                             state_ == kEmergencyStopped || state_ == kHaltedForPower;
  if (fall_.fallen() && powered_state) {
    OSYSLOG1((osyslogWARNING, "klopfdog: fall detected; joint gains off"));
    disable_all_gains();
    executor_.set_block(actions::kFallen);
    enter(kFallen);
  }
}

void KlopfBody::watch_link_silence() {
  /* A PC that went away (its session ended) is silent at once; a quiet one after 448..480 ms. */
  const bool lost = ant_link_.take_session_lost();
  if (!link_heard_ || link_silent_ || (!lost && sensor_frames_ - last_link_frame_ < kLinkSilenceFrames))
    return;
  /* The PC has gone quiet: nobody is watching, so stop walking (the dog stands). */
  link_silent_ = true;
  health_dirty_ = true;
  /* Only a running dog moves; in any other state the stop would just be refused. */
  if (state_ == kRunning) executor_.command(actions::kStop);
}

void KlopfBody::step_safety() {
  switch (state_) {
    case kWaitingForPose: begin_power_up(actions::kNotRunning); break;
    case kPoweringUp:
      if (gain_group_ < kGainGroups) {
        enable_gain_group(gain_group_++);
      } else {
        memcpy(ramp_, held_, sizeof ramp_);
        getting_up_to_ = nearest_key_pose(held_);
        const motion::Pose target = motion::key_pose(getting_up_to_);
        memcpy(ramp_target_, target.joints, sizeof ramp_target_);
        enter(kGettingUp);
      }
      break;
    case kFallen:
    case kPausedByButton:
      /* Limp or unpowered: follow the body, so that power comes back without a jump. */
      memcpy(held_, measured_, sizeof held_);
      break;
    case kRunning:
      if (battery_critical_ || over_temperature_) {
        OSYSLOG1((osyslogWARNING, "klopfdog: battery or temperature critical; sitting down"));
        executor_.command(actions::kSit);
        enter(kHaltedForPower);
      }
      break;
    case kHaltedForPower:
      if (!battery_critical_ && !over_temperature_) {
        executor_.set_block(actions::kNotBlocked);
        enter(kRunning);
      } else if (executor_.finished() && executor_.block() == actions::kNotBlocked) {
        executor_.set_block(actions::kNotRunning);
      }
      break;
    default: break;
  }
}

/* Motor power first, then the gains group by group (step_safety), while every
 * command holds the joints where they were found; then getting up. */
void KlopfBody::begin_power_up(actions::Block reason) {
  restart_block_ = reason;
  executor_.set_block(reason);
  memcpy(held_, measured_, sizeof held_);
  fall_.reset();
  OPENR::SetMotorPower(opowerON);
  motor_power_ = true;
  gain_group_ = 0;
  enter(kPoweringUp);
}

void KlopfBody::enable_gain_group(int group) {
  for (int j = kGroupFirst[group]; j < kGroupEnd[group]; ++j) {
    if (joint_ids_[j] == oprimitiveID_UNDEF) continue;
    /* Enable first: SetJointGain on a disabled gain sets nothing (oGAIN_DISABLED), and an
     * enabled gain reaches the servo only through SetJointGain (Level2 Reference Guide). */
    OPENR::EnableJointGain(joint_ids_[j]);
    OPENR::SetJointGain(joint_ids_[j], kGains[j].p, kGains[j].i, kGains[j].d, kPShift, kIShift, kDShift);
  }
}

void KlopfBody::disable_all_gains() {
  for (int j = 0; j < ers7::kJointCount; ++j) {
    if (joint_ids_[j] != oprimitiveID_UNDEF) OPENR::DisableJointGain(joint_ids_[j]);
  }
}

/* The ramp has reached a key pose: the motion module takes over from it and stands up. */
void KlopfBody::finish_getting_up() {
  motion_ = motion::MotionGenerator(motion_holding(getting_up_to_));
  executor_ = actions::ActionExecutor(motion_);
  executor_.command(actions::kStand);
  enter(kRunning);
}

void KlopfBody::enter(SafetyState state) {
  if (state != state_) health_dirty_ = true;
  state_ = state;
}

/* ---- joint commands ---- */

void KlopfBody::ReadyJoint(const OReadyEvent& event) {
  if (event.IsAssert()) send_commands();
}

RCRegion* KlopfBody::find_free_region() {
  for (int i = 0; i < kCommandRegions; ++i) {
    if (regions_[i] != 0 && regions_[i]->NumberOfReference() == 1) return regions_[i];
  }
  return 0;
}

void KlopfBody::send_commands() {
  if (state_ == kWaitingForPose) return; /* nothing to hold yet */
  RCRegion* region = find_free_region();
  if (region == 0) {
    ++underruns_;
    return;
  }
  OCommandVectorData* vector = reinterpret_cast<OCommandVectorData*>(region->Base());
  for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
    double targets[ers7::kJointCount];
    next_targets(targets);
    for (int j = 0; j < ers7::kJointCount; ++j) {
      OJointCommandValue2* values = reinterpret_cast<OJointCommandValue2*>(vector->GetData(j)->value);
      values[k].value = static_cast<slongword>(targets[j] * kMicro);
    }
  }
  subject[sbjJoint]->SetData(region);
  subject[sbjJoint]->NotifyObservers();
  ++command_buffers_;
  report_motion();
}

void KlopfBody::next_targets(double targets[ers7::kJointCount]) {
  if (state_ == kRunning || state_ == kHaltedForPower) {
    executor_.next_frame(targets);
    memcpy(held_, targets, sizeof held_);
    return;
  }
  if (state_ == kGettingUp) {
    if (ramp_toward(ramp_, ramp_target_, kRampStepRad)) finish_getting_up();
    memcpy(held_, ramp_, sizeof held_);
  }
  memcpy(targets, held_, sizeof held_);
}

/* ---- what the link gets ---- */

HealthReport KlopfBody::health() const {
  HealthReport report;
  report.frame_number = frame_.frame_number;
  report.state = state_;
  report.motor_power = motor_power_;
  report.paused = state_ == kPausedByButton;
  report.fallen = state_ == kFallen;
  report.emergency_stop = state_ == kEmergencyStopped;
  report.battery_low = battery_low_;
  report.over_temperature = over_temperature_;
  report.link_silent = link_silent_;
  report.battery_percent = battery_percent_;
  report.temperature_c = temperature_c_;
  report.command_underruns = underruns_;
  return report;
}

void KlopfBody::publish() {
  frame_.action = executor_.current();
  frame_.action_finished = executor_.finished();
  frame_.key_pose = executor_.motion().last_key_pose();
  frame_.walking = executor_.motion().walking();
  frame_.settled = executor_.motion().settled();
  frame_.state = state_;
  link_->on_sensor_frame(frame_);
  actions::ActionEvent event;
  while (executor_.pop_event(&event)) link_->on_action_event(event);
  if (health_dirty_ || sensor_frames_ % kHealthEveryFrames == 0) publish_health();
}

void KlopfBody::publish_health() {
  link_->on_health(health());
  health_dirty_ = false;
}

void KlopfBody::ListenCont(ANTENVMSG msg) { ant_link_.on_listen(msg); }
void KlopfBody::ReceiveCont(ANTENVMSG msg) { ant_link_.on_receive(msg); }
void KlopfBody::SendCont(ANTENVMSG msg) { ant_link_.on_send(msg); }
void KlopfBody::CloseCont(ANTENVMSG msg) { ant_link_.on_close(msg); }

/* ---- the console ---- */

uint32_t SystemLinkClock::now_us() const {
  SystemTime time;
  GetSystemTime(&time);
  return static_cast<uint32_t>(time.seconds * 1000000u + time.useconds);
}

/* "motion t_us=... action=... walking=... state=..." whenever one of them changed
 * (KLOPFDOG.CFG's report_motion): a test times the watchdog by it. */
void KlopfBody::report_motion() {
  if (!link_config_.report_motion) return;
  const actions::Action action = executor_.current();
  const bool walking = executor_.motion().walking();
  if (action == reported_action_ && walking == reported_walking_ && state_ == reported_state_) return;
  reported_action_ = action;
  reported_walking_ = walking;
  reported_state_ = state_;
  SystemTime now;
  GetSystemTime(&now);
  /* Seconds, then the microseconds in six digits: the time in us without 64-bit arithmetic. */
  OSYSPRINT(("motion t_us=%lu%06lu action=%s walking=%d state=%s\n", static_cast<unsigned long>(now.seconds),
             static_cast<unsigned long>(now.useconds), actions::action_name(action), walking ? 1 : 0,
             safety_state_name(state_)));
}

namespace {
/* A quantile of the round trips (ms), from the link's 0.1 ms histogram. */
double round_trip_quantile(const RoundTripStats& s, double q) {
  long seen = 0;
  for (int i = 0; i < RoundTripStats::kBuckets; ++i) {
    seen += s.histogram[i];
    if (seen > 0 && seen >= q * static_cast<double>(s.count))
      return (i + 0.5) * static_cast<int>(RoundTripStats::kBucketUs) / 1000.0;
  }
  return 0.0;
}
}  // namespace

/* At DoStop: the link's counts and the sensor-frame-to-command round trips. */
void KlopfBody::print_link_figures() const {
  const double seconds = (clock_.now_us() - started_us_) / 1.0e6;
  const double per_s = seconds > 1.0e-3 ? 1.0 / seconds : 0.0;
  const AntLink& link = ant_link_;
  OSYSPRINT(
      ("link: sessions %ld, bytes sent %ld (%.0f B/s, %.2f Mbit/s), camera images %ld, rejected: "
       "malformed %ld, crc %ld, unauthenticated %ld, replayed %ld, invalid %ld\n",
       link.sessions(), link.bytes_sent(), link.bytes_sent() * per_s, link.bytes_sent() * 8e-6 * per_s,
       link.camera_images_sent(), link.rejected(kRejectMalformed), link.rejected(kRejectCrc),
       link.rejected(kRejectUnauthenticated), link.rejected(kRejectReplayed), link.rejected(kRejectInvalid)));
  const RoundTripStats& r = link.round_trips();
  if (r.count > 0) {
    OSYSPRINT(
        ("sensor frame to action command round trip: %ld commands, min %.2f ms, median %.2f ms, p99 %.2f "
         "ms, max %.2f ms\n",
         r.count, r.min_us / 1000.0, round_trip_quantile(r, 0.5), round_trip_quantile(r, 0.99),
         r.max_us / 1000.0));
  }
}

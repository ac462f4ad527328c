/* The seam between klopfdog's on-robot objects and "the link" to the PC: what the
 * body object hands out every 32 ms (the sensor frame with its four 8 ms samples,
 * camera layers, health, action events) and what it takes in (action commands,
 * emergency stop, resume, heartbeats).
 *
 * LinkPort is the interface the body object talks to; LinkMailbox is its
 * allocation-free implementation (fixed rings, owned by the object), whose far side
 * is drained and filled by a transport: here the authenticated Wi-Fi protocol over ANT
 * (ant_link.hpp, docs/protocol.md), and in tests the test itself. C++98, no heap. */
#ifndef KLOPFDOG_ROBOT_OPENR_LINK_HPP
#define KLOPFDOG_ROBOT_OPENR_LINK_HPP

#include <stdint.h>

#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/ers7.hpp"

namespace klopfdog {
namespace openr {

/* One 8 ms sample in the robot's own units, as OPEN-R reports them. */
struct LinkSample {
  int32_t joint_urad[ers7::kJointCount]; /* ers7::Joint order */
  int32_t accel_um_s2[3];                /* forward, left, up (specific force: +9.81e6 up at rest) */
  int32_t head_touch, back_front_touch, back_middle_touch, back_rear_touch; /* raw AD */
  int32_t chin;                                                             /* 0 or 1 */
  int32_t paw[ers7::kLegCount];                                             /* 0 or 1, ers7::Leg order */
  int32_t chest_um, head_near_um, head_far_um;                              /* IR distances, micrometres */
};

enum SafetyState {
  kWaitingForPose = 0, /* started; no sensor frame yet */
  kPoweringUp,         /* motor power and joint gains going on, joints held where they are */
  kGettingUp,          /* moving from the pose the dog was found in to the nearest key pose */
  kRunning,            /* actions are carried out */
  kPausedByButton,     /* the chest button cut motor power */
  kFallen,             /* fall detected: gains off, waiting for resume */
  kEmergencyStopped,   /* frozen in place, power on, waiting for resume */
  kHaltedForPower,     /* battery critical or too hot: sitting, refusing actions */
  kSafetyStateCount
};

const char* safety_state_name(SafetyState state);

struct LinkSensorFrame {
  uint32_t frame_number; /* the robot's 8 ms frame number of samples[0] */
  int sample_count;      /* 4 */
  LinkSample samples[ers7::kFramesPerUpdate];
  actions::Action action; /* being carried out */
  bool action_finished;
  int key_pose; /* motion::KeyPose last passed */
  bool walking;
  bool settled; /* the motion module has reached its pose */
  SafetyState state;
};

/* A camera layer, valid only during the call: three planes of one size. */
struct CameraLayer {
  uint32_t frame_number;
  int width, height;
  int row_stride; /* bytes from one row of a plane to the next */
  const uint8_t* y;
  const uint8_t* cr;
  const uint8_t* cb;
};

/* The layer averaged down by `scale` (1, 2 or 4) into `out`: the Y, Cr and Cb planes of
 * (width / scale) x (height / scale) pixels back to back, each pixel the rounded mean of
 * its scale x scale block. Returns the bytes written (3 planes). */
int scale_camera_layer(const CameraLayer& layer, int scale, uint8_t* out);

struct HealthReport {
  uint32_t frame_number;
  SafetyState state;
  bool motor_power;
  bool paused;
  bool fallen;
  bool emergency_stop;
  bool battery_low;
  bool over_temperature;
  bool link_silent;
  int battery_percent;
  double temperature_c;
  long command_underruns; /* Ready events the object could not answer at once */
};

enum LinkCommandKind { kCommandAction = 0, kCommandEmergencyStop, kCommandResume, kCommandHeartbeat };

struct LinkCommand {
  LinkCommandKind kind;
  actions::Action action; /* for kCommandAction */
};

class LinkPort {
 public:
  virtual ~LinkPort() {}
  virtual void on_sensor_frame(const LinkSensorFrame& frame) = 0;
  virtual void on_camera_layer(const CameraLayer& layer) = 0;
  virtual void on_health(const HealthReport& report) = 0;
  virtual void on_action_event(const actions::ActionEvent& event) = 0;
  /* The next command from the PC, oldest first; false when there is none. */
  virtual bool next_command(LinkCommand* command) = 0;
};

/* A fixed ring; a full ring drops its oldest entry and counts it. */
template <typename T, int N>
class Ring {
 public:
  Ring() : head_(0), count_(0), dropped_(0) {}
  void push(const T& item) {
    if (count_ == N) {
      head_ = (head_ + 1) % N;
      --count_;
      ++dropped_;
    }
    items_[(head_ + count_) % N] = item;
    ++count_;
  }
  bool pop(T* item) {
    if (count_ == 0) return false;
    *item = items_[head_];
    head_ = (head_ + 1) % N;
    --count_;
    return true;
  }
  int size() const { return count_; }
  long dropped() const { return dropped_; }
  void clear() { head_ = count_ = 0; }

 private:
  T items_[N];
  int head_;
  int count_;
  long dropped_;
};

class LinkMailbox : public LinkPort {
 public:
  enum { kFrameCapacity = 8, kEventCapacity = 32, kCommandCapacity = 32 };
  enum { kMaxCameraBytes = ers7::kCameraWidth * ers7::kCameraHeight };

  LinkMailbox();

  /* The object's side (LinkPort). */
  void on_sensor_frame(const LinkSensorFrame& frame);
  void on_camera_layer(const CameraLayer& layer);
  void on_health(const HealthReport& report);
  void on_action_event(const actions::ActionEvent& event);
  bool next_command(LinkCommand* command);

  /* The far side: a transport, or a test. */
  void post_command(const LinkCommand& command) { commands_.push(command); }
  bool take_sensor_frame(LinkSensorFrame* frame) { return frames_.pop(frame); }
  bool take_action_event(actions::ActionEvent* event) { return events_.pop(event); }
  bool take_health(HealthReport* report); /* the latest report, once */
  const HealthReport& latest_health() const { return health_; }
  long health_reports() const { return health_reports_; }
  long sensor_frames() const { return sensor_frames_; } /* posted so far */
  int sensor_frames_waiting() const { return frames_.size(); }
  long dropped_frames() const { return frames_.dropped(); }
  /* The latest camera layer, copied plane by plane; 0 frames until one came. */
  long camera_layers() const { return camera_layers_; }
  const CameraLayer& latest_camera_layer() const { return camera_; }

 private:
  Ring<LinkSensorFrame, kFrameCapacity> frames_;
  Ring<actions::ActionEvent, kEventCapacity> events_;
  Ring<LinkCommand, kCommandCapacity> commands_;
  HealthReport health_;
  bool health_fresh_;
  long health_reports_;
  long sensor_frames_;
  long camera_layers_;
  CameraLayer camera_;
  uint8_t camera_y_[kMaxCameraBytes];
  uint8_t camera_cr_[kMaxCameraBytes];
  uint8_t camera_cb_[kMaxCameraBytes];
};

}  // namespace openr
}  // namespace klopfdog

#endif

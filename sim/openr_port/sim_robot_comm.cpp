#include "klopfdog/sim/sim_robot_comm.hpp"
#include "klopfdog/sim/nose_camera_scene.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>

namespace klopfdog::sim {

namespace {

using openr_host::PrimitiveKind;
using openr_host::SensorChannel;

std::int32_t micro(double x) { return static_cast<std::int32_t>(std::lround(x * 1e6)); }

// A sensor channel's value in OPEN-R's units.
std::int32_t channel_value(const hal::SensorSample& s, SensorChannel channel) {
  switch (channel) {
    case SensorChannel::kAccelForward: return micro(s.accelerometer_mps2[0]);
    case SensorChannel::kAccelLeft: return micro(s.accelerometer_mps2[1]);
    case SensorChannel::kAccelUp: return micro(s.accelerometer_mps2[2]);
    case SensorChannel::kChestIr: return micro(s.chest_distance_m);
    case SensorChannel::kHeadTouch: return s.head_touch;
    case SensorChannel::kBackFrontTouch: return s.back_front_touch;
    case SensorChannel::kBackMiddleTouch: return s.back_middle_touch;
    case SensorChannel::kBackRearTouch: return s.back_rear_touch;
    case SensorChannel::kChin: return s.chin ? 1 : 0;
    case SensorChannel::kWirelessSwitch: return 0;  // oswitchOFF
    case SensorChannel::kHeadNearIr: return micro(s.head_near_distance_m);
    case SensorChannel::kHeadFarIr: return micro(s.head_far_distance_m);
    case SensorChannel::kPawLeftFront:
    case SensorChannel::kPawRightFront:
    case SensorChannel::kPawLeftBack:
    case SensorChannel::kPawRightBack:
      return s.paw_contact[static_cast<std::size_t>(static_cast<int>(channel) -
                                                    static_cast<int>(SensorChannel::kPawLeftFront))]
                 ? 1
                 : 0;
    default: return 0;
  }
}

}  // namespace

SimRobotComm::SimRobotComm(DogWorld& world, SimRobotCommConfig config)
    : world_(&world), config_(config), targets_(world.sensors().reading.joint_angles_rad) {
  if (config_.camera) {
    camera_ = std::make_unique<CameraRenderer>();
    ycrcb_.create(camera_->size(), CV_8UC3);
    ycrcb_m_.create(camera_->size() / 2, CV_8UC3);
    ycrcb_l_.create(camera_->size() / 4, CV_8UC3);
    scene_.boxes.reserve(64);
  }
  next_camera_time_s_ = world.time_s();
}

SimRobotComm::~SimRobotComm() = default;

void SimRobotComm::play_frame(const openr_host::EffectorFrame& frame, const openr_host::PowerState& power,
                              OSensorFrameVectorData& sensors, int sample) {
  for (int j = 0; j < ers7::kJointCount; ++j) {
    const auto at = static_cast<std::size_t>(j);
    const bool limp = power.joint_limp(j);
    if (limp != limp_[at]) {
      world_->set_joint_limp(j, limp);
      limp_[at] = limp;
    }
    // A driven joint takes the frame's target; an undriven one keeps the last target it
    // had (chasing its own sagging angle would feed the sag forward).
    if (frame.joint_commanded[at] && power.joint_driven(j)) targets_[at] = frame.joint_urad[at] / 1e6;
  }
  effector_ = frame;
  world_->set_joint_targets(targets_);
  world_->step_frame();
  write_sample(sensors, sample);
  ++frames_;
}

void SimRobotComm::write_sample(OSensorFrameVectorData& sensors, int sample) const {
  const hal::SensorSample& s = world_->sensors().reading;
  for (int i = 0; i < static_cast<int>(sensors.vectorInfo.numData); ++i) {
    const openr_host::PrimitiveInfo* info = openr_host::primitive_info(sensors.GetInfo(i)->primitiveID);
    if (info == nullptr) continue;
    OSensorFrameData* data = sensors.GetData(i);
    if (info->kind == PrimitiveKind::kJoint) {
      auto* joint = reinterpret_cast<OJointValue*>(data->frame);
      const auto at = static_cast<std::size_t>(info->index);
      joint[sample].value = micro(s.joint_angles_rad[at]);
      joint[sample].refValue = micro(targets_[at]);
      joint[sample].signal = 1;  // a live potentiometer (its AD count is not modelled)
      joint[sample].refSignal = 1;
      joint[sample].pwmDuty = limp_[at] ? 0 : 1;
    } else if (info->kind == PrimitiveKind::kSensor) {
      const auto channel = static_cast<SensorChannel>(info->index);
      OSensorValue& value = data->frame[sample];
      value.value = channel_value(s, channel);
      // Touch sensors: the signal is the same AD value (Model Information 3.2.3); the
      // others' AD counts are not modelled, only that they read.
      value.signal = static_cast<word>(
          channel == SensorChannel::kHeadTouch || channel == SensorChannel::kBackFrontTouch ||
                  channel == SensorChannel::kBackMiddleTouch || channel == SensorChannel::kBackRearTouch
              ? value.value
              : 1);
    }
  }
}

// One layer: each pixel row holds the layer's bands side by side (Y, Cr, Cb; layer H
// then its three high-pass Y bands, flat at 128, offset binary); the last row is the tag,
// which the runtime writes.
void SimRobotComm::fill_layer(OFbkImageVectorData& image, int layer, const cv::Mat& ycrcb) {
  OFbkImageInfo* info = image.GetInfo(layer);
  byte* data = image.GetData(layer);
  const int width = static_cast<int>(info->width), height = static_cast<int>(info->height);
  const int bands = info->type == odataFBK_YCrCb_HPF ? 6 : 3;
  for (int row = 0; row + 1 < height && row < ycrcb.rows; ++row) {
    const std::uint8_t* pixel = ycrcb.ptr<std::uint8_t>(row);
    byte* y = data + static_cast<std::ptrdiff_t>(bands * row) * width;
    for (int x = 0; x < width && x < ycrcb.cols; ++x) {
      y[x] = pixel[3 * x];
      y[width + x] = pixel[3 * x + 1];
      y[2 * width + x] = pixel[3 * x + 2];
    }
    if (bands == 6) std::memset(y + 3 * width, 128, static_cast<std::size_t>(3 * width));
  }
}

bool SimRobotComm::capture(OFbkImageVectorData& image, std::uint16_t) {
  const double now = world_->time_s();
  if (!camera_ || now + 1e-9 < next_camera_time_s_) return false;
  while (next_camera_time_s_ <= now + 1e-9) next_camera_time_s_ += 1.0 / config_.camera_fps;
  fill_nose_camera_scene(*world_, scene_);
  cv::cvtColor(camera_->render(scene_), ycrcb_, cv::COLOR_BGR2YCrCb);
  ++renders_;
  cv::resize(ycrcb_, ycrcb_m_, ycrcb_m_.size(), 0, 0, cv::INTER_AREA);
  cv::resize(ycrcb_m_, ycrcb_l_, ycrcb_l_.size(), 0, 0, cv::INTER_AREA);
  fill_layer(image, ofbkimageLAYER_H, ycrcb_);
  fill_layer(image, ofbkimageLAYER_M, ycrcb_m_);
  fill_layer(image, ofbkimageLAYER_L, ycrcb_l_);
  return true;
}

// Both lists follow Model Information's appendix A.1, so the LEDs map one to one.
DogLights SimRobotComm::lights() const {
  static_assert(DogLights::kLeds == openr_host::kLedCount);
  DogLights lights;
  for (int i = 0; i < DogLights::kLeds; ++i) {
    lights.intensity[static_cast<std::size_t>(i)] = effector_.led[static_cast<std::size_t>(i)];
    lights.mode[static_cast<std::size_t>(i)] =
        effector_.led_mode[static_cast<std::size_t>(i)] == oled3_MODE_B ? 1 : 0;
  }
  for (int ear = 0; ear < openr_host::kEarCount; ++ear) {
    lights.ear_rad[static_cast<std::size_t>(ear)] =
        effector_.ear[static_cast<std::size_t>(ear)] == ojoint4_STATE1 ? openr_host::kEarUpRad : 0.0;
  }
  return lights;
}

}  // namespace klopfdog::sim

#include "klopfdog/sim/sim_robot_comm.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>

namespace klopfdog::sim {

namespace {

using openr_host::PrimitiveKind;
using openr_host::SensorChannel;

std::int32_t micro(double x) { return static_cast<std::int32_t>(std::lround(x * 1e6)); }

SceneVector scene_vector(const Vec3& v) { return {v.x, v.y, v.z}; }

// A sensor channel's value in OPEN-R's units.
std::int32_t channel_value(const SensorFrame& s, SensorChannel channel) {
  const auto touch = [&](TouchSensor t) { return s.touch_raw[static_cast<std::size_t>(t)]; };
  switch (channel) {
    case SensorChannel::kAccelForward: return micro(s.accelerometer_mps2.x);
    case SensorChannel::kAccelLeft: return micro(s.accelerometer_mps2.y);
    case SensorChannel::kAccelUp: return micro(s.accelerometer_mps2.z);
    case SensorChannel::kChestIr: return micro(s.chest_ir_mm / 1000.0);
    case SensorChannel::kHeadTouch: return touch(TouchSensor::kHead);
    case SensorChannel::kBackFrontTouch: return touch(TouchSensor::kBackFront);
    case SensorChannel::kBackMiddleTouch: return touch(TouchSensor::kBackMiddle);
    case SensorChannel::kBackRearTouch: return touch(TouchSensor::kBackRear);
    case SensorChannel::kChin: return touch(TouchSensor::kChin) > 0 ? 1 : 0;
    case SensorChannel::kHeadNearIr: return micro(s.head_near_ir_mm / 1000.0);
    case SensorChannel::kHeadFarIr: return micro(s.head_far_ir_mm / 1000.0);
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
    : world_(&world), config_(config), targets_(world.sensors().joint_angles_rad) {
  if (config_.camera) {
    camera_ = std::make_unique<CameraRenderer>();
    ycrcb_.create(camera_->size(), CV_8UC3);
    scene_.boxes.reserve(64);
  }
  next_camera_time_s_ = world.time_s();
}

SimRobotComm::~SimRobotComm() = default;

void SimRobotComm::update(const OCommandVectorData* commands, const openr_host::PowerState& power,
                          OSensorFrameVectorData& sensors) {
  for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
    // The world has no torque-free joint: an unpowered joint keeps the last target
    // it had. (Chasing its own sagging angle would feed the sag forward.)
    if (commands != nullptr) {
      for (int c = 0; c < static_cast<int>(commands->vectorInfo.numData); ++c) {
        const openr_host::PrimitiveInfo* info = openr_host::primitive_info(commands->GetInfo(c)->primitiveID);
        if (info == nullptr || info->kind != PrimitiveKind::kJoint || !power.joint_driven(info->index))
          continue;
        const auto* values = reinterpret_cast<const OJointCommandValue2*>(commands->GetData(c)->value);
        targets_[static_cast<std::size_t>(info->index)] = values[k].value / 1e6;
      }
    }
    world_->set_joint_targets(targets_);
    world_->step_frame();
    write_sample(sensors, k);
    ++frames_;
  }
}

void SimRobotComm::write_sample(OSensorFrameVectorData& sensors, int frame) const {
  const SensorFrame& s = world_->sensors();
  for (int i = 0; i < static_cast<int>(sensors.vectorInfo.numData); ++i) {
    const openr_host::PrimitiveInfo* info = openr_host::primitive_info(sensors.GetInfo(i)->primitiveID);
    if (info == nullptr) continue;
    OSensorFrameData* data = sensors.GetData(i);
    if (info->kind == PrimitiveKind::kJoint) {
      auto* joint = reinterpret_cast<OJointValue*>(data->frame);
      joint[frame].value = micro(s.joint_angles_rad[static_cast<std::size_t>(info->index)]);
      joint[frame].refValue = micro(targets_[static_cast<std::size_t>(info->index)]);
    } else {
      data->frame[frame].value = channel_value(s, static_cast<SensorChannel>(info->index));
    }
  }
}

void SimRobotComm::fill_scene() {
  const SensorFrame& s = world_->sensors();
  scene_.camera.position = scene_vector(s.camera.position);
  scene_.camera.forward = scene_vector(s.camera.forward);
  scene_.camera.up = scene_vector(s.camera.up);
  scene_.ball.centre = scene_vector(s.ball_position);
  scene_.ball.radius = kBallRadius;
  scene_.ball.visible = s.ball_visible;
  scene_.boxes.clear();
  for (std::size_t i = 0; i < world_->wall_count() && scene_.boxes.size() < scene_.boxes.capacity(); ++i) {
    const ShapeBox wall = world_->wall(i);
    SceneBox box;
    box.centre = scene_vector(wall.centre);
    box.half_extents = scene_vector(wall.half_extents);
    box.rotation = wall.rotation;
    scene_.boxes.push_back(box);
  }
}

// Layer H: for each image row, a Y row, a Cr row and a Cb row (OFbkImage's layout).
bool SimRobotComm::capture(OFbkImageVectorData& image) {
  const double now = world_->time_s();
  if (!camera_ || now + 1e-9 < next_camera_time_s_) return false;
  while (next_camera_time_s_ <= now + 1e-9) next_camera_time_s_ += 1.0 / config_.camera_fps;
  fill_scene();
  cv::cvtColor(camera_->render(scene_), ycrcb_, cv::COLOR_BGR2YCrCb);
  ++renders_;
  OFbkImageInfo* info = image.GetInfo(ofbkimageLAYER_H);
  byte* data = image.GetData(ofbkimageLAYER_H);
  const int width = static_cast<int>(info->width), height = static_cast<int>(info->height);
  for (int row = 0; row < height && row < ycrcb_.rows; ++row) {
    const std::uint8_t* pixel = ycrcb_.ptr<std::uint8_t>(row);
    byte* y = data + static_cast<std::ptrdiff_t>(3 * row) * width;
    for (int x = 0; x < width && x < ycrcb_.cols; ++x) {
      y[x] = pixel[3 * x];
      y[width + x] = pixel[3 * x + 1];
      y[2 * width + x] = pixel[3 * x + 2];
    }
  }
  return true;
}

}  // namespace klopfdog::sim

// The simulated ERS-7 as OPEN-R's OVirtualRobotComm: the ODE dog plays one 8 ms frame
// of joint targets (micro-radians) at a time and reports the sample that results; a
// limp joint (its gain disabled) has no motor torque. The ears and LEDs are kinematic:
// kept for the views, nothing in the physics. The OSMesa nose camera fills layers H,
// M and L (YCrCb; H's high-pass bands flat) and leaves layer C's CDT empty.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "klopfdog/sim/camera.hpp"
#include "klopfdog/sim/dog_world.hpp"
#include "klopfdog/sim/views.hpp"
#include "openr_host/virtual_robot_comm.hpp"

namespace klopfdog::sim {

struct SimRobotCommConfig {
  bool camera = true;
  int camera_fps = ers7::kCameraFps;
};

class SimRobotComm final : public openr_host::OVirtualRobotComm {
 public:
  explicit SimRobotComm(DogWorld& world, SimRobotCommConfig config = {});
  ~SimRobotComm() override;

  void play_frame(const openr_host::EffectorFrame& frame, const openr_host::PowerState& power,
                  OSensorFrameVectorData& sensors, int sample) override;
  void write_sample(OSensorFrameVectorData& sensors, int sample) const override;
  bool capture(OFbkImageVectorData& image, std::uint16_t field_counter) override;

  // The ears and LEDs as last played, for the views.
  const openr_host::EffectorFrame& effector() const { return effector_; }
  DogLights lights() const;

  // What the servos were last told (radians): for tests.
  const JointAngles& targets() const { return targets_; }
  long frames() const { return frames_; }
  int renders() const { return renders_; }

 private:
  void fill_layer(OFbkImageVectorData& image, int layer, const cv::Mat& ycrcb);

  DogWorld* world_;
  SimRobotCommConfig config_;
  std::unique_ptr<CameraRenderer> camera_;
  CameraScene scene_;
  cv::Mat ycrcb_, ycrcb_m_, ycrcb_l_;
  openr_host::EffectorFrame effector_{};
  std::array<bool, ers7::kJointCount> limp_{};
  JointAngles targets_{};
  double next_camera_time_s_ = 0.0;
  long frames_ = 0;
  int renders_ = 0;
};

}  // namespace klopfdog::sim

#include "link.hpp"

#include <string.h>

namespace klopfdog {
namespace openr {

const char* safety_state_name(SafetyState state) {
  static const char* const kNames[kSafetyStateCount] = {"waiting for pose", "powering up",      "getting up",
                                                        "running",          "paused by button", "fallen",
                                                        "emergency stop",   "halted for power"};
  return state >= 0 && state < kSafetyStateCount ? kNames[state] : "unknown";
}

int scale_camera_layer(const CameraLayer& layer, int scale, uint8_t* out) {
  const int width = layer.width / scale, height = layer.height / scale;
  const int plane = width * height;
  const uint8_t* const planes[3] = {layer.y, layer.cr, layer.cb};
  for (int p = 0; p < 3; ++p) {
    uint8_t* to = out + p * plane;
    for (int row = 0; row < height; ++row) {
      for (int col = 0; col < width; ++col) {
        int sum = 0;
        for (int dy = 0; dy < scale; ++dy) {
          const uint8_t* in = planes[p] + (row * scale + dy) * layer.row_stride + col * scale;
          for (int dx = 0; dx < scale; ++dx) sum += in[dx];
        }
        to[row * width + col] = static_cast<uint8_t>((sum + scale * scale / 2) / (scale * scale));
      }
    }
  }
  return 3 * plane;
}

LinkMailbox::LinkMailbox() : health_fresh_(false), health_reports_(0), sensor_frames_(0), camera_layers_(0) {
  memset(&health_, 0, sizeof health_);
  memset(&camera_, 0, sizeof camera_);
}

void LinkMailbox::on_sensor_frame(const LinkSensorFrame& frame) {
  frames_.push(frame);
  ++sensor_frames_;
}

void LinkMailbox::on_camera_layer(const CameraLayer& layer) {
  if (layer.width * layer.height > kMaxCameraBytes || layer.width <= 0 || layer.height <= 0) return;
  uint8_t* const planes[3] = {camera_y_, camera_cr_, camera_cb_};
  const uint8_t* const sources[3] = {layer.y, layer.cr, layer.cb};
  for (int p = 0; p < 3; ++p) {
    for (int row = 0; row < layer.height; ++row) {
      memcpy(planes[p] + row * layer.width, sources[p] + row * layer.row_stride,
             static_cast<size_t>(layer.width));
    }
  }
  camera_ = layer;
  camera_.row_stride = layer.width;
  camera_.y = camera_y_;
  camera_.cr = camera_cr_;
  camera_.cb = camera_cb_;
  ++camera_layers_;
}

void LinkMailbox::on_health(const HealthReport& report) {
  health_ = report;
  health_fresh_ = true;
  ++health_reports_;
}

void LinkMailbox::on_action_event(const actions::ActionEvent& event) { events_.push(event); }

bool LinkMailbox::next_command(LinkCommand* command) { return commands_.pop(command); }

bool LinkMailbox::take_health(HealthReport* report) {
  if (!health_fresh_) return false;
  *report = health_;
  health_fresh_ = false;
  return true;
}

}  // namespace openr
}  // namespace klopfdog

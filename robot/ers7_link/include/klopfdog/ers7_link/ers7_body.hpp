// The real ERS-7 behind the HAL: the `ers7` backend. A network thread keeps one TCP
// connection to the dog's KlopfBody object (docs/protocol.md): it connects, completes
// the authenticated handshake, turns the dog's sensor frames into hal::SensorFrames,
// reassembles the camera stream and runs the same ball detector as the simulator on
// it, sends the controller's commands and a heartbeat every 100 ms, and reconnects
// after link loss (backing off from 100 ms to 1 s) while the caller carries on.
//
// Real-time rule (hal.hpp): read_update(), command() and poll_event() take one short
// lock, allocate nothing and never wait on the network.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "klopfdog/robot/hal.hpp"
#include "link.hpp"

namespace klopfdog::ers7_link {

struct Ers7BodyConfig {
  std::string host = "127.0.0.1";
  int port = 59100;
  std::vector<std::uint8_t> key;  // the pre-shared key, 16..64 bytes
  int camera_fps = 8;             // asked of the robot (its config is the ceiling); 0: no camera
  int camera_scale = 2;           // 1: 208 x 160, 2: 104 x 80 (the default), 4: 52 x 40
  std::chrono::milliseconds silence_timeout{1000};  // no frame for this long: reconnect
  // Hears each complete camera picture (BGR) on the link's thread, for people watching
  // the dog; may be empty. It must neither block nor throw: the link waits for it.
  std::function<void(const cv::Mat& bgr)> on_camera_image;
};

// "HOST[:PORT]" into the config; throws std::invalid_argument on a bad port.
void parse_robot_address(const std::string& text, Ers7BodyConfig& config);
// A key file: hex digits, blanks and '#' comments (protocol::parse_key_text); throws std::runtime_error.
std::vector<std::uint8_t> load_key_file(const std::string& path);

enum class LinkState : std::uint8_t { kConnecting, kUp, kDown };
const char* link_state_name(LinkState state);

// What LinkHealth holds before the robot's first health report: battery and temperature
// -1 (unknown), every flag false.
inline openr::HealthReport no_robot_report() {
  openr::HealthReport report{};
  report.battery_percent = -1;
  report.temperature_c = -1.0;
  return report;
}

struct LinkHealth {
  LinkState state = LinkState::kConnecting;
  double round_trip_ms = -1.0;       // the last heartbeat's; -1 before any
  double round_trip_mean_ms = -1.0;  // over every pong this run
  long long pongs = 0;
  long long frames_received = 0;  // robot -> PC frames accepted
  long long frames_lost = 0;      // robot -> PC sequence numbers skipped (never seen)
  long long sensor_frames = 0;
  long long camera_images = 0;  // complete images reassembled
  long long balls_seen = 0;     // images in which the detector saw the ball
  long long connects = 0;       // sessions established
  long long reconnects = 0;     // sessions after the first
  long long rejected_malformed = 0, rejected_crc = 0, rejected_unauthenticated = 0, rejected_replayed = 0,
            rejected_invalid = 0;
  long long robot_rejected = 0;  // the robot's own count, from its pongs and health
  long long bytes_received = 0;
  long long bytes_sent = 0;
  // Action commands sent by the caller's thread in command(), and those it left to the
  // network thread (session or socket busy at that moment).
  long long commands_sent_at_once = 0, commands_sent_later = 0;
  int camera_width = 0, camera_height = 0, camera_fps = 0;
  std::string last_problem;  // why the link last went down, or ""
  // The robot's own health report, kept whole as it came (sent every 256 ms and on every
  // change); before the first, no_robot_report().
  openr::HealthReport robot_report = no_robot_report();

  long long rejected() const {
    return rejected_malformed + rejected_crc + rejected_unauthenticated + rejected_replayed +
           rejected_invalid;
  }
};

class Ers7Body final : public hal::Body {
 public:
  explicit Ers7Body(Ers7BodyConfig config);
  ~Ers7Body() override;

  // The next sensor frame the dog sent, oldest first; false when none is waiting
  // (the link is down or the next 32 ms have not passed).
  bool read_update(hal::SensorUpdate& frame) noexcept override;
  void command(actions::Action action) noexcept override;
  bool poll_event(actions::ActionEvent& event) noexcept override;

  // Waits up to `timeout` for a frame to be waiting (for a loop paced by the robot).
  bool wait_for_update(std::chrono::milliseconds timeout);
  bool frame_waiting() const noexcept;
  // Readable while a frame is waiting (-1 before configure()): a loop that also waits on
  // other descriptors (LCM's) wakes the moment a frame comes, not at its next timeout.
  int frame_fd() const noexcept;
  LinkHealth link_health() const;

 protected:
  hal::Result on_configure() override;
  hal::Result on_start() override;
  hal::Result on_stop() override;
  hal::Result on_shutdown() override;

 private:
  struct Link;
  void halt_link();  // joins the network thread and closes the socket, if it runs

  Ers7BodyConfig config_;
  std::unique_ptr<Link> link_;
  std::thread thread_;
};

}  // namespace klopfdog::ers7_link

#include "ers7_backend.hpp"

#include <cstdio>
#include <cstdlib>

namespace klopfdog::body {

namespace {

constexpr auto kHealthEvery = std::chrono::milliseconds(500);

std::string default_key_file() {
  if (const char* path = std::getenv("KLOPFDOG_LINK_KEY_FILE")) return path;
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.klopfdog/link.key";
}

std::int8_t lcm_state(ers7_link::LinkState state) {
  switch (state) {
    case ers7_link::LinkState::kUp: return lcmt_link_health::STATE_UP;
    case ers7_link::LinkState::kDown: return lcmt_link_health::STATE_DOWN;
    default: return lcmt_link_health::STATE_CONNECTING;
  }
}

}  // namespace

ers7_link::Ers7BodyConfig parse_ers7_options(cli::Arguments& args) {
  ers7_link::Ers7BodyConfig config;
  const std::string robot = args.option("robot", "");
  if (robot.empty()) throw cli::UsageError("the ers7 backend needs --robot HOST[:PORT]");
  try {
    ers7_link::parse_robot_address(robot, config);
  } catch (const std::exception&) {
    throw cli::UsageError("--robot must be HOST or HOST:PORT with a port 1..65535, not '" + robot + "'");
  }
  try {
    config.key = ers7_link::load_key_file(args.option("key-file", default_key_file()));
  } catch (const std::runtime_error& error) {
    throw cli::UsageError(error.what());
  }
  config.camera_fps = std::stoi(args.option("camera-fps", "8"));
  config.camera_scale = std::stoi(args.option("camera-scale", "2"));
  if (config.camera_fps < 0 || config.camera_fps > ers7::kCameraFps)
    throw cli::UsageError("--camera-fps must be 0..30");
  if (config.camera_scale != 1 && config.camera_scale != 2 && config.camera_scale != 4) {
    throw cli::UsageError("--camera-scale must be 1, 2 or 4");
  }
  return config;
}

Ers7Backend::Ers7Backend(ers7_link::Ers7BodyConfig config, bridge::Transport& transport,
                         const std::string& dog)
    : robot_(config.host + ":" + std::to_string(config.port)),
      body_(std::move(config)),
      channels_(dog),
      publisher_(transport) {
  message_.schema_version = lcmt_link_health::SCHEMA_VERSION;
  message_.robot = robot_;
  message_.text.reserve(128);
}

void Ers7Backend::annotate(const lcmt_trainer_command& command) {
  std::fprintf(stderr,
               "klopfdog body: trainer annotation (the real dog has no simulated hands): kind %d %s\n",
               command.kind, command.sensor.c_str());
}

void Ers7Backend::publish_link_health(std::int64_t utime) {
  const auto now = std::chrono::steady_clock::now();
  const ers7_link::LinkHealth health = body_.link_health();
  if (now < next_ && health.state == last_state_) return;
  const double seconds = std::chrono::duration<double>(now - last_time_).count();
  message_.utime = utime;
  message_.state = lcm_state(health.state);
  message_.round_trip_ms = health.round_trip_ms;
  message_.round_trip_mean_ms = health.round_trip_mean_ms;
  message_.frames_received = health.frames_received;
  message_.frames_lost = health.frames_lost;
  message_.sensor_frames = health.sensor_frames;
  message_.camera_images = health.camera_images;
  message_.connects = health.connects;
  message_.reconnects = health.reconnects;
  message_.rejected = health.rejected();
  message_.robot_rejected = health.robot_rejected;
  message_.receive_bytes_per_s =
      seconds > 0 ? static_cast<double>(health.bytes_received - last_bytes_) / seconds : 0.0;
  message_.battery_percent = health.robot_report.battery_percent;
  message_.temperature_c = health.robot_report.temperature_c;
  message_.battery_low = health.robot_report.battery_low;
  message_.over_temperature = health.robot_report.over_temperature;
  message_.paused = health.robot_report.paused;
  message_.fallen = health.robot_report.fallen;
  message_.text = health.last_problem;
  publisher_.publish(channels_.link_health, message_);
  if (health.state != last_state_) {
    std::fprintf(stderr, "klopfdog body: link to %s %s%s%s\n", robot_.c_str(),
                 ers7_link::link_state_name(health.state), health.last_problem.empty() ? "" : ": ",
                 health.last_problem.c_str());
  }
  last_state_ = health.state;
  last_bytes_ = health.bytes_received;
  last_time_ = now;
  next_ = now + kHealthEvery;
}

}  // namespace klopfdog::body

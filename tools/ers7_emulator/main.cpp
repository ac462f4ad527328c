// klopfdog ers7-emulator: the on-robot OPEN-R objects on the host stand-in with the
// simulated dog behind OVirtualRobotComm, paced to the wall clock (one 32 ms cycle
// per 32 ms, as a robot runs), listening on loopback as a robot would on Wi-Fi, speaking
// the authenticated wire protocol (docs/protocol.md). --trainer-stdin lets a test (or a
// person) act as the trainer's hands: one command a line on standard input.
#include <KlopfBody.h>
#include <KlopfBodyStub.h>

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "cli.hpp"
#include "klopfdog/robot/motion.hpp"
#include "klopfdog/sim/sim_robot_comm.hpp"
#include "openr_host/runtime.hpp"

namespace {

using namespace klopfdog;
using Clock = std::chrono::steady_clock;

const char* kUsage =
    "usage: klopfdog ers7-emulator [--seconds S] [--port P] [--lie] [--no-camera] [--ball AHEAD_M]\n"
    "                              [--key-file F] [--camera-fps N] [--camera-scale 1|2|4] [--trainer-stdin]\n"
    "  Runs klopfdog's on-robot objects against the simulated ERS-7 in real time and listens\n"
    "  on 127.0.0.1:P (default 59100, 0 = any free port) for the PC's link (docs/protocol.md).\n"
    "  --key-file is the link's pre-shared key (hex, as the PC's); without one every PC is refused.\n"
    "  --camera-fps/--camera-scale are the robot's ceiling for the camera stream (default 8, 2).\n"
    "  --trainer-stdin reads the trainer's hands from standard input, one a line: press SENSOR,\n"
    "  release SENSOR (head, back_front, back_middle, back_rear, chin), hand_at_chest, hand_away,\n"
    "  ball AHEAD_M, hide_ball. --seconds 0 (the default) runs until interrupted (SIGINT, SIGTERM);\n"
    "  at the end it prints how late each 32 ms cycle started (median, p99, worst), the link's\n"
    "  counts and the sensor-frame-to-command round trips. --lie starts the dog lying down.\n"
    "  --report-motion prints a line whenever the dog's action, walking or safety state changes,\n"
    "  stamped with the monotonic clock (us), for tests that time the watchdog.\n";

struct Options {
  double seconds = 0.0;
  int port = static_cast<int>(openr::kLinkPort);
  bool lie = false;
  bool camera = true;
  double ball_ahead_m = 0.0;
  std::string key_file;
  int camera_fps = 8;
  int camera_scale = 2;
  bool trainer_stdin = false;
  bool report_motion = false;
};

volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }

Options parse(cli::Arguments& args) {
  Options o;
  o.seconds = std::stod(args.option("seconds", "0"));
  o.port = std::stoi(args.option("port", std::to_string(o.port)));
  o.lie = args.flag("lie");
  o.camera = !args.flag("no-camera");
  o.ball_ahead_m = std::stod(args.option("ball", "0"));
  o.key_file = args.option("key-file", "");
  o.camera_fps = std::stoi(args.option("camera-fps", "8"));
  o.camera_scale = std::stoi(args.option("camera-scale", "2"));
  o.trainer_stdin = args.flag("trainer-stdin");
  o.report_motion = args.flag("report-motion");
  if (o.camera_fps < 0 || o.camera_fps > ers7::kCameraFps)
    throw cli::UsageError("--camera-fps must be 0..30");
  if (o.camera_scale != 1 && o.camera_scale != 2 && o.camera_scale != 4) {
    throw cli::UsageError("--camera-scale must be 1, 2 or 4");
  }
  if (!args.positional().empty()) throw cli::UsageError("unexpected arguments");
  if (!(o.seconds >= 0 && o.seconds <= 86400)) throw cli::UsageError("--seconds must be from 0 to 86400");
  if (o.port < 0 || o.port > 65535) throw cli::UsageError("--port must be 0..65535");
  return o;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(std::min<double>(values.size() - 1, std::floor(q * values.size())))];
}

// The robot's link settings, as its KLOPFDOG.CFG would give them, plus a seed for the
// nonce pool: the simulated sensors are deterministic, a real dog's are not.
openr::LinkConfig link_config(const Options& o) {
  openr::LinkConfig config = openr::default_link_config();
  config.camera_fps = o.camera_fps;
  config.camera_scale = o.camera_scale;
  if (!o.key_file.empty()) {
    std::ifstream file(o.key_file);
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    config.key_size = protocol::parse_key_text(text.c_str(), config.key);
    if (!file || config.key_size == 0)
      throw cli::UsageError("--key-file " + o.key_file + " holds no key (hex)");
  }
  std::random_device device;
  for (auto& byte : config.nonce_seed) byte = static_cast<std::uint8_t>(device());
  return config;
}

class SteadyClock final : public openr::LinkClock {
 public:
  std::uint32_t now_us() const override {
    return static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count());
  }
};

// One line of the trainer's hands; unknown lines are reported and skipped.
void obey_trainer_line(sim::Trainer& hands, const std::string& line) {
  std::istringstream words(line);
  std::string verb, argument;
  words >> verb >> argument;
  sim::TouchSensor sensor;
  if (sim::parse_touch_sensor(argument, &sensor)) {
    if (verb == "press") return hands.press(sensor);
    if (verb == "release") return hands.release(sensor);
  }
  if (verb == "hand_at_chest") return hands.hold_hand_at_chest();
  if (verb == "hand_away") return hands.remove_hand();
  if (verb == "hide_ball") return hands.hide_ball();
  if (verb == "ball" && !argument.empty()) return hands.show_ball_in_front(std::stod(argument));
  if (!verb.empty())
    std::fprintf(stderr, "klopfdog ers7-emulator: unknown trainer line '%s'\n", line.c_str());
}

// Whatever whole lines standard input holds now; never waits.
void read_trainer_lines(sim::Trainer& hands, std::string& pending) {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  while (poll(&p, 1, 0) == 1 && (p.revents & POLLIN)) {
    char buffer[512];
    const ssize_t n = read(STDIN_FILENO, buffer, sizeof buffer);
    if (n <= 0) return;
    pending.append(buffer, static_cast<std::size_t>(n));
  }
  for (auto end = pending.find('\n'); end != std::string::npos; end = pending.find('\n')) {
    obey_trainer_line(hands, pending.substr(0, end));
    pending.erase(0, end + 1);
  }
}

// A quantile of the round trips (ms), from the link's 0.1 ms histogram.
double histogram_quantile(const openr::RoundTripStats& s, double q) {
  long seen = 0;
  for (int i = 0; i < openr::RoundTripStats::kBuckets; ++i) {
    seen += s.histogram[i];
    if (seen > 0 && seen >= q * static_cast<double>(s.count))
      return (i + 0.5) * static_cast<int>(openr::RoundTripStats::kBucketUs) / 1000.0;
  }
  return 0.0;
}

void print_link(const openr::AntLink& link, double seconds) {
  std::printf(
      "link: sessions %ld, bytes sent %ld (%.0f B/s, %.2f Mbit/s), camera images %ld, rejected: malformed "
      "%ld, "
      "crc %ld, unauthenticated %ld, replayed %ld, invalid %ld\n",
      link.sessions(), link.bytes_sent(), link.bytes_sent() / seconds, link.bytes_sent() * 8e-6 / seconds,
      link.camera_images_sent(), link.rejected(openr::kRejectMalformed), link.rejected(openr::kRejectCrc),
      link.rejected(openr::kRejectUnauthenticated), link.rejected(openr::kRejectReplayed),
      link.rejected(openr::kRejectInvalid));
  const openr::RoundTripStats& r = link.round_trips();
  if (r.count > 0) {
    std::printf(
        "sensor frame to action command round trip: %ld commands, min %.2f ms, median %.2f ms, p99 %.2f ms, "
        "max %.2f ms\n",
        r.count, r.min_us / 1000.0, histogram_quantile(r, 0.5), histogram_quantile(r, 0.99),
        r.max_us / 1000.0);
  }
}

// "motion t_us=... action=... walking=... state=..." when any of them changed since the last cycle.
class MotionReport {
 public:
  void update(const KlopfBody& body) {
    const actions::Action action = body.executor().current();
    const bool walking = body.executor().motion().walking();
    const openr::SafetyState state = body.state();
    if (action == action_ && walking == walking_ && state == state_) return;
    action_ = action, walking_ = walking, state_ = state;
    const auto us =
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count();
    std::printf("motion t_us=%lld action=%s walking=%d state=%s\n", static_cast<long long>(us),
                actions::action_name(action), walking ? 1 : 0, openr::safety_state_name(state));
    std::fflush(stdout);
  }

 private:
  actions::Action action_ = actions::kActionCount;
  bool walking_ = false;
  openr::SafetyState state_ = openr::kSafetyStateCount;
};

int run(const Options& o) {
  sim::DogWorldConfig world_config;
  motion::MotionGenerator pose(o.lie ? motion::kLie : motion::kStand);
  pose.next_frame(world_config.initial_joints.data());
  sim::DogWorld world(world_config);
  if (o.ball_ahead_m > 0) world.trainer().show_ball_in_front(o.ball_ahead_m);
  sim::SimRobotComm port(world, {o.camera});
  openr_host::RuntimeConfig config;
  config.connect_cfg = KLOPFDOG_OPENR_CONF_DIR "/CONNECT.CFG";
  config.listen_port_override = o.port;
  openr_host::Runtime runtime(config, port);
  runtime.add_object(KlopfBody_object_type());
  KlopfBody::use_link_config(link_config(o));
  runtime.boot();
  auto* body = dynamic_cast<KlopfBody*>(runtime.object("KlopfBody"));
  SteadyClock clock;
  body->transport().set_clock(&clock);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::string trainer_pending;
  MotionReport motion_report;
  const auto started = Clock::now();
  runtime.poll_network(0);  // the object's listen goes out: the endpoint binds
  std::printf("klopfdog ers7-emulator: listening on 127.0.0.1:%d\n", runtime.bound_port(openr::kLinkPort));
  std::fflush(stdout);

  const auto period = std::chrono::milliseconds(ers7::kSensorUpdateMs);
  const long cycles = o.seconds > 0 ? std::lround(o.seconds * 1000.0 / ers7::kSensorUpdateMs) : -1;
  std::vector<double> lateness_ms;
  lateness_ms.reserve(cycles > 0 ? static_cast<std::size_t>(cycles) : 1u << 20);
  auto next = Clock::now();
  for (long i = 0; (cycles < 0 || i < cycles) && !stop_requested; ++i) {
    if (o.trainer_stdin) read_trainer_lines(world.trainer(), trainer_pending);
    const double late = std::chrono::duration<double, std::milli>(Clock::now() - next).count();
    if (lateness_ms.size() < lateness_ms.capacity()) lateness_ms.push_back(std::max(0.0, late));
    runtime.cycle();
    if (o.report_motion) motion_report.update(*body);
    next += period;
    // Serve the network while waiting for the next cycle.
    for (auto left = next - Clock::now(); left > std::chrono::milliseconds(1); left = next - Clock::now()) {
      runtime.poll_network(
          static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(left).count()) - 1);
    }
    std::this_thread::sleep_until(next);
  }
  const double seconds = std::max(1e-3, std::chrono::duration<double>(Clock::now() - started).count());
  print_link(body->transport(), seconds);
  runtime.shutdown();
  std::printf(
      "cycles %zu, start lateness against the 32 ms period: median %.3f ms, p99 %.3f ms, worst %.3f ms\n",
      lateness_ms.size(), percentile(lateness_ms, 0.5), percentile(lateness_ms, 0.99),
      percentile(lateness_ms, 1.0));
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_command("klopfdog ers7-emulator", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto options = parse(args);
    (void)link_config(options);  // a bad key file is bad input: refused before the dog starts
    return [options] { return run(options); };
  });
}

// klopfdog ers7-emulator: a memory stick's OPEN-R objects on the host runtime with the
// simulated dog behind OVirtualRobotComm, paced to the wall clock (one 32 ms cycle per
// 32 ms, as a robot runs), listening on loopback as a robot would on Wi-Fi. Without
// --memory-stick it runs klopfdog's own stick (robot/openr/Makefile through the host SDK,
// built into the build tree), whose KlopfBody speaks the authenticated wire protocol
// (docs/protocol.md). --trainer-stdin lets a test (or a person) act as the trainer's
// hands: one command a line on standard input.
//
// The objects are loaded from their .BIN files, so the emulator cannot call into them:
// the link's settings reach KlopfBody as a KLOPFDOG.CFG laid over the stick's
// (/MS/OPEN-R/MW/CONF/KLOPFDOG.CFG), and KlopfBody prints its own figures.
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cli.hpp"
#include "klopfdog/robot/motion.hpp"
#include "klopfdog/sim/sim_robot_comm.hpp"
#include "klopfdog/sim/views.hpp"
#include "openr_host/memory_stick.hpp"
#include "openr_host/recorders.hpp"
#include "openr_host/runtime.hpp"
#include "wire.hpp"

namespace {

using namespace klopfdog;
using Clock = std::chrono::steady_clock;

constexpr int kKlopfdogPort = 59100;  // where klopfdog's KlopfBody listens for the PC
constexpr const char* kLinkConfigPath = "/MS/OPEN-R/MW/CONF/KLOPFDOG.CFG";

const char* kUsage =
    "usage: klopfdog ers7-emulator [--memory-stick DIR] [--seconds S] [--port P] [--lie] [--no-camera]\n"
    "                              [--ball AHEAD_M] [--key-file F] [--camera-fps N] [--camera-scale 1|2|4]\n"
    "                              [--trainer-stdin] [--report-motion] [--joint-log F] [--speaker-wav F]\n"
    "                              [--png-dir DIR] [--png-every S]\n"
    "  Runs a memory stick's OPEN-R objects against the simulated ERS-7 in real time: the objects\n"
    "  DIR/OPEN-R/MW/CONF/OBJECT.CFG lists (.BIN files made by the host SDK's mkbin, gzipped or\n"
    "  not), wired as its CONNECT.CFG says; files the objects open under /MS/ are read from DIR.\n"
    "  A bad stick is refused before anything runs, naming the file and line. Without\n"
    "  --memory-stick: klopfdog's own stick, built with the emulator (" KLOPFDOG_OPENR_STICK
    ").\n"
    "  The objects' OSYSPRINT/OSYSLOG lines go to standard output, each begun with [ObjectName].\n"
    "  --port P moves every endpoint an object listens on to 127.0.0.1:P (0 = any free port);\n"
    "  without it they listen where they ask (klopfdog's on 59100, for the PC's link).\n"
    "  --key-file is the link's pre-shared key (hex, as the PC's); without one (here or in the\n"
    "  stick's KLOPFDOG.CFG) every PC is refused. --camera-fps/--camera-scale are the robot's\n"
    "  ceiling for the camera stream (default 8, 2). These and a random nonce seed go to the\n"
    "  objects as /MS/OPEN-R/MW/CONF/KLOPFDOG.CFG: the stick's own, with these lines added.\n"
    "  --trainer-stdin reads the trainer's hands from standard input, one a line: press SENSOR,\n"
    "  release SENSOR (head, back_front, back_middle, back_rear, chin, pause: the chest's pause\n"
    "  button), hand_at_chest, hand_away, ball AHEAD_M, hide_ball, battery PERCENT (the battery's\n"
    "  remaining capacity; under 15 % it reads as low). --seconds 0 (the default) runs\n"
    "  until interrupted (SIGINT, SIGTERM) or until an object calls OPENR::Shutdown; at the end\n"
    "  klopfdog's object prints the link's counts and the sensor-frame-to-command round trips,\n"
    "  and the emulator how late each 32 ms cycle started (median, p99, worst). --lie starts the\n"
    "  dog lying down.\n"
    "  --report-motion (KLOPFDOG.CFG's report_motion = 1) has klopfdog's object print a line\n"
    "  whenever the dog's action, walking or safety state changes, stamped with the monotonic\n"
    "  clock (us), for tests that time the watchdog.\n"
    "  --joint-log FILE.csv writes the dog's joint angles (radians), a row per 8 ms frame, a column\n"
    "  per joint named by its OPEN-R locator; --speaker-wav FILE.wav what the objects play on the\n"
    "  speaker (16 kHz, 16 bit, mono). Both appear when the run ends.\n"
    "  --png-dir DIR saves a third-person view of the dog, its LEDs and ears as the objects set\n"
    "  them, every --png-every seconds of the dog's time (default 1), as DIR/view-SECONDS.png.\n";

struct Options {
  std::string memory_stick = KLOPFDOG_OPENR_STICK;
  double seconds = 0.0;
  int port = -1;  // -1: where the objects ask
  bool lie = false;
  bool camera = true;
  double ball_ahead_m = 0.0;
  std::string key_file;
  std::string camera_fps, camera_scale;  // "" : the stick's (or the default)
  bool trainer_stdin = false;
  bool report_motion = false;
  std::string joint_log, speaker_wav;  // "": none
  std::string png_dir;                 // "": no pictures
  double png_every = 1.0;
};

Options parse(cli::Arguments& args) {
  Options o;
  o.memory_stick = args.option("memory-stick", o.memory_stick);
  o.seconds = std::stod(args.option("seconds", "0"));
  o.port = std::stoi(args.option("port", "-1"));
  o.lie = args.flag("lie");
  o.camera = !args.flag("no-camera");
  o.ball_ahead_m = std::stod(args.option("ball", "0"));
  o.key_file = args.option("key-file", "");
  o.camera_fps = args.option("camera-fps", "");
  o.camera_scale = args.option("camera-scale", "");
  o.trainer_stdin = args.flag("trainer-stdin");
  o.report_motion = args.flag("report-motion");
  o.joint_log = args.option("joint-log", "");
  o.speaker_wav = args.option("speaker-wav", "");
  o.png_dir = args.option("png-dir", "");
  o.png_every = std::stod(args.option("png-every", "1"));
  if (!(o.png_every >= 0.032 && o.png_every <= 3600))
    throw cli::UsageError("--png-every must be from 0.032 to 3600");
  if (!o.camera_fps.empty()) {
    const int fps = std::stoi(o.camera_fps);
    if (fps < 0 || fps > ers7::kCameraFps) throw cli::UsageError("--camera-fps must be 0..30");
    o.camera_fps = std::to_string(fps);
  }
  if (!o.camera_scale.empty()) {
    const int scale = std::stoi(o.camera_scale);
    if (scale != 1 && scale != 2 && scale != 4) throw cli::UsageError("--camera-scale must be 1, 2 or 4");
    o.camera_scale = std::to_string(scale);
  }
  if (!args.positional().empty()) throw cli::UsageError("unexpected arguments");
  if (!(o.seconds >= 0 && o.seconds <= 86400)) throw cli::UsageError("--seconds must be from 0 to 86400");
  if (o.port < -1 || o.port > 65535) throw cli::UsageError("--port must be 0..65535");
  return o;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(std::min<double>(values.size() - 1, std::floor(q * values.size())))];
}

std::string hex(const std::uint8_t* bytes, std::size_t n) {
  static const char* const kDigits = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    out += kDigits[bytes[i] >> 4];
    out += kDigits[bytes[i] & 15];
  }
  return out;
}

// The KLOPFDOG.CFG the objects read: the stick's own, then the emulator's options (a later
// line wins), and a seed for the nonce pool: the simulated sensors are deterministic, a
// real dog's are not. Written to a private file, removed when the emulator ends.
class LinkConfigOverlay {
 public:
  LinkConfigOverlay(const Options& o, const std::string& stick) {
    std::string text;
    if (std::ifstream own(openr_host::resolve_ms_path(stick, kLinkConfigPath)); own) {
      text.assign(std::istreambuf_iterator<char>(own), std::istreambuf_iterator<char>());
      if (!text.empty() && text.back() != '\n') text += '\n';
    }
    text += "# klopfdog ers7-emulator's options\n";
    if (!o.key_file.empty()) {
      std::ifstream file(o.key_file);
      const std::string key_text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
      std::uint8_t key[protocol::kMaxKeyBytes];
      const int size = protocol::parse_key_text(key_text.c_str(), key);
      if (!file || size == 0) throw cli::UsageError("--key-file " + o.key_file + " holds no key (hex)");
      text += "key = " + hex(key, static_cast<std::size_t>(size)) + "\n";
    }
    if (!o.camera_fps.empty()) text += "camera_fps = " + o.camera_fps + "\n";
    if (!o.camera_scale.empty()) text += "camera_scale = " + o.camera_scale + "\n";
    std::random_device device;
    std::uint8_t seed[32];
    for (auto& byte : seed) byte = static_cast<std::uint8_t>(device());
    text += "nonce_seed = " + hex(seed, sizeof seed) + "\n";
    if (o.report_motion) text += "report_motion = 1\n";
    const char* tmp = std::getenv("TMPDIR");
    std::string name =
        std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/klopfdog-KLOPFDOG.CFG-XXXXXX";
    std::vector<char> path(name.begin(), name.end());
    path.push_back('\0');
    const int fd = mkstemp(path.data());
    if (fd < 0) throw std::runtime_error("cannot write " + name);
    path_ = path.data();
    const bool written = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    close(fd);
    if (!written) throw std::runtime_error("cannot write " + path_);
    openr_host::set_file_overlay(kLinkConfigPath, path_);
  }
  ~LinkConfigOverlay() {
    openr_host::clear_file_overlay();
    if (!path_.empty()) unlink(path_.c_str());
  }
  LinkConfigOverlay(const LinkConfigOverlay&) = delete;
  LinkConfigOverlay& operator=(const LinkConfigOverlay&) = delete;

 private:
  std::string path_;
};

// One line of the trainer's hands; unknown lines are reported and skipped. The chest's
// pause button reads as down (OPowerStatus's orsbPAUSE) from "press pause" to "release pause".
void obey_trainer_line(sim::Trainer& hands, openr_host::Runtime& runtime, const std::string& line) {
  std::istringstream words(line);
  std::string verb, argument;
  words >> verb >> argument;
  if (argument == "pause" && (verb == "press" || verb == "release")) {
    if ((verb == "press") != runtime.paused()) runtime.press_pause_button();  // down while held
    return;
  }
  hal::TouchSensor sensor;
  if (hal::parse_touch_sensor(argument, &sensor)) {
    if (verb == "press") return hands.press(sensor);
    if (verb == "release") return hands.release(sensor);
  }
  if (verb == "hand_at_chest") return hands.hold_hand_at_chest();
  if (verb == "hand_away") return hands.remove_hand();
  if (verb == "hide_ball") return hands.hide_ball();
  if (verb == "ball" && !argument.empty()) return hands.show_ball_in_front(std::stod(argument));
  if (verb == "battery") {  // the battery's remaining capacity, 0..100 %
    char* end = nullptr;
    const long percent = std::strtol(argument.c_str(), &end, 10);
    if (!argument.empty() && *end == '\0' && percent >= 0 && percent <= 100)
      return runtime.set_battery_percent(static_cast<int>(percent));
  }
  if (!verb.empty())
    std::fprintf(stderr, "klopfdog ers7-emulator: unknown trainer line '%s'\n", line.c_str());
}

// Whatever whole lines standard input holds now; never waits.
void read_trainer_lines(sim::Trainer& hands, openr_host::Runtime& runtime, std::string& pending) {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  while (poll(&p, 1, 0) == 1 && (p.revents & POLLIN)) {
    char buffer[512];
    const ssize_t n = read(STDIN_FILENO, buffer, sizeof buffer);
    if (n <= 0) return;
    pending.append(buffer, static_cast<std::size_t>(n));
  }
  for (auto end = pending.find('\n'); end != std::string::npos; end = pending.find('\n')) {
    obey_trainer_line(hands, runtime, pending.substr(0, end));
    pending.erase(0, end + 1);
  }
}

// Everything checked before the dog starts: the options, the key file, the stick.
struct Prepared {
  Options options;
  std::unique_ptr<openr_host::MemoryStick> stick;
  std::unique_ptr<LinkConfigOverlay> overlay;
};

// Third-person pictures of the dog with what the objects lit, on the dog's clock.
class ViewRecorder {
 public:
  ViewRecorder(std::string dir, double every_s) : dir_(std::move(dir)), every_s_(every_s) {
    std::filesystem::create_directories(dir_);
  }
  void update(sim::DogWorld& world, const sim::SimRobotComm& port) {
    if (world.time_s() + 1e-9 < next_s_) return;
    char name[64];
    std::snprintf(name, sizeof name, "/view-%07.3f.png", world.time_s());
    if (!cv::imwrite(dir_ + name, outside_.render(sim::third_person_scene(world, port.lights()))))
      throw std::runtime_error("cannot write " + dir_ + name);
    next_s_ += every_s_;
  }

 private:
  std::string dir_;
  double every_s_;
  double next_s_ = 0.0;
  sim::CameraRenderer outside_{cv::Size{416, 320}};
};

// What the run records besides the objects' output, as the options ask; closed at the end.
struct Recorders {
  std::unique_ptr<openr_host::JointLog> joint_log;
  std::unique_ptr<openr_host::SpeakerWav> speaker_wav;
  std::unique_ptr<ViewRecorder> views;

  Recorders(const Options& o, openr_host::Runtime& runtime) {
    if (!o.joint_log.empty())
      runtime.set_joint_log((joint_log = std::make_unique<openr_host::JointLog>(o.joint_log)).get());
    if (!o.speaker_wav.empty())
      runtime.set_speaker_wav((speaker_wav = std::make_unique<openr_host::SpeakerWav>(o.speaker_wav)).get());
    if (!o.png_dir.empty()) views = std::make_unique<ViewRecorder>(o.png_dir, o.png_every);
  }
  void close() {
    if (joint_log) joint_log->close();
    if (speaker_wav) speaker_wav->close();
  }
};

// The cycles, one per 32 ms of the wall clock, until --seconds, a signal or the objects'
// Shutdown; gives how late each began.
std::vector<double> run_cycles(const Options& o, openr_host::Runtime& runtime, sim::DogWorld& world,
                               const sim::SimRobotComm& port, ViewRecorder* views) {
  const auto period = std::chrono::milliseconds(ers7::kSensorUpdateMs);
  const long cycles = o.seconds > 0 ? std::lround(o.seconds * 1000.0 / ers7::kSensorUpdateMs) : -1;
  std::vector<double> lateness_ms;
  lateness_ms.reserve(cycles > 0 ? static_cast<std::size_t>(cycles) : 1u << 20);
  std::string trainer_pending;
  auto next = Clock::now();
  for (long i = 0; (cycles < 0 || i < cycles) && !cli::stop_requested && !runtime.shutdown_requested(); ++i) {
    if (o.trainer_stdin) read_trainer_lines(world.trainer(), runtime, trainer_pending);
    const double late = std::chrono::duration<double, std::milli>(Clock::now() - next).count();
    if (lateness_ms.size() < lateness_ms.capacity()) lateness_ms.push_back(std::max(0.0, late));
    runtime.cycle();
    if (views != nullptr) views->update(world, port);
    next += period;
    // Serve the network while waiting for the next cycle; the last 1-2 ms are slept, not
    // polled with a zero timeout (which spun a core through them every cycle).
    for (auto left = next - Clock::now(); left > std::chrono::milliseconds(2); left = next - Clock::now()) {
      runtime.poll_network(
          static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(left).count()) - 1);
    }
    std::this_thread::sleep_until(next);
  }
  return lateness_ms;
}

int run(Prepared& prepared) {
  const Options& o = prepared.options;
  const openr_host::MemoryStick& stick = *prepared.stick;
  sim::DogWorldConfig world_config;
  motion::MotionGenerator pose(o.lie ? motion::kLie : motion::kStand);
  pose.next_frame(world_config.initial_joints.data());
  sim::DogWorld world(world_config);
  if (o.ball_ahead_m > 0) world.trainer().show_ball_in_front(o.ball_ahead_m);
  sim::SimRobotComm port(world, {o.camera});
  openr_host::RuntimeConfig config;
  config.connect_cfg = stick.connect_cfg();
  config.listen_port_override = o.port;
  openr_host::Runtime runtime(config, port);
  for (const openr_host::ObjectType* type : stick.types()) runtime.add_object(*type);
  Recorders recorders(o, runtime);
  runtime.boot();
  cli::stop_on_signals();
  runtime.poll_network(0);  // the objects' listens go out: the endpoints bind
  if (const int bound = runtime.bound_port(kKlopfdogPort); bound >= 0) {
    std::printf("klopfdog ers7-emulator: listening on 127.0.0.1:%d\n", bound);
  }
  std::fflush(stdout);
  const std::vector<double> lateness_ms = run_cycles(o, runtime, world, port, recorders.views.get());
  runtime.shutdown();  // the objects' DoStop: klopfdog's prints the link's figures
  recorders.close();
  std::fflush(stdout);
  std::printf(
      "cycles %zu, start lateness against the 32 ms period: median %.3f ms, p99 %.3f ms, worst %.3f ms\n",
      lateness_ms.size(), percentile(lateness_ms, 0.5), percentile(lateness_ms, 0.99),
      percentile(lateness_ms, 1.0));
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_command("klopfdog ers7-emulator", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    auto prepared = std::make_shared<Prepared>();
    prepared->options = parse(args);
    // A bad stick or key file is bad input: refused before the dog starts.
    prepared->stick = std::make_unique<openr_host::MemoryStick>(prepared->options.memory_stick);
    prepared->overlay =
        std::make_unique<LinkConfigOverlay>(prepared->options, prepared->options.memory_stick);
    return [prepared] { return run(*prepared); };
  });
}
